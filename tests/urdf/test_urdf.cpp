// URDF export and import against independent oracles: urdfdom's parser, check_urdf, kdl_parser
// with KDL's FK and dynamics, and the round trip through our own importer.

#include "dynamics/dynamics.hpp"
#include "kdl_oracle.hpp"
#include "urdf_test_support.hpp"
#include "kinematics/arm_geometry.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "test_support.hpp"
#include "urdf/urdf_export.hpp"
#include "urdf/urdf_import.hpp"
#include "urdf/urdf_model.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <fstream>
#include <set>
#include <sys/wait.h>

namespace ms::test {
namespace {

std::vector<std::string> presetFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(resource("robots")))
    if (e.path().extension() == ".json") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

/// Mass, first moment and rotational inertia about the world origin of every link at q: a
/// description of the mass distribution that does not depend on the choice of DH frames.
struct WorldInertia {
  double mass;
  Eigen::Vector3d moment;
  Eigen::Matrix3d inertia;
};

std::vector<WorldInertia> worldInertias(const Robot& robot, const Eigen::VectorXd& q) {
  KinematicsData kin;
  forwardKinematics(robot, q, kin);
  std::vector<WorldInertia> out;
  for (int i = 0; i < robot.dof(); ++i) {
    const Link& l = robot.links[i];
    const Eigen::Isometry3d& X = kin.frames[i + 1];
    const Eigen::Vector3d c = X * l.com;
    const Eigen::Matrix3d I =
        X.linear() * l.inertia * X.linear().transpose() +
        l.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    out.push_back({l.mass, l.mass * c, I});
  }
  return out;
}

/// Export checked against kdl_parser + KDL: every DH frame and the tool, M(q) and G(q).
void expectKdlAgrees(const Robot& robot, const std::string& xml, std::mt19937_64& rng,
                     int samples) {
  const KDL::Chain chain = kdlChain(xml, "base_link", "tool");
  ASSERT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(robot.dof()));
  KDL::ChainDynParam dyn(chain,
                         KDL::Vector(robot.gravity.x(), robot.gravity.y(), robot.gravity.z()));
  KinematicsData kin;
  DynamicsData data;
  for (int s = 0; s < samples; ++s) {
    const Eigen::VectorXd q = randomQ(rng, robot);
    forwardKinematics(robot, q, kin);
    ASSERT_TRUE(samePose(kdlPose(chain, q), kin.tool)) << "tool, sample " << s;
    for (int i = 0; i <= robot.dof(); ++i)
      ASSERT_TRUE(samePose(kdlPose(chain, q, "link" + std::to_string(i)), kin.frames[i]))
          << "frame " << i << ", sample " << s;
    KDL::JntSpaceInertiaMatrix M(chain.getNrOfJoints());
    ASSERT_GE(dyn.JntToMass(toKdl(q), M), 0);
    ASSERT_TRUE(compareMatrices(massMatrix(robot, data, q), M.data, kTol)) << "M, sample " << s;
    KDL::JntArray G(chain.getNrOfJoints());
    ASSERT_GE(dyn.JntToGravity(toKdl(q), G), 0);
    ASSERT_TRUE(compareMatrices(gravityTorques(robot, data, q), G.data, kTol)) << "G, sample " << s;
  }
}

/// Round trip export -> import: the same tool pose and the same mass distribution at every q.
void expectRoundTrip(const Robot& robot, std::mt19937_64& rng, int samples) {
  const Robot back = robotFromUrdf(robotToUrdf(robot));
  ASSERT_EQ(back.dof(), robot.dof());
  EXPECT_EQ(back.name, robot.name);
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint &a = robot.joints[i], &b = back.joints[i];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.type, a.type);
    // URDF keeps q as it is, so the limits do not change (a negative sign is in the axis).
    EXPECT_EQ(b.lower, a.lower) << a.name;
    EXPECT_EQ(b.upper, a.upper) << a.name;
  }
  double mass = 0.0, backMass = 0.0;
  for (int i = 0; i < robot.dof(); ++i) {
    mass += robot.links[i].mass;
    backMass += back.links[i].mass;
  }
  EXPECT_NEAR(backMass, mass, kTol * std::max(1.0, mass));
  KinematicsData kin, backKin;
  for (int s = 0; s < samples; ++s) {
    const Eigen::VectorXd q = randomQ(rng, robot);
    ASSERT_TRUE(samePose(toolPose(back, q), toolPose(robot, q))) << "sample " << s;
    const std::vector<WorldInertia> want = worldInertias(robot, q), got = worldInertias(back, q);
    for (int i = 0; i < robot.dof(); ++i) {
      ASSERT_NEAR(got[i].mass, want[i].mass, kTol) << "link " << i;
      ASSERT_TRUE(compareMatrices(got[i].moment, want[i].moment, kTol)) << "link " << i;
      ASSERT_TRUE(compareMatrices(got[i].inertia, want[i].inertia, kTol)) << "link " << i;
    }
  }
}

TEST(UrdfExport, EveryPresetParsesAndPassesCheckUrdf) {
  for (const std::string& file : presetFiles()) {
    SCOPED_TRACE(file);
    const Robot robot = loadPreset(file);
    const std::string xml = robotToUrdf(robot);
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
    ASSERT_TRUE(model);
    EXPECT_EQ(model->getName(), robot.name);
    EXPECT_EQ(model->getRoot()->name, "base_link");
    // One URDF joint per robot joint with its type, its limits and the axis (0, 0, sign).
    for (const Joint& j : robot.joints) {
      const urdf::JointConstSharedPtr u = model->getJoint(j.name);
      ASSERT_TRUE(u) << j.name;
      if (j.isRevolute()) {
        EXPECT_TRUE(u->type == urdf::Joint::REVOLUTE || u->type == urdf::Joint::CONTINUOUS);
      } else {
        EXPECT_EQ(u->type, urdf::Joint::PRISMATIC);
      }
      EXPECT_EQ(u->axis.z, j.sign);
      if (u->type != urdf::Joint::CONTINUOUS) {
        ASSERT_TRUE(u->limits);
        EXPECT_EQ(u->limits->lower, std::isinf(j.lower) ? -kUrdfUnboundedLimit : j.lower);
        EXPECT_EQ(u->limits->upper, std::isinf(j.upper) ? kUrdfUnboundedLimit : j.upper);
      }
    }
    // Link i carries link i's inertial unchanged (its frame is DH frame {S_i}).
    for (int i = 0; i < robot.dof(); ++i) {
      const Link& l = robot.links[i];
      const urdf::LinkConstSharedPtr u = model->getLink("link" + std::to_string(i + 1));
      ASSERT_TRUE(u);
      if (l.mass == 0 && l.inertia.isZero(0)) continue;
      ASSERT_TRUE(u->inertial);
      EXPECT_EQ(u->inertial->mass, l.mass);
      EXPECT_EQ(u->inertial->origin.position.x, l.com.x());
      EXPECT_EQ(u->inertial->origin.position.z, l.com.z());
      EXPECT_EQ(u->inertial->ixx, l.inertia(0, 0));
      EXPECT_EQ(u->inertial->iyz, l.inertia(1, 2));
    }
    // A cylinder along every a and constant d segment and to the tool, of that length.
    std::multiset<long> want, got;
    const auto key = [](double length) { return std::lround(std::abs(length) * 1e9); };
    for (const Joint& j : robot.joints) {
      if (j.a != 0) want.insert(key(j.a));
      if (j.isRevolute() && j.d != 0) want.insert(key(j.d));
    }
    if (!robot.tool.translation().isZero(0)) want.insert(key(robot.tool.translation().norm()));
    for (const auto& [name, link] : model->links_) {
      ASSERT_EQ(link->visual_array.size(), link->collision_array.size()) << name;
      for (const urdf::VisualSharedPtr& v : link->visual_array) {
        ASSERT_EQ(v->geometry->type, urdf::Geometry::CYLINDER) << name;
        got.insert(key(static_cast<const urdf::Cylinder&>(*v->geometry).length));
      }
    }
    EXPECT_EQ(got, want);

    const std::string path = ::testing::TempDir() + "/ms-" + robot.name + ".urdf";
    saveUrdf(robot, path);
    const auto [status, out] = runCommand(std::string("'") + MS_CHECK_URDF + "' '" + path + "'");
    EXPECT_EQ(status, 0) << out;
    EXPECT_NE(out.find("Successfully Parsed XML"), std::string::npos) << out;
    std::filesystem::remove(path);
  }
}

/// World pose of every link of a serial URDF model at q (its movable joints in chain order),
/// from the joints' origins, axes and types alone.
std::map<std::string, Eigen::Isometry3d> linkPoses(const urdf::ModelInterface& model,
                                                   const Eigen::VectorXd& q) {
  int next = 0;
  std::map<std::string, Eigen::Isometry3d> poses;
  auto toIso = [](const urdf::Pose& p) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    X.linear() =
        Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
    return X;
  };
  std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&)> walk =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& X) {
        poses[link->name] = X;
        for (const urdf::JointSharedPtr& j : link->child_joints) {
          Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
          const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
          if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
            motion.linear() = Eigen::AngleAxisd(q(next++), axis).toRotationMatrix();
          else if (j->type == urdf::Joint::PRISMATIC)
            motion.translation() = q(next++) * axis;
          walk(model.getLink(j->child_link_name),
               X * toIso(j->parent_to_joint_origin_transform) * motion);
        }
      };
  walk(model.getRoot(), Eigen::Isometry3d::Identity());
  return poses;
}

TEST(UrdfExport, VisualsAreTheArmTheViewDraws) {
  // Every cylinder, placed by the URDF's own joints at a random q, is a segment of the core's
  // arm geometry there (which the 3D view draws), and every fixed segment has its cylinder: the
  // visuals ride with the right links.
  std::mt19937_64 rng(5);
  std::vector<Robot> robots;
  for (const std::string& f : presetFiles())
    robots.push_back(loadProject(resource("robots/" + f)).robots.at(0));
  for (int r = 0; r < 40; ++r)
    robots.push_back(randomRobot(rng));
  for (const Robot& robot : robots) {
    SCOPED_TRACE(robot.name + (robot.convention == DhConvention::Standard ? " standard" : " modified"));
    const urdf::ModelInterfaceSharedPtr model = robotToUrdfModel(robot);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.dof());
    std::uniform_real_distribution<double> angle(-2.0, 2.0);
    for (int i = 0; i < robot.dof(); ++i)
      if (robot.joints[i].isRevolute()) q(i) = angle(rng); // a stroke is not drawn: keep d(0)
    const auto poses = linkPoses(*model, q);
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cylinders;
    for (const auto& [name, link] : model->links_)
      for (const urdf::VisualSharedPtr& v : link->visual_array) {
        const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
        Eigen::Isometry3d X = poses.at(name);
        const urdf::Pose& o = v->origin;
        Eigen::Isometry3d V = Eigen::Isometry3d::Identity();
        V.translation() = Eigen::Vector3d(o.position.x, o.position.y, o.position.z);
        V.linear() = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z)
                         .toRotationMatrix();
        X = X * V;
        const Eigen::Vector3d half = 0.5 * c.length * X.linear().col(2);
        cylinders.emplace_back(X.translation() - half, X.translation() + half);
      }
    KinematicsData kin;
    forwardKinematics(robot, q, kin);
    ArmGeometry arm;
    armGeometry(robot, kin, q, 1e-12, arm);
    std::size_t fixed = 0;
    for (const ArmSegment& s : arm.segments) {
      if (s.travel) continue;
      ++fixed;
      const bool found = std::any_of(cylinders.begin(), cylinders.end(), [&](const auto& c) {
        return ((c.first - s.from).norm() < 1e-9 && (c.second - s.to).norm() < 1e-9) ||
               ((c.first - s.to).norm() < 1e-9 && (c.second - s.from).norm() < 1e-9);
      });
      EXPECT_TRUE(found) << "no cylinder from " << s.from.transpose() << " to " << s.to.transpose();
    }
    EXPECT_EQ(cylinders.size(), fixed);
  }
}

// URDF has no drives: the export says so (with their mass) instead of dropping them silently.
TEST(UrdfExport, DrivesLeftOutAreNamedInTheNotes) {
  const Project p = loadProject(resource("examples/thesis-plate-drives.json"));
  for (const Robot& r : p.robots) {
    bool driven = false;
    for (int j = 0; j < r.dof(); ++j)
      driven = driven || r.drive(j) != nullptr;
    bool noted = false;
    for (const std::string& note : urdfExportNotes(r))
      noted = noted || note.find("drives of joint(s)") != std::string::npos;
    EXPECT_EQ(noted, driven) << r.name;
    Robot bare = r;
    bare.drives.clear();
    for (const std::string& note : urdfExportNotes(bare))
      EXPECT_EQ(note.find("drives"), std::string::npos) << note;
  }
}

TEST(UrdfExport, NamesWithXmlSpecialsStayNames) {
  Robot robot = loadProject(resource("robots/thesis-a-angular-3dof.json")).robots.at(0);
  robot.name = R"(arm"><link name="evil"/><x a=")";
  robot.joints[0].name = "j<1>&'\"";
  const std::string xml = robotToUrdf(robot);
  const urdf::ModelInterfaceSharedPtr back = urdf::parseURDF(xml);
  ASSERT_TRUE(back) << xml.substr(0, 500);
  EXPECT_EQ(back->getName(), robot.name);
  EXPECT_TRUE(back->getJoint(robot.joints[0].name)) << xml.substr(0, 800);
  EXPECT_FALSE(back->getLink("evil")); // no element came out of the name
}

TEST(UrdfExport, CheckUrdfRejectsABrokenFile) { // the check above can fail
  const std::string path = ::testing::TempDir() + "/ms-broken.urdf";
  std::ofstream(path) << "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"fixed\">"
                         "<parent link=\"a\"/><child link=\"missing\"/></joint></robot>";
  EXPECT_NE(runCommand(std::string("'") + MS_CHECK_URDF + "' '" + path + "'").first, 0);
  std::filesystem::remove(path);
}

TEST(UrdfExport, PresetsAgreeWithKdlParser) {
  std::mt19937_64 rng(11);
  for (const std::string& file : presetFiles()) {
    SCOPED_TRACE(file);
    const Robot robot = loadPreset(file);
    expectKdlAgrees(robot, robotToUrdf(robot), rng, 100);
  }
}

TEST(UrdfExport, RandomRobotsOfBothConventionsAgreeWithKdlParser) {
  std::mt19937_64 rng(12);
  int modified = 0;
  for (int r = 0; r < 200; ++r) {
    SCOPED_TRACE("robot " + std::to_string(r));
    const Robot robot = randomRobot(rng);
    modified += robot.convention == DhConvention::Modified;
    expectKdlAgrees(robot, robotToUrdf(robot), rng, 5);
  }
  EXPECT_GT(modified, 50);
}

TEST(UrdfExport, NamesAreUniqueAndLimitsSurviveInfinity) {
  Robot robot = planar2R(1.0, 0.5);
  robot.name = "a & <b>";
  robot.joints[0].name = "tool_joint"; // collides with the fixed tool joint's name
  robot.joints[1].name = "tool_joint"; // and with the first joint
  robot.joints[1].lower = -1.0;        // upper stays infinite
  Joint slide;
  slide.name = "slide";
  slide.type = JointType::Prismatic;
  robot.joints.push_back(slide);
  robot.links.push_back(Link{});
  const std::string xml = robotToUrdf(robot);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getName(), "a & <b>");
  EXPECT_EQ(model->getJoint("tool_joint")->type, urdf::Joint::CONTINUOUS);
  EXPECT_EQ(model->getJoint("tool_joint_2")->type, urdf::Joint::REVOLUTE);
  EXPECT_EQ(model->getJoint("tool_joint_2")->limits->upper, kUrdfUnboundedLimit);
  EXPECT_EQ(model->getJoint("slide")->limits->lower, -kUrdfUnboundedLimit);
  EXPECT_EQ(model->getJoint("tool_joint_3")->child_link_name, "tool");
  const Robot back = robotFromUrdf(xml);
  EXPECT_EQ(back.joints[1].lower, -1.0);
  EXPECT_TRUE(std::isinf(back.joints[1].upper));
  EXPECT_TRUE(std::isinf(back.joints[0].lower) && std::isinf(back.joints[0].upper));
  EXPECT_TRUE(std::isinf(back.joints[2].lower) && std::isinf(back.joints[2].upper));
}

TEST(UrdfRoundTrip, PresetsKeepKinematicsAndMasses) {
  std::mt19937_64 rng(13);
  for (const std::string& file : presetFiles()) {
    SCOPED_TRACE(file);
    expectRoundTrip(loadPreset(file), rng, 100);
  }
}

TEST(UrdfRoundTrip, RandomRobotsOfBothConventions) {
  std::mt19937_64 rng(14);
  for (int r = 0; r < 300; ++r) {
    SCOPED_TRACE("robot " + std::to_string(r));
    expectRoundTrip(randomRobot(rng), rng, 10);
  }
}

TEST(UrdfRoundTrip, ImportIsAFixedPoint) {
  // Importing an exported import gives the same DH table: the recovered frames depend only on
  // the geometry.
  std::mt19937_64 rng(15);
  for (int r = 0; r < 50; ++r) {
    const Robot once = robotFromUrdf(robotToUrdf(randomRobot(rng)));
    const Robot twice = robotFromUrdf(robotToUrdf(once));
    for (int i = 0; i < once.dof(); ++i) {
      const Joint &a = once.joints[i], &b = twice.joints[i];
      EXPECT_NEAR(b.a, a.a, kTol);
      EXPECT_NEAR(b.d, a.d, kTol);
      EXPECT_NEAR(b.alpha, a.alpha, kTol);
      EXPECT_NEAR(b.theta, a.theta, kTol);
      EXPECT_NEAR(b.offset, a.offset, kTol);
      EXPECT_EQ(b.sign, 1.0);
    }
    EXPECT_TRUE(samePose(twice.base, once.base));
    EXPECT_TRUE(samePose(twice.tool, once.tool));
  }
}

TEST(UrdfImport, ParallelAndIntersectingAxesGiveTheTextbookTable) {
  // The Puma 560 has parallel axes 2 and 3 and a spherical wrist: the recovered table must have
  // a = 0 between intersecting axes and the arm lengths where the axes are parallel.
  const Robot puma = loadPreset("puma560.json");
  const Robot back = robotFromUrdf(robotToUrdf(puma));
  EXPECT_NEAR(back.joints[1].a, puma.joints[1].a, kTol);  // 0.4318 between parallel 2, 3
  EXPECT_NEAR(std::abs(back.joints[1].alpha), 0.0, kTol); // parallel
  EXPECT_NEAR(back.joints[3].a, 0.0, kTol);               // wrist axes intersect
  EXPECT_NEAR(back.joints[4].a, 0.0, kTol);
  EXPECT_NEAR(std::abs(back.joints[3].alpha), M_PI / 2, kTol); // perpendicular
}

const char* kHandWritten = R"(<?xml version="1.0"?>
<!-- Written the way ROS packages write them: rpy origins, axes along x and y, a fixed joint in
     the middle with a mass of its own, a prismatic joint along a slanted axis, a TCP frame. -->
<robot name="handmade_arm">
  <material name="blue"><color rgba="0 0 0.8 1"/></material>
  <link name="world"/>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0.1 -0.2 0.05" rpy="0 0 0.3"/>
  </joint>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual><geometry><cylinder radius="0.06" length="0.1"/></geometry><material name="blue"/></visual>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base"/>
    <child link="shoulder"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="100" velocity="2"/>
  </joint>
  <link name="shoulder">
    <inertial>
      <origin xyz="0.01 0.02 0.05" rpy="0.1 0.2 0.3"/>
      <mass value="2.5"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0005" izz="0.025"/>
    </inertial>
  </link>
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder"/>
    <child link="upper_arm"/>
    <origin xyz="0.05 0 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="4"/>
      <inertia ixx="0.08" ixy="0" ixz="0" iyy="0.08" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="upper_arm_to_elbow_mount" type="fixed">
    <parent link="upper_arm"/>
    <child link="elbow_mount"/>
    <origin xyz="0.4 0 0.02" rpy="0 0.2 0"/>
  </joint>
  <link name="elbow_mount">
    <inertial>
      <origin xyz="0 0.01 0" rpy="0.3 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="elbow_mount"/>
    <child link="forearm"/>
    <origin xyz="0.03 0.01 0" rpy="0 0 1.2"/>
    <axis xyz="-1 0 0"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.1 0 0.02"/>
      <mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="forearm"/>
    <child link="carriage"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-0.1" upper="0.3" effort="50" velocity="0.5"/>
  </joint>
  <link name="carriage">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="carriage"/>
    <child link="hand"/>
    <origin xyz="0 0.05 0.02" rpy="0.4 -0.3 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="3"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0.5"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="hand_to_tcp" type="fixed">
    <parent link="hand"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.12" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="tcp"/>
</robot>
)";

TEST(UrdfImport, HandWrittenUrdfMatchesKdlParser) {
  const std::string xml = kHandWritten;
  const Robot robot = robotFromUrdf(xml, "handmade.urdf");
  ASSERT_EQ(robot.dof(), 5);
  EXPECT_EQ(robot.name, "handmade_arm");
  EXPECT_EQ(robot.joints[0].name, "shoulder_pan");
  EXPECT_EQ(robot.joints[3].type, JointType::Prismatic);
  EXPECT_EQ(robot.joints[0].lower, -3.1);
  EXPECT_EQ(robot.joints[3].upper, 0.3);
  EXPECT_TRUE(std::isinf(robot.joints[2].lower)); // continuous
  const KDL::Chain chain = kdlChain(xml, "world", "tcp");
  ASSERT_EQ(chain.getNrOfJoints(), 5u);
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
  DynamicsData data;
  std::mt19937_64 rng(16);
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = randomQ(rng, robot);
    ASSERT_TRUE(samePose(toolPose(robot, q), kdlPose(chain, q))) << "sample " << s;
    // KDL folds the fixed link's mass into its own segments: an independent check of moving the
    // inertials into the DH frames.
    KDL::JntSpaceInertiaMatrix M(5);
    ASSERT_GE(dyn.JntToMass(toKdl(q), M), 0);
    ASSERT_TRUE(compareMatrices(massMatrix(robot, data, q), M.data, kTol)) << "sample " << s;
    KDL::JntArray G(5);
    ASSERT_GE(dyn.JntToGravity(toKdl(q), G), 0);
    ASSERT_TRUE(compareMatrices(gravityTorques(robot, data, q), G.data, kTol)) << "sample " << s;
  }
  // The fixed joint's link is part of the upper arm; the base's mass is fixed to the world.
  EXPECT_NEAR(robot.links[1].mass, 4.8, 1e-12);
  double total = 0;
  for (const Link& l : robot.links)
    total += l.mass;
  EXPECT_NEAR(total, 2.5 + 4.8 + 1.5 + 0.5 + 0.3, 1e-12);
}

std::string oneJoint(const std::string& joint, const std::string& extraLinks = "") {
  return "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>" + extraLinks + joint + "</robot>";
}

void expectError(const std::string& xml, const std::vector<std::string>& parts,
                 const UrdfImportOptions& options = {}) {
  try {
    importUrdf(xml, options, "bad.urdf");
    ADD_FAILURE() << "no error for\n" << xml;
  } catch (const UrdfError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.urdf: ", 0), 0u) << what;
    for (const std::string& p : parts)
      EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
  }
}

TEST(UrdfErrors, EachProblemIsNamed) {
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"0\" velocity=\"0\"/>";
  auto joint = [&](const std::string& type, const std::string& axis, const std::string& more = "") {
    return "<joint name=\"elbow\" type=\"" + type +
           "\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"" + axis + "\"/>" + limit + more +
           "</joint>";
  };
  expectError("<robot name=\"r\"><link name=\"a\">", {"malformed XML", "Error reading"});
  expectError("<robot name=\"r\">\n  <link name=\"a\"></robot>",
              {"malformed XML at line 2, column", "end tag"});
  expectError("", {"malformed XML"});
  expectError("<model name=\"r\"/>", {"<model>", "not <robot>"});
  expectError(oneJoint(joint("revolute", "0 0 0")), {"joint 'elbow'", "axis (0,0,0) is zero"});
  expectError(oneJoint(joint("prismatic", "0 2 0")),
              {"joint 'elbow'", "axis (0,2,0) is not a unit vector", "length 2"});
  expectError(oneJoint(joint("floating", "0 0 1")), {"joint 'elbow' is floating"});
  expectError(oneJoint(joint("planar", "0 0 1")), {"joint 'elbow' is planar"});
  expectError(oneJoint(joint("fixed", "0 0 1")), {"no revolute, continuous or prismatic joint"});
  expectError("<robot name=\"r\"><link name=\"a\"/></robot>", {"no revolute"});
  expectError(oneJoint("<joint name=\"elbow\" type=\"revolute\"><parent link=\"a\"/><child "
                       "link=\"b\"/><axis xyz=\"0 0 1\"/><limit lower=\"2\" upper=\"1\" "
                       "effort=\"0\" velocity=\"0\"/></joint>"),
              {"joint 'elbow'", "lower limit 2 is above the upper limit 1"});
  // A joint whose child link does not exist: urdfdom's reason, with the names.
  expectError("<robot name=\"r\"><link name=\"a\"/>" + joint("revolute", "0 0 1") + "</robot>",
              {"b"});
  // A tree with two arms: the tip is ambiguous, and the message lists the candidates.
  const std::string twoArms =
      oneJoint(joint("revolute", "0 0 1") +
                   "<joint name=\"side\" type=\"prismatic\"><parent link=\"a\"/><child "
                   "link=\"c\"/><axis xyz=\"1 0 0\"/>" + limit + "</joint>",
               "<link name=\"c\"/>");
  expectError(twoArms, {"tip of the arm is ambiguous", "2 arms", "'b', 'c'", "part at link 'a'"});
  try {
    importUrdf(twoArms);
    ADD_FAILURE() << "no error";
  } catch (const UrdfAmbiguousTip& e) {
    EXPECT_EQ(e.candidates, (std::vector<std::string>{"b", "c", "a"}));
  }
  UrdfImportOptions tipC;
  tipC.tip = "c";
  EXPECT_EQ(importUrdf(twoArms, tipC).robot.joints.front().name, "side");
  expectError(twoArms, {"there is no link 'nowhere'"}, UrdfImportOptions{"", "nowhere", false, {}});
  expectError(twoArms, {"link 'c' is not below link 'b'"}, UrdfImportOptions{"b", "c", false, {}});
  expectError(twoArms, {"there is no link 'x' (the root asked for)"},
              UrdfImportOptions{"x", "", false, {}});
  expectError(twoArms, {"has no revolute, continuous or prismatic joint"},
              UrdfImportOptions{"", "a", false, {}});
  // A link with two parents, and a loop (urdfdom leaks these; they are refused before it).
  expectError(oneJoint(joint("revolute", "0 0 1") +
                       "<joint name=\"again\" type=\"fixed\"><parent link=\"a\"/><child "
                       "link=\"b\"/></joint>"),
              {"link 'b' is the child of two joints ('elbow' and 'again')"});
  expectError(oneJoint(joint("revolute", "0 0 1") +
                       "<joint name=\"back\" type=\"fixed\"><parent link=\"b\"/><child "
                       "link=\"a\"/></joint>"),
              {"the joints form a loop through link"});
  // Two roots.
  expectError(oneJoint(joint("revolute", "0 0 1"), "<link name=\"c\"/>"), {"root"});
  // A mimic joint: a gripper's, left out when the tip is chosen, refused on a chosen chain.
  const std::string mimic = oneJoint(joint("revolute", "0 0 1") +
                                         "<joint name=\"finger\" type=\"revolute\"><parent "
                                         "link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 1\"/>" +
                                         limit + "<mimic joint=\"elbow\"/></joint>",
                                     "<link name=\"c\"/>");
  const UrdfImport withoutFinger = importUrdf(mimic);
  EXPECT_EQ(withoutFinger.tip, "b");
  EXPECT_EQ(withoutFinger.robot.dof(), 1);
  expectError(mimic, {"joint 'finger' mimics joint 'elbow'"}, UrdfImportOptions{"", "c", false, {}});
  // Bad inertials.
  const std::string negative =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><inertial><mass value=\"-1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>" +
      joint("revolute", "0 0 1") + "</robot>";
  expectError(negative, {"link 'b'", "mass -1 is negative"});
  const std::string unphysical =
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"3\"/></inertial></link>" +
      joint("revolute", "0 0 1") + "</robot>";
  expectError(unphysical, {"link 'b' inertia"});
  // Garbage numbers, as urdfdom reports them.
  expectError(oneJoint(joint("revolute", "0 0 x")), {"elbow"});
}

/// A URDF of links joined as `joints` lists them: {name, type, parent, child}; every link
/// named `heavy...` gets 1 kg.
std::string tree(const std::vector<std::array<std::string, 4>>& joints) {
  std::set<std::string> links;
  std::string body;
  for (const auto& [name, type, parent, child] : joints) {
    links.insert(parent);
    links.insert(child);
    body += "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
            "\"/><child link=\"" + child + "\"/><origin xyz=\"0 0.1 0.2\"/><axis xyz=\"0 1 0\"/>" +
            (type == "revolute" || type == "prismatic"
                 ? "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
                 : "") +
            "</joint>";
  }
  std::string xml = "<robot name=\"t\">";
  for (const std::string& l : links)
    xml += "<link name=\"" + l + "\">" +
           (l.rfind("heavy", 0) == 0
                ? "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
                  "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>"
                : "") +
           "</link>";
  return xml + body + "</robot>";
}

bool hasNote(const UrdfImport& i, const std::string& part) {
  for (const std::string& n : i.notes)
    if (n.find(part) != std::string::npos) return true;
  return false;
}

TEST(UrdfChainChoice, ToolFramesGrippersAndSideBodies) {
  // A UR-like end: two frames fixed to the last link; tool0 is preferred to ee_link.
  const std::string ur = tree({{"j1", "revolute", "base", "heavy1"},
                               {"j2", "continuous", "heavy1", "heavy2"},
                               {"ee_fixed", "fixed", "heavy2", "ee_link"},
                               {"tool_fixed", "fixed", "heavy2", "tool0"},
                               {"base_fixed", "fixed", "base", "base_frame"}});
  UrdfImport i = importUrdf(ur);
  EXPECT_EQ(i.tip, "tool0");
  EXPECT_TRUE(hasNote(i, "the tool is frame 'tool0', fixed to link 'heavy2'"));
  EXPECT_TRUE(hasNote(i, "continuous joint(s) 'j2' have no limits"));
  // Two frames of the same rank: the tool is the link, and the note says why.
  i = importUrdf(tree({{"j1", "revolute", "base", "heavy1"},
                       {"a", "fixed", "heavy1", "left_tool0"},
                       {"b", "fixed", "heavy1", "right_tool0"}}));
  EXPECT_EQ(i.tip, "heavy1");
  EXPECT_TRUE(hasNote(i, "several tool frames"));
  // A gripper jaw at the end of the chain (as the Unitree Z1's) is no seventh arm joint.
  i = importUrdf(tree({{"j1", "revolute", "base", "heavy1"},
                       {"stator", "fixed", "heavy1", "heavyStator"},
                       {"jointGripper", "revolute", "heavyStator", "heavyMover"}}));
  EXPECT_EQ(i.tip, "heavyStator");
  EXPECT_EQ(i.robot.dof(), 1);
  EXPECT_NEAR(i.robot.links[0].mass, 2.0, 1e-15); // the stator is carried, the jaw left out
  EXPECT_TRUE(hasNote(i, "without the gripper joint(s) 'jointGripper'"));
  EXPECT_TRUE(hasNote(i, "left out the moving side branch(es) at joint(s) 'jointGripper'"));
  UrdfImportOptions carry;
  carry.carryBranches = true;
  EXPECT_NEAR(importUrdf(tree({{"j1", "revolute", "base", "heavy1"},
                               {"jointGripper", "revolute", "heavy1", "heavyMover"}}),
                         carry)
                  .robot.links[0]
                  .mass,
              2.0, 1e-15);
  // A massive body fixed beside the chain (a camera on the upper arm) is carried by its link,
  // also when it is a leaf; a massless robot is said to be one.
  i = importUrdf(tree({{"j1", "revolute", "base", "heavy1"},
                       {"j2", "revolute", "heavy1", "heavy2"},
                       {"camera", "fixed", "heavy1", "heavyCamera"},
                       {"tip", "fixed", "heavy2", "flange"}}));
  EXPECT_EQ(i.tip, "flange");
  EXPECT_NEAR(i.robot.links[0].mass, 2.0, 1e-15);
  // A hand fixed beyond the last joint is on the chain; two bodies there end it at their link.
  EXPECT_EQ(importUrdf(tree({{"j1", "revolute", "base", "heavy1"},
                             {"f", "fixed", "heavy1", "flange"},
                             {"h", "fixed", "flange", "heavyHand"}}))
                .tip,
            "heavyHand");
  i = importUrdf(tree({{"j1", "revolute", "base", "heavy1"},
                       {"h", "fixed", "heavy1", "heavyHand"},
                       {"c", "fixed", "heavy1", "heavyCamera"}}));
  EXPECT_EQ(i.tip, "heavy1");
  EXPECT_TRUE(hasNote(i, "several bodies are fixed to link 'heavy1'"));
  EXPECT_NEAR(i.robot.links[0].mass, 3.0, 1e-15);
  // A tip named as the export names its own frames keeps its name; the others give way.
  const UrdfImport named = importUrdf(tree({{"j1", "revolute", "base", "heavy1"},
                                            {"f", "fixed", "heavy1", "link0"}}));
  EXPECT_EQ(named.tip, "link0");
  UrdfImportOptions again;
  again.tip = "link0";
  const UrdfImport back = importUrdf(robotToUrdf(named.robot), again);
  EXPECT_TRUE(samePose(toolPose(back.robot, Eigen::VectorXd::Constant(1, 0.3)),
                       toolPose(named.robot, Eigen::VectorXd::Constant(1, 0.3)), 1e-12));
  const std::string massless = tree({{"j1", "revolute", "base", "l1"}, {"j2", "revolute", "l1", "l2"}});
  EXPECT_TRUE(hasNote(importUrdf(massless), "the robot is massless"));
  EXPECT_TRUE(hasNote(importUrdf(tree({{"j1", "revolute", "base", "heavy1"},
                                       {"j2", "revolute", "heavy1", "l2"}})),
                      "the bodies moved by joint(s) 'j2' have no mass"));
}

TEST(UrdfErrors, AnInertialThatCannotBeReadIsRefusedNotDropped) {
  // urdfdom drops an <inertial> it cannot read: the link came in massless, with a false note.
  const std::string joint =
      "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
      "</joint>";
  const auto withInertial = [&](const std::string& mass, const std::string& ixx,
                                const std::string& xyz) {
    return "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><inertial><origin xyz=\"" +
           xyz + "\"/><mass value=\"" + mass + "\"/><inertia ixx=\"" + ixx +
           "\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>" +
           joint + "</robot>";
  };
  for (const char* bad : {"nan", "abc", "1e999", "inf", "", "1 2"})
    expectError(withInertial(bad, "1", "0 0 0"), {"link 'b'", "<mass value=", "not a finite number"});
  expectError(withInertial("2", "nan", "0 0 0"), {"link 'b'", "<inertia ixx=\"nan\">"});
  expectError(withInertial("2", "1", "0 nan 0"), {"link 'b'", "<origin xyz=", "3 finite numbers"});
  expectError(withInertial("2", "1", "0 0"), {"<origin xyz=", "3 finite numbers"});
  // Numbers as files write them pass.
  const Robot r = importUrdf(withInertial("2.5", "1e-3", "0 0 0.1")).robot;
  EXPECT_EQ(r.links[0].mass, 2.5);
  // Forms urdfdom reads are read alike (a sign, an exponent, white space before); a number
  // with anything after it urdfdom cannot read, so it is refused, not imported as no mass.
  for (const char* read : {"+2.5e0", " 2.5", "25e-1"})
    EXPECT_EQ(importUrdf(withInertial(read, "1", " 0  0 0.1 ")).robot.links[0].mass, 2.5) << read;
  for (const char* unread : {"2.5 ", " +2.5e0 ", "2.5kg"})
    expectError(withInertial(unread, "1", "0 0 0"), {"link 'b'", "not a finite number"});
}

TEST(UrdfErrors, TooManyJoints) {
  std::string xml = "<robot name=\"r\"><link name=\"l0\"/>";
  for (int i = 1; i <= kMaxJoints + 1; ++i)
    xml += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
           "\" type=\"continuous\"><parent link=\"l" + std::to_string(i - 1) +
           "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0.1 0 0\"/></joint>";
  expectError(xml + "</robot>", {"13 moving joints; at most 12"});
}

TEST(UrdfErrors, NestingIsLimitedBeforeTinyXmlRecurses) {
  auto nestedUrdf = [](int depth, const std::string& open) {
    std::string xml = "<robot name=\"r\">";
    for (int i = 0; i < depth; ++i)
      xml += open;
    for (int i = 0; i < depth; ++i)
      xml += "</a>";
    return xml + "<link name=\"l\"/></robot>";
  };
  // 40,000 nested elements used to crash import-urdf.
  for (const std::string& open : {std::string("<a>"), std::string("<a x=\"/>\">")}) {
    try {
      robotFromUrdf(nestedUrdf(40000, open), "deep.urdf");
      ADD_FAILURE() << "deep nesting was accepted";
    } catch (const UrdfError& e) {
      EXPECT_NE(std::string(e.what()).find("nested more than 100 deep"), std::string::npos)
          << e.what();
    }
  }
  // Within the limit the nesting is no reason to refuse (the file fails for what it is).
  try {
    robotFromUrdf(nestedUrdf(50, "<a>"), "ok.urdf");
  } catch (const UrdfError& e) {
    EXPECT_EQ(std::string(e.what()).find("nested more than"), std::string::npos) << e.what();
  }
  try {
    loadUrdf("/dev/zero");
    ADD_FAILURE();
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
}

TEST(UrdfImport, LongChainsOfFixedLinksImportInLinearTime) {
  // 20,000 massless fixed links around three revolute joints (the loop check walked from every
  // link to the root: 10,000 links took 9.5 s, now 0.2 s). And a loop at the far end of such a
  // chain is still found.
  auto chain = [](int n, bool loop) {
    std::string xml = "<robot name=\"chain\"><link name=\"l0\"/>";
    for (int i = 1; i <= n; ++i) {
      const bool moving = i == n / 3 || i == 2 * n / 3 || i == n;
      xml += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
             "\" type=\"" + (moving ? "revolute" : "fixed") + "\"><parent link=\"l" +
             std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
             "\"/><origin xyz=\"0 0 0.001\"/>" +
             (moving ? "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
                       "velocity=\"1\"/>"
                     : "") +
             "</joint>";
    }
    if (loop)
      xml += "<joint name=\"back\" type=\"fixed\"><parent link=\"l" + std::to_string(n) +
             "\"/><child link=\"l0\"/></joint>";
    return xml + "</robot>";
  };
  const auto start = std::chrono::steady_clock::now();
  const Robot robot = robotFromUrdf(chain(20000, false), "chain.urdf");
  std::printf("20,000 fixed links imported in %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  EXPECT_EQ(robot.dof(), 3);
  try {
    robotFromUrdf(chain(20000, true), "loop.urdf");
    ADD_FAILURE() << "the loop was not found";
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("loop"), std::string::npos) << e.what();
  }
}

TEST(UrdfErrors, FilesThatCannotBeRead) {
  try {
    loadUrdf("/nonexistent/robot.urdf");
    ADD_FAILURE();
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf: cannot open"),
              std::string::npos);
  }
}

} // namespace
} // namespace ms::test
