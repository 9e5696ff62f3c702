// The URDF files of real arms in tests/urdf/real/ (sources and licences in its README), each
// imported with the chain the importer chooses and checked against kdl_parser on the original
// file: FK, the Jacobian, M and G at random q. Bodies carried from side branches are checked
// against KDL's tree dynamics (which holds every body of the tree); the plain import against
// KDL's chain of the same links. Then the project file and the URDF export, read back.

#include "dynamics/dynamics.hpp"
#include "io/project_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/jacobian.hpp"
#include "urdf/urdf_export.hpp"
#include "urdf/urdf_import.hpp"
#include "urdf/urdf_model.hpp"
#include "urdf_test_support.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <urdf_parser/urdf_parser.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace ms::test {
namespace {

std::string realFile(const std::string& name) {
  return std::string(MS_REAL_URDF_DIR) + "/" + name;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct RealArm {
  std::string file;
  std::string root, tip; ///< the chain the importer is expected to choose
  int dof;
  bool massive; ///< the file has inertials on the chain
};

std::ostream& operator<<(std::ostream& out, const RealArm& a) {
  return out << a.file;
}

/// The tree index of each of the robot's joints.
std::vector<unsigned> treeIndices(const KDL::Tree& tree, const Robot& robot) {
  std::vector<unsigned> out(static_cast<std::size_t>(robot.dof()), 0);
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Joint& j = GetTreeElementSegment(element).getJoint();
    for (int i = 0; i < robot.dof(); ++i)
      if (j.getType() != KDL::Joint::None && robot.joints[i].name == j.getName())
        out[static_cast<std::size_t>(i)] = GetTreeElementQNr(element);
  }
  return out;
}

/// Values for a KDL tree's joints: the robot's q by joint name, `others` by name, 0 elsewhere.
KDL::JntArray treeQ(const KDL::Tree& tree, const Robot& robot, const Eigen::VectorXd& q,
                    const std::map<std::string, double>& others = {}) {
  KDL::JntArray out(tree.getNrOfJoints());
  const std::vector<unsigned> index = treeIndices(tree, robot);
  for (int i = 0; i < robot.dof(); ++i)
    out(index[static_cast<std::size_t>(i)]) = q(i);
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Joint& j = GetTreeElementSegment(element).getJoint();
    const auto o = others.find(j.getName());
    if (j.getType() != KDL::Joint::None && o != others.end())
      out(GetTreeElementQNr(element)) = o->second;
  }
  return out;
}

/// M and G of `robot` against KDL's tree dynamics of the whole file, the side joints at
/// `sideJoints` (others 0) and not accelerated: the tree's every body, carried rigidly.
void expectTreeDynamics(const std::string& xml, const Robot& robot,
                        const std::map<std::string, double>& sideJoints) {
  KDL::Tree kdlTree;
  ASSERT_TRUE(kdl_parser::treeFromString(xml, kdlTree));
  KDL::TreeIdSolver_RNE gravity(kdlTree, KDL::Vector(0, 0, -9.81));
  KDL::TreeIdSolver_RNE inertia(kdlTree, KDL::Vector::Zero());
  const std::vector<unsigned> index = treeIndices(kdlTree, robot);
  const unsigned nt = kdlTree.getNrOfJoints();
  KDL::JntArray zero(nt), tau(nt);
  DynamicsData data;
  std::mt19937_64 rng(22);
  for (int s = 0; s < 10; ++s) {
    const Eigen::VectorXd q = randomQ(rng, robot);
    const KDL::JntArray qt = treeQ(kdlTree, robot, q, sideJoints);
    ASSERT_GE(gravity.CartToJnt(qt, zero, zero, KDL::WrenchMap(), tau), 0);
    const Eigen::VectorXd G = gravityTorques(robot, data, q);
    for (int i = 0; i < robot.dof(); ++i)
      EXPECT_NEAR(G(i), tau(index[static_cast<std::size_t>(i)]), kTol) << "G" << i << " s" << s;
    const JointMatrix M = massMatrix(robot, data, q);
    for (int k = 0; k < robot.dof(); ++k) {
      KDL::JntArray qdd(nt);
      qdd(index[static_cast<std::size_t>(k)]) = 1.0;
      ASSERT_GE(inertia.CartToJnt(qt, zero, qdd, KDL::WrenchMap(), tau), 0);
      for (int i = 0; i < robot.dof(); ++i)
        EXPECT_NEAR(M(i, k), tau(index[static_cast<std::size_t>(i)]), kTol)
            << "M(" << i << "," << k << ") s" << s;
    }
  }
}

class RealUrdf : public ::testing::TestWithParam<RealArm> {};

TEST_P(RealUrdf, ImportsTheArmAndAgreesWithKdl) {
  const RealArm& arm = GetParam();
  const std::string xml = readText(realFile(arm.file));
  ASSERT_FALSE(xml.empty()) << arm.file;
  const UrdfImport imported = importUrdf(xml, {}, arm.file);
  EXPECT_EQ(imported.root, arm.root);
  EXPECT_EQ(imported.tip, arm.tip);
  const Robot& robot = imported.robot;
  ASSERT_EQ(robot.dof(), arm.dof);
  double mass = 0;
  for (const Link& l : robot.links)
    mass += l.mass;
  EXPECT_EQ(mass > 0, arm.massive);
  bool saidMassless = false;
  for (const std::string& note : imported.notes)
    saidMassless = saidMassless || note.find("massless") != std::string::npos;
  EXPECT_EQ(saidMassless, !arm.massive);

  const KDL::Chain chain = kdlChain(xml, arm.root, arm.tip);
  ASSERT_EQ(chain.getNrOfJoints(), static_cast<unsigned>(arm.dof));
  KDL::ChainDynParam dyn(chain, KDL::Vector(0, 0, -9.81));
  KDL::ChainJntToJacSolver jacobian(chain);
  DynamicsData data;
  std::mt19937_64 rng(21);
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = randomQ(rng, robot);
    ASSERT_TRUE(samePose(toolPose(robot, q), kdlPose(chain, q), 1e-12)) << "sample " << s;
    KDL::Jacobian Jk(chain.getNrOfJoints());
    ASSERT_GE(jacobian.JntToJac(toKdl(q), Jk), 0);
    Jacobian J;
    KinematicsData kin;
    geometricJacobian(robot, q, kin, J);
    ASSERT_TRUE(compareMatrices(J, Jk.data, 1e-12)) << "J, sample " << s;
    KDL::JntSpaceInertiaMatrix M(chain.getNrOfJoints());
    ASSERT_GE(dyn.JntToMass(toKdl(q), M), 0);
    ASSERT_TRUE(compareMatrices(massMatrix(robot, data, q), M.data, kTol)) << "M, sample " << s;
    KDL::JntArray G(chain.getNrOfJoints());
    ASSERT_GE(dyn.JntToGravity(toKdl(q), G), 0);
    ASSERT_TRUE(compareMatrices(gravityTorques(robot, data, q), G.data, kTol))
        << "G, sample " << s;
  }
}

TEST_P(RealUrdf, NoValueIsLeftoverRounding) {
  // A centre of mass on an axis is 0, not -2.22e-16: every imported length and inertia is 0 or
  // clearly not rounding.
  const RealArm& arm = GetParam();
  for (const bool carry : {false, true}) {
    UrdfImportOptions options;
    options.carryBranches = carry;
    const Robot robot = importUrdf(readText(realFile(arm.file)), options, arm.file).robot;
    const auto clean = [](double v, double scale) { return v == 0.0 || std::abs(v) > 1e-14 * scale; };
    for (const Joint& j : robot.joints)
      for (double v : {j.a, j.d, j.theta, j.offset, j.alpha})
        EXPECT_TRUE(clean(v, 1.0)) << arm.file << " joint " << j.name << ": " << v;
    for (const Link& l : robot.links) {
      for (int r = 0; r < 3; ++r)
        EXPECT_TRUE(clean(l.com(r), 1.0)) << arm.file << " link " << l.name << ": " << l.com(r);
      const double moment = l.inertia.diagonal().cwiseAbs().maxCoeff();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          EXPECT_TRUE(clean(l.inertia(r, c), moment))
              << arm.file << " link " << l.name << ": I" << r << c << " = " << l.inertia(r, c);
    }
    for (int r = 0; r < 3; ++r) {
      EXPECT_TRUE(clean(robot.tool.translation()(r), 1.0)) << arm.file << " tool";
      EXPECT_TRUE(clean(robot.base.translation()(r), 1.0)) << arm.file << " base";
    }
  }
}

TEST_P(RealUrdf, CarriedBranchesMatchKdlTreeDynamics) {
  const RealArm& arm = GetParam();
  const std::string xml = readText(realFile(arm.file));
  UrdfImportOptions options;
  options.carryBranches = true;
  // Fingers a little open where the file has them (other side joints stay at 0).
  const Robot plain = importUrdf(xml, {}, arm.file).robot;
  std::map<std::string, double> sideJoints;
  for (const UrdfTreeLink& l : urdfTree(xml).links) {
    bool onChain = false;
    for (const Joint& j : plain.joints)
      onChain = onChain || j.name == l.joint;
    if (!onChain && (l.jointType == "prismatic" || l.joint.find("finger") != std::string::npos))
      sideJoints[l.joint] = 0.02;
  }
  options.branchPositions = sideJoints;
  const Robot robot = importUrdf(xml, options, arm.file).robot;
  ASSERT_EQ(robot.dof(), arm.dof);

  expectTreeDynamics(xml, robot, sideJoints);
}

TEST_P(RealUrdf, TheProjectFileAndTheExportKeepEveryTransform) {
  const RealArm& arm = GetParam();
  const std::string xml = readText(realFile(arm.file));
  const Robot robot = importUrdf(xml, {}, arm.file).robot;
  Project project;
  project.robots.push_back(robot);
  const Robot stored = parseProject(serializeProject(project)).robots.front();
  const KDL::Chain chain = kdlChain(xml, arm.root, arm.tip);
  std::mt19937_64 rng(23);
  for (int s = 0; s < 10; ++s) {
    const Eigen::VectorXd q = randomQ(rng, robot);
    ASSERT_TRUE(samePose(toolPose(stored, q), kdlPose(chain, q), 1e-12)) << "sample " << s;
  }
  // Names, limits, damping, shapes survive the project file (poses to rounding).
  expectSameRobot(stored, robot);

  // The export: check_urdf reads it, and its chain is the original one.
  const std::string exported = robotToUrdf(robot);
  const std::string path = ::testing::TempDir() + "/ms-real-" + arm.file;
  {
    std::ofstream out(path);
    out << exported;
  }
  const auto [status, output] = runCommand(std::string("'") + MS_CHECK_URDF + "' '" + path + "'");
  EXPECT_EQ(status, 0) << output;
  std::filesystem::remove(path);
  const UrdfChain exportedChain = chooseUrdfChain(exported); // the names are kept
  EXPECT_EQ(exportedChain.root, arm.root);
  EXPECT_EQ(exportedChain.tip, arm.tip);
  const KDL::Chain back = kdlChain(exported, arm.root, arm.tip);
  ASSERT_EQ(back.getNrOfJoints(), chain.getNrOfJoints());
  for (int s = 0; s < 10; ++s) {
    const Eigen::VectorXd q = randomQ(rng, robot);
    ASSERT_TRUE(samePose(kdlPose(back, q), kdlPose(chain, q), 1e-12)) << "sample " << s;
  }
}

TEST(RealUrdfChains, APandaEndingAtItsFlangeCarriesTheHand) {
  const std::string xml = readText(realFile("panda.urdf"));
  UrdfImportOptions options;
  options.tip = "panda_link8";
  // Without carrying: the hand, fixed beyond the tip, is carried; the fingers are left out.
  const UrdfImport plain = importUrdf(xml, options, "panda.urdf");
  bool named = false;
  for (const std::string& note : plain.notes)
    named = named || (note.find("left out") != std::string::npos &&
                      note.find("'panda_finger_joint1'") != std::string::npos &&
                      note.find("mimic of 'panda_finger_joint1'") != std::string::npos);
  EXPECT_TRUE(named);
  const double link7 = 0.735522, hand = 0.73, finger = 0.015; // the file's masses
  EXPECT_NEAR(plain.robot.links.back().mass, link7 + hand, 1e-12);
  // Carried, fingers 3 cm open: against the tree.
  options.carryBranches = true;
  options.branchPositions = {{"panda_finger_joint1", 0.03}, {"panda_finger_joint2", 0.03}};
  const Robot robot = importUrdf(xml, options, "panda.urdf").robot;
  EXPECT_NEAR(robot.links.back().mass, link7 + hand + 2 * finger, 1e-12);
  expectTreeDynamics(xml, robot, options.branchPositions);
}

TEST(RealUrdfChains, TheChainCanStartAndEndWhereTheUserSays) {
  const std::string xml = readText(realFile("ur5.urdf"));
  UrdfImportOptions options;
  options.root = "shoulder_link";
  options.tip = "wrist_2_link";
  const UrdfImport part = importUrdf(xml, options, "ur5.urdf");
  EXPECT_EQ(part.robot.dof(), 4); // shoulder_lift .. wrist_2
  EXPECT_EQ(part.robot.joints.front().name, "shoulder_lift_joint");
  const KDL::Chain chain = kdlChain(xml, "shoulder_link", "wrist_2_link");
  std::mt19937_64 rng(24);
  for (int s = 0; s < 10; ++s) {
    const Eigen::VectorXd q = randomQ(rng, part.robot);
    ASSERT_TRUE(samePose(toolPose(part.robot, q), kdlPose(chain, q), 1e-12)) << "sample " << s;
  }
  options.tip = "base";
  EXPECT_THROW(importUrdf(xml, options, "ur5.urdf"), UrdfError); // not below shoulder_link
  options.tip = "no_such_link";
  EXPECT_THROW(importUrdf(xml, options, "ur5.urdf"), UrdfError);
}

/// Every visual and collision shape of a URDF document with its world pose at joint values
/// given by name (others 0), from KDL's tree FK.
struct PlacedShape {
  std::string link, what; // what: "visual mesh FILE", "collision box", ...
  Eigen::Isometry3d pose;
};

Eigen::Isometry3d poseOf(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

std::string describe(const urdf::Geometry& g) {
  switch (g.type) {
  case urdf::Geometry::MESH: return "mesh " + static_cast<const urdf::Mesh&>(g).filename;
  case urdf::Geometry::BOX: return "box";
  case urdf::Geometry::CYLINDER: return "cylinder";
  default: return "sphere";
  }
}

std::vector<PlacedShape> placedShapes(const std::string& xml,
                                      const std::map<std::string, double>& q) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromString(xml, tree));
  KDL::JntArray qt(tree.getNrOfJoints());
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Joint& j = GetTreeElementSegment(element).getJoint();
    if (const auto v = q.find(j.getName()); j.getType() != KDL::Joint::None && v != q.end())
      qt(GetTreeElementQNr(element)) = v->second;
  }
  KDL::TreeFkSolverPos_recursive fk(tree);
  std::vector<PlacedShape> out;
  for (const auto& [name, link] : model->links_) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (name != model->getRoot()->name) {
      KDL::Frame f;
      EXPECT_GE(fk.JntToCart(qt, f, name), 0) << name;
      X = fromKdl(f);
    }
    for (const auto& v : link->visual_array)
      out.push_back({name, "visual " + describe(*v->geometry), X * poseOf(v->origin)});
    for (const auto& c : link->collision_array)
      out.push_back({name, "collision " + describe(*c->geometry), X * poseOf(c->origin)});
  }
  return out;
}

TEST_P(RealUrdf, TheExportKeepsNamesShapesAndLimits) {
  const RealArm& arm = GetParam();
  const std::string xml = readText(realFile(arm.file));
  const UrdfImport imported = importUrdf(xml, {}, arm.file);
  const Robot& robot = imported.robot;
  const std::string exported = robotToUrdf(robot);
  const urdf::ModelInterfaceSharedPtr original = urdf::parseURDF(xml), back = urdf::parseURDF(exported);
  ASSERT_TRUE(original && back);
  // Names: the root, every link of the chain, the tool frame.
  EXPECT_TRUE(back->getLink(arm.root)) << arm.root;
  EXPECT_TRUE(back->getLink(arm.tip)) << arm.tip;
  EXPECT_EQ(chooseUrdfChain(exported).tip, arm.tip);
  for (const Link& l : robot.links)
    EXPECT_TRUE(back->getLink(l.name)) << l.name;
  // Limits, damping and friction of every joint as the file has them.
  for (const Joint& j : robot.joints) {
    const urdf::JointConstSharedPtr a = original->getJoint(j.name), b = back->getJoint(j.name);
    ASSERT_TRUE(a && b) << j.name;
    ASSERT_TRUE(a->limits && b->limits) << j.name;
    if (a->type != urdf::Joint::CONTINUOUS) {
      EXPECT_EQ(b->limits->lower, a->limits->lower) << j.name;
      EXPECT_EQ(b->limits->upper, a->limits->upper) << j.name;
    }
    EXPECT_EQ(b->limits->velocity, a->limits->velocity > 0 ? a->limits->velocity : kUrdfUnboundedLimit);
    EXPECT_EQ(b->limits->effort, a->limits->effort > 0 ? a->limits->effort : kUrdfUnboundedLimit);
    EXPECT_EQ(b->dynamics ? b->dynamics->damping : 0.0, a->dynamics ? a->dynamics->damping : 0.0);
    EXPECT_EQ(b->dynamics ? b->dynamics->friction : 0.0, a->dynamics ? a->dynamics->friction : 0.0);
  }
  // Every shape at the same place in the world as in the original, at random q; the shapes of
  // the left-out branches (fingers) are the only ones missing.
  std::set<std::string> leftOut;
  const UrdfTree tree = urdfTree(xml);
  std::vector<char> out(tree.links.size(), 0);
  for (std::size_t i = 0; i < tree.links.size(); ++i) {
    const UrdfTreeLink& l = tree.links[i];
    bool onChain = l.parent < 0 || l.jointType == "fixed";
    for (const Joint& j : robot.joints)
      onChain = onChain || j.name == l.joint;
    out[i] = !onChain || (l.parent >= 0 && out[static_cast<std::size_t>(l.parent)]);
    if (out[i]) leftOut.insert(l.name);
  }
  std::mt19937_64 rng(25);
  for (int s = 0; s < 5; ++s) {
    const Eigen::VectorXd q = randomQ(rng, robot);
    std::map<std::string, double> byName;
    for (int i = 0; i < robot.dof(); ++i)
      byName[robot.joints[i].name] = q(i);
    const std::vector<PlacedShape> before = placedShapes(xml, byName), after = placedShapes(exported, byName);
    std::size_t expected = 0;
    for (const PlacedShape& p : before)
      expected += leftOut.count(p.link) ? 0 : 1;
    ASSERT_EQ(after.size(), expected);
    for (const PlacedShape& p : after) {
      bool found = false;
      for (const PlacedShape& o : before)
        found = found || (o.what == p.what && samePose(o.pose, p.pose, 1e-12));
      EXPECT_TRUE(found) << p.what << " on " << p.link << ", sample " << s;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Arms, RealUrdf,
    ::testing::Values(RealArm{"ur5.urdf", "world", "tool0", 6, true},
                      RealArm{"panda.urdf", "panda_link0", "panda_hand_tcp", 7, true},
                      RealArm{"iiwa14.urdf", "base_link", "tool0", 7, false},
                      RealArm{"iiwa7.urdf", "lbr_iiwa_link_0", "lbr_iiwa_link_7", 7, true},
                      RealArm{"jaco2_j2n6s300.urdf", "world", "j2n6s300_end_effector", 6, true},
                      RealArm{"fanuc_m10ia.urdf", "base_link", "tool0", 6, false},
                      RealArm{"z1.urdf", "world", "link06", 6, true},
                      RealArm{"kinova_gen3.urdf", "base_link", "end_effector_link", 7, true},
                      RealArm{"staubli_rx160.urdf", "base_link", "tool0", 6, true},
                      RealArm{"puma560.urdf", "link1", "link7", 6, false}),
    [](const ::testing::TestParamInfo<RealArm>& p) {
      std::string name = p.param.file.substr(0, p.param.file.find('.'));
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

} // namespace
} // namespace ms::test
