// Robot -> urdfdom model -> URDF text (the layout is documented in urdf_export.hpp).

#include "urdf/urdf_export.hpp"
#include "urdf/urdf_model.hpp"

#include "io/atomic_file.hpp"
#include "kinematics/arm_geometry.hpp"
#include "model/validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace ms {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr const char* kMaterial = "manipulator_studio_grey";

urdf::Pose toPose(const Isometry3d& X) {
  urdf::Pose p;
  const Vector3d& t = X.translation();
  p.position = urdf::Vector3(t.x(), t.y(), t.z());
  const Eigen::Quaterniond q(X.linear());
  p.rotation = urdf::Rotation(q.x(), q.y(), q.z(), q.w());
  return p;
}

Isometry3d rotZ(double angle) {
  return Isometry3d(Eigen::AngleAxisd(angle, Vector3d::UnitZ()));
}
Isometry3d rotX(double angle) {
  return Isometry3d(Eigen::AngleAxisd(angle, Vector3d::UnitX()));
}
Isometry3d trans(double x, double y, double z) {
  return Isometry3d(Eigen::Translation3d(x, y, z));
}

double bound(double v) {
  return std::isinf(v) ? std::copysign(kUrdfUnboundedLimit, v) : v;
}

bool hasShapes(const Robot& robot) {
  if (!robot.baseShapes.empty()) return true;
  for (const Link& l : robot.links)
    if (!l.shapes.empty()) return true;
  return false;
}

class Builder {
public:
  explicit Builder(const Robot& robot) : m_model(std::make_shared<urdf::ModelInterface>()) {
    m_model->name_ = robot.name.empty() ? "robot" : robot.name;
    auto grey = std::make_shared<urdf::Material>();
    grey->name = kMaterial;
    grey->color.r = 0.7f;
    grey->color.g = 0.7f;
    grey->color.b = 0.72f;
    grey->color.a = 1.0f;
    m_model->materials_[kMaterial] = grey;
    m_radius = std::max(0.01 * lengthScale(robot), 1e-3);
  }

  urdf::ModelInterfaceSharedPtr model() const { return m_model; }

  /// A new link called `wanted`, or `wanted_2`, ... when another link has that name.
  urdf::LinkSharedPtr link(const std::string& wanted) {
    auto l = std::make_shared<urdf::Link>();
    const std::string name = uniqueName(
        wanted, [&](const std::string& n) { return m_model->links_.count(n) > 0; }, "_");
    l->name = name;
    m_model->links_[name] = l;
    if (!m_model->root_link_) m_model->root_link_ = l;
    return l;
  }

  /// A joint name that no other joint has: `wanted`, else `wanted_2`, `wanted_3`, ...
  std::string reserve(const std::string& wanted) {
    const std::string name =
        uniqueName(wanted, [&](const std::string& n) { return m_jointNames.count(n) > 0; }, "_");
    m_jointNames.insert(name);
    return name;
  }

  urdf::JointSharedPtr joint(const std::string& name, int type, const urdf::LinkSharedPtr& parent,
                             const urdf::LinkSharedPtr& child, const Isometry3d& origin) {
    auto j = std::make_shared<urdf::Joint>();
    j->name = name;
    j->type = static_cast<decltype(j->type)>(type);
    j->parent_link_name = parent->name;
    j->child_link_name = child->name;
    j->parent_to_joint_origin_transform = toPose(origin);
    m_model->joints_[name] = j;
    parent->child_joints.push_back(j);
    parent->child_links.push_back(child);
    child->parent_joint = j;
    child->setParent(parent);
    return j;
  }

  /// A cylinder from p0 to p1 (in the link's frame) as a visual and a collision of the link.
  void segment(urdf::Link& link, const Vector3d& p0, const Vector3d& p1) {
    const double length = (p1 - p0).norm();
    if (length < 1e-12) return;
    Isometry3d X = Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), p1 - p0).toRotationMatrix();
    X.translation() = 0.5 * (p0 + p1);
    auto cylinder = std::make_shared<urdf::Cylinder>();
    cylinder->radius = m_radius;
    cylinder->length = length;
    auto visual = std::make_shared<urdf::Visual>();
    visual->origin = toPose(X);
    visual->geometry = cylinder;
    visual->material_name = kMaterial;
    visual->material = m_model->materials_[kMaterial];
    auto collision = std::make_shared<urdf::Collision>();
    collision->origin = visual->origin;
    collision->geometry = cylinder;
    if (!link.visual) link.visual = visual;
    link.visual_array.push_back(visual);
    if (!link.collision) link.collision = collision;
    link.collision_array.push_back(collision);
  }

  /// A robot's kept shape (import of a URDF) as a visual or a collision of `link`.
  void shape(urdf::Link& link, const Shape& s) {
    urdf::GeometrySharedPtr g;
    switch (s.kind) {
    case Shape::Kind::Mesh: {
      auto m = std::make_shared<urdf::Mesh>();
      m->filename = s.mesh;
      m->scale = urdf::Vector3(s.size.x(), s.size.y(), s.size.z());
      g = m;
      break;
    }
    case Shape::Kind::Box: {
      auto b = std::make_shared<urdf::Box>();
      b->dim = urdf::Vector3(s.size.x(), s.size.y(), s.size.z());
      g = b;
      break;
    }
    case Shape::Kind::Cylinder: {
      auto c = std::make_shared<urdf::Cylinder>();
      c->radius = s.radius;
      c->length = s.length;
      g = c;
      break;
    }
    case Shape::Kind::Sphere: {
      auto sp = std::make_shared<urdf::Sphere>();
      sp->radius = s.radius;
      g = sp;
      break;
    }
    }
    if (s.collision) {
      auto collision = std::make_shared<urdf::Collision>();
      collision->origin = toPose(s.origin);
      collision->geometry = g;
      if (!link.collision) link.collision = collision;
      link.collision_array.push_back(collision);
      return;
    }
    auto visual = std::make_shared<urdf::Visual>();
    visual->origin = toPose(s.origin);
    visual->geometry = g;
    if (s.hasColor) {
      // A document-wide material of that name and colour (a name used with two colours, as in
      // two merged files, gets `_2`, ...).
      urdf::Color c;
      c.r = static_cast<float>(s.color[0]);
      c.g = static_cast<float>(s.color[1]);
      c.b = static_cast<float>(s.color[2]);
      c.a = static_cast<float>(s.color[3]);
      auto same = [&](const urdf::MaterialSharedPtr& m) {
        return m->color.r == c.r && m->color.g == c.g && m->color.b == c.b && m->color.a == c.a;
      };
      const std::string name = uniqueName(
          s.material.empty() ? "material" : s.material,
          [&](const std::string& n) {
            const auto it = m_model->materials_.find(n);
            return it != m_model->materials_.end() && !same(it->second);
          },
          "_");
      urdf::MaterialSharedPtr& material = m_model->materials_[name];
      if (!material) {
        material = std::make_shared<urdf::Material>();
        material->name = name;
        material->color = c;
      }
      visual->material_name = name;
      visual->material = material;
    }
    if (!link.visual) link.visual = visual;
    link.visual_array.push_back(visual);
  }

private:
  urdf::ModelInterfaceSharedPtr m_model;
  std::set<std::string> m_jointNames;
  double m_radius = 0.01;
};

void setInertial(urdf::Link& link, const Link& l) {
  if (l.mass == 0.0 && l.inertia.isZero(0.0)) return;
  auto in = std::make_shared<urdf::Inertial>();
  in->origin.position = urdf::Vector3(l.com.x(), l.com.y(), l.com.z());
  in->mass = l.mass;
  const Eigen::Matrix3d& I = l.inertia;
  in->ixx = I(0, 0);
  in->ixy = I(0, 1);
  in->ixz = I(0, 2);
  in->iyy = I(1, 1);
  in->iyz = I(1, 2);
  in->izz = I(2, 2);
  link.inertial = in;
}

} // namespace

urdf::ModelInterfaceSharedPtr robotToUrdfModel(const Robot& robot) {
  requireValid(robot);
  Builder b(robot);
  const int n = robot.dof();
  // The robot's joint names first, so that they survive unchanged when they are unique.
  std::vector<std::string> jointNames;
  for (int i = 0; i < n; ++i)
    jointNames.push_back(b.reserve(robot.joints[i].name.empty() ? "joint" + std::to_string(i + 1)
                                                                : robot.joints[i].name));

  urdf::LinkSharedPtr world = b.link(robot.baseName.empty() ? "base_link" : robot.baseName);
  const std::string toolName = robot.toolName.empty() ? "tool" : robot.toolName;
  // The tool frame's name first, so that a generated name (`link0`, `<name>_axis`) cannot take
  // it: an imported robot's tip is found again by its name.
  urdf::LinkSharedPtr tool = b.link(toolName);
  urdf::LinkSharedPtr previous = b.link("link0");
  b.joint(b.reserve("base_joint"), urdf::Joint::FIXED, world, previous, robot.base);
  // The URDF link that carries each link of the arm's geometry, and its pose at q = 0.
  std::vector<urdf::LinkSharedPtr> carrier{previous};
  std::vector<Isometry3d> carrierPose{robot.base};
  Isometry3d pose = robot.base; // of `previous`
  std::vector<urdf::LinkSharedPtr> frames; // the link whose frame is {S_i}, i = 1..n
  const bool standard = robot.convention == DhConvention::Standard;
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints[i];
    const std::string index = std::to_string(i + 1);
    const std::string& own = robot.links[i].name;
    // The DH frame {S_i} is not the URDF link's own frame; when the tool frame has the link's
    // name (a chain imported up to that link), the tool keeps it, exactly where it was.
    const std::string linkName =
        own.empty() ? "link" + index : (own == toolName ? own + "_dh" : own);
    // The part of the row before the joint's motion, and (standard DH) the part after it.
    const Isometry3d slide =
        j.isRevolute() ? rotZ(j.offset) * trans(0, 0, j.d) : rotZ(j.theta) * trans(0, 0, j.offset);
    const Isometry3d twist = rotX(j.alpha) * trans(j.a, 0, 0); // = Tx(a) Rx(alpha), commuting
    urdf::LinkSharedPtr moved = b.link(standard ? linkName + "_axis" : linkName);
    const int type = j.isRevolute()
                         ? (std::isinf(j.lower) && std::isinf(j.upper) ? urdf::Joint::CONTINUOUS
                                                                       : urdf::Joint::REVOLUTE)
                         : urdf::Joint::PRISMATIC;
    const Isometry3d origin = standard ? slide : twist * slide;
    urdf::JointSharedPtr joint = b.joint(jointNames[i], type, previous, moved, origin);
    joint->axis = urdf::Vector3(0.0, 0.0, j.sign);
    joint->limits = std::make_shared<urdf::JointLimits>();
    if (type != urdf::Joint::CONTINUOUS) {
      joint->limits->lower = bound(j.lower);
      joint->limits->upper = bound(j.upper);
    }
    joint->limits->velocity = bound(j.velocityLimit);
    joint->limits->effort = bound(j.effortLimit);
    if (j.damping != 0.0 || j.friction != 0.0) {
      joint->dynamics = std::make_shared<urdf::JointDynamics>();
      joint->dynamics->damping = j.damping;
      joint->dynamics->friction = j.friction;
    }
    pose = pose * origin;
    carrier.push_back(moved);
    carrierPose.push_back(pose);
    if (standard) {
      urdf::LinkSharedPtr frame = b.link(linkName);
      b.joint(b.reserve(linkName + "_dh"), urdf::Joint::FIXED, moved, frame, twist);
      moved = frame;
      pose = pose * twist;
    }
    setInertial(*moved, robot.links[i]);
    frames.push_back(moved);
    previous = moved;
  }
  b.joint(b.reserve(toolName + "_joint"), urdf::Joint::FIXED, previous, tool, robot.tool);

  // The shapes an imported robot kept, in the frames they were re-expressed in (the base's
  // in the world frame, each link's in {S_i}); the drawn arm only when there are none.
  if (hasShapes(robot)) {
    for (const Shape& s : robot.baseShapes)
      b.shape(*world, s);
    for (int i = 0; i < n; ++i)
      for (const Shape& s : robot.links[i].shapes)
        b.shape(*frames[static_cast<std::size_t>(i)], s);
    return b.model();
  }

  // Visuals: the arm's geometry (the one the 3D view draws) at q = 0, in the frame of the link
  // that carries each segment. A prismatic joint's stroke changes with q and is not drawn.
  KinematicsData kin;
  forwardKinematics(robot, Eigen::VectorXd::Zero(n), kin);
  ArmGeometry arm;
  armGeometry(robot, kin, Eigen::VectorXd::Zero(n), 1e-12, arm);
  for (const ArmSegment& s : arm.segments) {
    if (s.travel) continue;
    const Isometry3d toLink = carrierPose[static_cast<std::size_t>(s.link)].inverse();
    b.segment(*carrier[static_cast<std::size_t>(s.link)], toLink * s.from, toLink * s.to);
  }
  return b.model();
}

std::vector<std::string> urdfExportNotes(const Robot& robot) {
  std::vector<std::string> velocity, effort;
  for (const Joint& j : robot.joints) {
    if (std::isinf(j.velocityLimit)) velocity.push_back("'" + j.name + "'");
    if (std::isinf(j.effortLimit)) effort.push_back("'" + j.name + "'");
  }
  std::vector<std::string> notes;
  const std::string unlimited = std::to_string(static_cast<long>(kUrdfUnboundedLimit));
  if (!velocity.empty())
    notes.push_back("no velocity limit is known for joint(s) " + listOf(velocity) +
                    "; written as " + unlimited + " (unlimited), not 0");
  if (!effort.empty())
    notes.push_back("no effort limit is known for joint(s) " + listOf(effort) + "; written as " +
                    unlimited + " (unlimited), not 0");
  // URDF has no drives: say what is left out rather than drop it silently.
  std::vector<std::string> driven;
  double mass = 0.0;
  for (int j = 0; j < robot.dof(); ++j)
    if (const Drive* d = robot.drive(j)) {
      driven.push_back("'" + robot.joints[static_cast<std::size_t>(j)].name + "'");
      mass += d->mass();
    }
  if (!driven.empty()) {
    char kg[32];
    std::snprintf(kg, sizeof kg, "%.4g", mass);
    notes.push_back("the drives of joint(s) " + listOf(driven) + " are not written (URDF has no "
                    "drives): their " + kg + " kg, armature and friction are not in the links' "
                    "inertials; the project file keeps them");
  }
  return notes;
}

std::string robotToUrdf(const Robot& robot) {
  return writeUrdfXml(*robotToUrdfModel(robot));
}

void saveUrdf(const Robot& robot, const std::filesystem::path& file, WriteMode mode) {
  writeFileAtomically(file, robotToUrdf(robot), mode);
}

} // namespace ms
