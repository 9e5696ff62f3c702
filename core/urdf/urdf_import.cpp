// URDF text -> urdfdom model -> Robot in standard DH (the rules are in urdf_import.hpp).

#include "urdf/urdf_import.hpp"
#include "urdf/urdf_export.hpp"
#include "urdf/urdf_model.hpp"

#include "io/read_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "model/validation.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace ms {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Sine of the angle below which two joint axes count as parallel.
constexpr double kParallel = 1e-8;
/// Distance [m] below which two axes count as intersecting.
constexpr double kIntersect = 1e-10;
/// Largest axis length error accepted (the axis is then normalised).
constexpr double kAxisTolerance = 1e-3;
/// Largest tool pose error of the DH model against the URDF chain, relative to its size.
constexpr double kCheckTolerance = 1e-8;

Isometry3d fromPose(const urdf::Pose& p) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

std::string show(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string show(const urdf::Vector3& v) {
  return "(" + show(v.x) + "," + show(v.y) + "," + show(v.z) + ")";
}

/// A joint of the chain with its frame's pose in the root frame at q = 0.
struct ChainJoint {
  urdf::JointConstSharedPtr joint;
  Isometry3d X_WJ;
  Vector3d axis; ///< unit axis in the joint frame (moving joints)
  bool moving = false;
};

/// Mass, centre of mass and inertia about it of one URDF inertial, in the root frame.
struct Mass {
  double m = 0.0;
  Vector3d c_W = Vector3d::Zero();
  Matrix3d I_W = Matrix3d::Zero();
};

/// Pose of the chain's last link in the root frame at joint values q (one per moving joint).
Isometry3d chainPose(const std::vector<ChainJoint>& chain, const Eigen::VectorXd& q) {
  Isometry3d X = Isometry3d::Identity();
  Eigen::Index k = 0;
  for (const ChainJoint& c : chain) {
    X = X * fromPose(c.joint->parent_to_joint_origin_transform);
    if (!c.moving) continue;
    if (c.joint->type == urdf::Joint::PRISMATIC)
      X = X * Eigen::Translation3d(c.axis * q(k));
    else
      X = X * Eigen::AngleAxisd(q(k), c.axis);
    ++k;
  }
  return X;
}

/// A URDF geometry as a Shape at `origin`.
template <class Fail>
Shape shapeOf(const urdf::Geometry& g, const Isometry3d& origin, const std::string& where,
              const Fail& fail) {
  if (!origin.matrix().allFinite()) fail(where + ": a shape's origin is not finite");
  Shape s;
  s.origin = origin;
  switch (g.type) {
  case urdf::Geometry::MESH: {
    const auto& m = static_cast<const urdf::Mesh&>(g);
    s.kind = Shape::Kind::Mesh;
    s.mesh = m.filename;
    s.size = Vector3d(m.scale.x, m.scale.y, m.scale.z);
    break;
  }
  case urdf::Geometry::BOX: {
    const auto& b = static_cast<const urdf::Box&>(g);
    s.kind = Shape::Kind::Box;
    s.size = Vector3d(b.dim.x, b.dim.y, b.dim.z);
    break;
  }
  case urdf::Geometry::CYLINDER: {
    const auto& c = static_cast<const urdf::Cylinder&>(g);
    s.kind = Shape::Kind::Cylinder;
    s.radius = c.radius;
    s.length = c.length;
    break;
  }
  case urdf::Geometry::SPHERE:
    s.kind = Shape::Kind::Sphere;
    s.radius = static_cast<const urdf::Sphere&>(g).radius;
    break;
  }
  return s;
}

/// One import of a chain of a URDF model, in stages that share what they find.
struct UrdfImporter {
  UrdfImporter(const urdf::ModelInterface& model_, const UrdfImportOptions& options_,
               const std::string& sourceName_)
      : model(model_), options(options_), sourceName(sourceName_), tree(urdfTreeOf(model_)) {}

  UrdfImport run() {
    chooseEnds();
    findPath();
    chainJoints();
    jointRows();
    dhFrames();
    carriedLinks();
    massProperties();
    bodiesInDhFrames();
    namesAndShapes();
    snapRounding();
    check();
    notes();
    result.robot = std::move(robot);
    return std::move(result);
  }

  [[noreturn]] void fail(const std::string& what) const { throw UrdfError(sourceName + ": " + what); }
  const UrdfTreeLink& node(int i) const { return tree.links[static_cast<std::size_t>(i)]; }

  /// The root and tip links: those asked for, or the proposed chain's tip.
  void chooseEnds() {
    rootIndex = options.root.empty() ? 0 : tree.find(options.root);
    if (rootIndex < 0) fail("there is no link '" + options.root + "' (the root asked for)");
    if (options.tip.empty()) {
      UrdfChain proposed = chooseUrdfChainIn(tree, options.root, sourceName);
      result.notes = std::move(proposed.notes);
      result.tip = proposed.tip;
    } else {
      result.tip = options.tip;
    }
    tipIndex = tree.find(result.tip);
    if (tipIndex < 0) fail("there is no link '" + result.tip + "' (the tip asked for)");
    rootName = tree.links[static_cast<std::size_t>(rootIndex)].name;
    result.root = rootName;
    count = static_cast<int>(tree.links.size());
    tipName = result.tip;
  }

  /// The chain: the links from the tip up to the root.
  void findPath() {
    for (int i = tipIndex; i >= 0 && i != rootIndex; i = node(i).parent)
      path.push_back(i);
    if (tipIndex != rootIndex && (path.empty() || node(path.back()).parent != rootIndex))
      fail("link '" + result.tip + "' is not below link '" + rootName + "'");
    std::reverse(path.begin(), path.end());
    onPath.assign(static_cast<std::size_t>(count), 0);
    onPath[rootIndex] = 1;
    for (int i : path)
      onPath[i] = 1;
  }

  /// A moving joint's unit axis (a length within kAxisTolerance of 1 is normalised).
    Vector3d axisOf(const urdf::Joint& joint) const {
      const std::string where = "joint '" + joint.name + "'";
      const urdf::Vector3& a = joint.axis;
      const Vector3d axis(a.x, a.y, a.z);
      const double length = axis.norm();
      if (!std::isfinite(length)) fail(where + ": axis " + show(a) + " is not finite");
      if (length == 0.0) fail(where + ": axis " + show(a) + " is zero");
      if (std::abs(length - 1.0) > kAxisTolerance)
        fail(where + ": axis " + show(a) + " is not a unit vector (length " + show(length) + ")");
      return Vector3d(axis / length);
    }

  /// The chain's joints with their frames at q = 0; how many move.
  void chainJoints() {
    Isometry3d X_WJ = Isometry3d::Identity();
    for (int i : path) {
      const urdf::LinkConstSharedPtr child = model.getLink(node(i).name);
      const urdf::JointConstSharedPtr joint = child->parent_joint;
      const std::string where = "joint '" + joint->name + "'";
      ChainJoint c;
      c.joint = joint;
      switch (joint->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: c.moving = true; break;
      case urdf::Joint::FIXED: break;
      default:
        fail(where + " is " + urdfJointTypeName(joint->type) +
             ": only revolute, continuous, prismatic and fixed joints can be imported");
      }
      if (joint->mimic)
        fail(where + " mimics joint '" + joint->mimic->joint_name +
             "': a mimic joint has no variable of its own and cannot be imported");
      const Isometry3d X_PJ = fromPose(joint->parent_to_joint_origin_transform);
      if (!X_PJ.matrix().allFinite()) fail(where + ": its origin is not finite");
      if (c.moving) c.axis = axisOf(*joint);
      X_WJ = X_WJ * X_PJ;
      c.X_WJ = X_WJ;
      chain.push_back(c);
    }

    n = 0;
    for (const ChainJoint& c : chain)
      n += c.moving ? 1 : 0;
    if (n == 0)
      fail("the chain from link '" + rootName + "' to link '" + tipName +
           "' has no revolute, continuous or prismatic joint");
    if (n > kMaxJoints)
      fail("the chain has " + std::to_string(n) + " moving joints; at most " +
           std::to_string(kMaxJoints) + " are supported");
  }

  /// The DH table's joints: type, name, limits, damping and friction.
  void jointRows() {
    // Joints: type, name, limits.
    robot.name = model.getName().empty() ? "urdf" : model.getName();
    robot.description =
        "Imported from URDF (root link '" + rootName + "', tip link '" + tipName + "')";
    robot.convention = DhConvention::Standard;
    for (const ChainJoint& c : chain) {
      if (!c.moving) continue;
      moving.push_back(&c);
      const urdf::Joint& u = *c.joint;
      Joint j;
      j.name = u.name;
      j.type = u.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
      if (u.type != urdf::Joint::CONTINUOUS && u.limits) {
        const auto unbounded = [](double v) {
          return std::abs(v) >= kUrdfUnboundedLimit ? std::copysign(INFINITY, v) : v;
        };
        j.lower = unbounded(u.limits->lower);
        j.upper = unbounded(u.limits->upper);
        if (std::isnan(j.lower) || std::isnan(j.upper) || j.lower > j.upper)
          fail("joint '" + u.name + "': lower limit " + show(u.limits->lower) +
               " is above the upper limit " + show(u.limits->upper));
      }
      if (u.limits) {
        // 0 (as many files write when the value is not known) and huge values mean "not known".
        const auto known = [](double v) { return v > 0.0 && v < kUrdfUnboundedLimit; };
        const double velocity = u.limits->velocity, effort = u.limits->effort;
        if (std::isnan(velocity) || std::isnan(effort) || velocity < 0.0 || effort < 0.0)
          fail("joint '" + u.name + "': velocity " + show(velocity) + " and effort " +
               show(effort) + " limits must be non-negative numbers");
        if (known(velocity)) j.velocityLimit = velocity;
        if (known(effort)) j.effortLimit = effort;
        if (velocity == 0.0 || effort == 0.0) zeroLimits.push_back("'" + u.name + "'");
      }
      if (u.dynamics) {
        j.damping = u.dynamics->damping;
        j.friction = u.dynamics->friction;
        if (!(j.damping >= 0.0 && j.friction >= 0.0 && std::isfinite(j.damping) &&
              std::isfinite(j.friction)))
          fail("joint '" + u.name + "': damping " + show(j.damping) + " and friction " +
               show(j.friction) + " must be finite and non-negative");
      }
      robot.joints.push_back(j);
    }
  }

  /// The DH parameters from the joint axes at q = 0, and the base frame.
  void dhFrames() {
    // The chain's size [m], for tolerances: 1 plus the lengths of its joint origins.
    chainSize = 1.0;
    for (const ChainJoint& c : chain)
      chainSize += fromPose(c.joint->parent_to_joint_origin_transform).translation().norm();

    // DH frames at q = 0. Joint k+1 (0-based k) turns about line k: point p[k], direction z[k].
    std::vector<Vector3d> p(n), z(n + 1), x(n + 1), o(n + 1), foot(n + 1);
    std::vector<double> a(n + 1, 0.0);
    for (int k = 0; k < n; ++k) {
      p[k] = moving[k]->X_WJ.translation();
      z[k] = moving[k]->X_WJ.linear() * moving[k]->axis;
    }
    z[n] = z[n - 1];
    {
      // A provisional x_0 from the first joint's frame; it only matters for a 1-joint chain or
      // when axes 1 and 2 intersect or coincide.
      const Matrix3d& R = moving[0]->X_WJ.linear();
      Vector3d x0 = R.col(0) - R.col(0).dot(z[0]) * z[0];
      if (x0.norm() < 1e-6) x0 = R.col(1) - R.col(1).dot(z[0]) * z[0];
      x[0] = x0.normalized();
      o[0] = p[0];
    }
    for (int i = 1; i < n; ++i) {
      const Vector3d &zp = z[i - 1], &op = o[i - 1], &zc = z[i], &pc = p[i];
      const Vector3d cross = zp.cross(zc);
      const double s = cross.norm();
      if (s > kParallel) {
        // Closest points of the two lines op + tp zp and pc + tc zc.
        const Vector3d w = op - pc;
        const double b = zp.dot(zc), dp = zp.dot(w), dc = zc.dot(w);
        const double tp = (b * dc - dp) / (s * s), tc = (dc - b * dp) / (s * s);
        const Vector3d fp = op + tp * zp, fc = pc + tc * zc;
        const Vector3d normal = cross / s;
        const double gap = (fc - fp).dot(normal);
        if (std::abs(gap) <= kIntersect) {
          x[i] = normal.dot(x[i - 1]) < 0 ? -normal : normal;
          foot[i] = o[i] = 0.5 * (fp + fc);
        } else {
          x[i] = gap > 0 ? normal : -normal;
          a[i] = std::abs(gap);
          foot[i] = fp;
          o[i] = fc;
        }
      } else {
        const Vector3d v = pc - op;
        const Vector3d across = v - v.dot(zp) * zp;
        const double dist = across.norm();
        foot[i] = op;
        if (dist > kIntersect) {
          x[i] = across / dist;
          a[i] = dist;
          o[i] = op + across;
        } else {
          x[i] = x[i - 1];
          o[i] = op;
        }
      }
      if (i == 1) { // {S_0} where x_1 meets axis 1, x_0 = x_1
        o[0] = foot[1];
        x[0] = x[1];
      }
    }
    for (int i = 1; i < n; ++i) {
      Joint& j = robot.joints[i - 1];
      // Rounding noise (a d of 7e-17 m where the file has 0) is shown as 0: a change far below
      // what any check or the file itself can resolve.
      const auto length = [&](double v) { return std::abs(v) < 1e-15 * chainSize ? 0.0 : v; };
      const auto angle = [](double v) { return std::abs(v) < 1e-15 ? 0.0 : v; };
      const double d = length((foot[i] - o[i - 1]).dot(z[i - 1]));
      const double theta =
          angle(std::atan2(x[i - 1].cross(x[i]).dot(z[i - 1]), x[i - 1].dot(x[i])));
      j.a = length(a[i]);
      j.alpha = angle(std::atan2(z[i - 1].cross(z[i]).dot(x[i]), z[i - 1].dot(z[i])));
      if (j.isRevolute()) {
        j.d = d;
        j.offset = theta;
      } else {
        j.theta = theta;
        j.offset = d;
      }
    }
    // The last row is the joint's motion alone: {S_n} = {S_{n-1}} at q = 0.
    robot.base.linear().col(0) = x[0];
    robot.base.linear().col(1) = z[0].cross(x[0]);
    robot.base.linear().col(2) = z[0];
    robot.base.translation() = o[0];
  }

  /// The links the robot carries and the moving joint whose body each joins.
  void carriedLinks() {
    // Every link below the root with its pose at q = 0 (carried branches at their given joint
    // values) and the moving joint whose body it joins (0: fixed to the world). Moving side
    // branches are left out unless carried. Parents come before children in the tree.
    X_W.assign(static_cast<std::size_t>(count), Isometry3d::Identity());
    carrier.assign(static_cast<std::size_t>(count), -1); // -1: not part of the robot
    carrier[rootIndex] = 0;
    {
      int moved = 0;
      for (std::size_t k = 0; k < path.size(); ++k) {
        moved += chain[k].moving ? 1 : 0;
        carrier[path[k]] = moved;
        X_W[path[k]] = chain[k].X_WJ;
      }
    }
    std::vector<std::string> leftOut, carried;
    for (int i = rootIndex + 1; i < count; ++i) {
      const int up = node(i).parent;
      if (onPath[i] || up < 0 || carrier[up] < 0) continue;
      const urdf::LinkConstSharedPtr link = model.getLink(node(i).name);
      const urdf::Joint& joint = *link->parent_joint;
      Isometry3d motion = Isometry3d::Identity();
      if (joint.type != urdf::Joint::FIXED) {
        const std::string mimic = joint.mimic ? ", a mimic of '" + joint.mimic->joint_name + "'" : "";
        if (!options.carryBranches) {
          leftOut.push_back("'" + joint.name + "' (" + node(i).jointType + mimic + ")");
          continue;
        }
        const auto at = options.branchPositions.find(joint.name);
        const double q = at == options.branchPositions.end() ? 0.0 : at->second;
        if (!std::isfinite(q)) fail("joint '" + joint.name + "': its position is not finite");
        if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS)
          motion.linear() = Eigen::AngleAxisd(q, axisOf(joint)).toRotationMatrix();
        else if (joint.type == urdf::Joint::PRISMATIC)
          motion.translation() = q * axisOf(joint);
        carried.push_back("'" + joint.name + "' at " + show(q));
      }
      const Isometry3d X_PJ = fromPose(joint.parent_to_joint_origin_transform);
      if (!X_PJ.matrix().allFinite()) fail("joint '" + joint.name + "': its origin is not finite");
      X_W[i] = X_W[up] * X_PJ * motion;
      carrier[i] = carrier[up];
    }
    if (!leftOut.empty())
      result.notes.push_back("left out the moving side branch(es) at joint(s) " + listOf(leftOut) +
                             " with the links below them (carry them as fixed bodies to include "
                             "their mass)");
    if (!carried.empty())
      result.notes.push_back("carried as fixed bodies: the branch(es) at joint(s) " + listOf(carried));
  }

  /// Mass properties, in the root frame, by carrying joint.
  void massProperties() {
    // Mass properties, in the root frame, grouped by the moving joint that carries them.
    bodies.assign(static_cast<std::size_t>(n + 1), {});
    for (int k = rootIndex; k < count; ++k) {
      if (carrier[k] < 0) continue;
      const urdf::LinkConstSharedPtr link = model.getLink(node(k).name);
      const urdf::Link& l = *link;
      if (!l.inertial) continue;
      const urdf::Inertial& in = *l.inertial;
      const std::string where = "link '" + l.name + "'";
      if (!std::isfinite(in.mass)) fail(where + ": mass is not finite");
      if (in.mass < 0) fail(where + ": mass " + show(in.mass) + " is negative");
      Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const std::vector<Problem> problems = validateInertia(I, where + " inertia");
      if (!problems.empty()) fail(problems.front().toString());
      const Isometry3d X_WI = X_W[k] * fromPose(in.origin);
      if (!X_WI.matrix().allFinite()) fail(where + ": the inertial origin is not finite");
      bodies[carrier[k]].push_back(
          {in.mass, X_WI.translation(), X_WI.linear() * I * X_WI.linear().transpose()});
    }
  }

  /// The tool, and each body's mass, centre and inertia in its DH frame.
  void bodiesInDhFrames() {
    // The tool, and the bodies in their DH frames, from our own kinematics at q = 0.
    robot.links.assign(n, Link{});
    forwardKinematics(robot, Eigen::VectorXd::Zero(n), kin);
    robot.tool = kin.frames[n].inverse() * X_W[tipIndex];
    for (int i = 1; i <= n; ++i) {
      const Isometry3d& X_WS = kin.frames[i];
      double m = 0.0;
      Vector3d c = Vector3d::Zero();
      for (const Mass& part : bodies[i]) {
        m += part.m;
        c += part.m * part.c_W;
      }
      c = m > 0 ? Vector3d(c / m) : X_WS.translation();
      Matrix3d I = Matrix3d::Zero();
      for (const Mass& part : bodies[i]) {
        const Vector3d r = part.c_W - c;
        I += part.I_W + part.m * (r.squaredNorm() * Matrix3d::Identity() - r * r.transpose());
      }
      Link& l = robot.links[i - 1];
      l.mass = m;
      l.com = X_WS.inverse() * c;
      l.inertia = X_WS.linear().transpose() * I * X_WS.linear();
      l.inertia = 0.5 * (l.inertia + l.inertia.transpose()).eval();
    }
  }

  /// Names, and the shapes of every carried body in its body's frame.
  void namesAndShapes() {
    const auto failWith = [this](const std::string& what) { fail(what); };
    // Names, and the shapes of every body the robot carries, in the frames of their bodies.
    robot.baseName = rootName;
    {
      int i = 0;
      for (std::size_t k = 0; k < path.size(); ++k)
        if (chain[k].moving) robot.links[static_cast<std::size_t>(i++)].name = node(path[k]).name;
    }
    robot.toolName = tipName;
    for (int k = rootIndex; k < count; ++k) {
      if (carrier[k] < 0) continue;
      const urdf::LinkConstSharedPtr link = model.getLink(node(k).name);
      const int c = carrier[k];
      const Isometry3d toBody =
          (c == 0 ? Isometry3d::Identity() : kin.frames[static_cast<std::size_t>(c)]).inverse() *
          X_W[k];
      std::vector<Shape>& shapes = c == 0 ? robot.baseShapes : robot.links[c - 1].shapes;
      const std::string where = "link '" + link->name + "'";
      for (const urdf::VisualSharedPtr& v : link->visual_array)
        if (v && v->geometry) {
          Shape s = shapeOf(*v->geometry, toBody * fromPose(v->origin), where, failWith);
          s.material = v->material_name;
          if (v->material) {
            const urdf::Color& rgba = v->material->color;
            s.hasColor = true;
            s.color = {rgba.r, rgba.g, rgba.b, rgba.a};
          }
          shapes.push_back(std::move(s));
        }
      for (const urdf::CollisionSharedPtr& col : link->collision_array)
        if (col && col->geometry) {
          Shape s = shapeOf(*col->geometry, toBody * fromPose(col->origin), where, failWith);
          s.collision = true;
          shapes.push_back(std::move(s));
        }
    }
  }

  /// Rounding left by the frame changes is zero.
  void snapRounding() {
    // Rounding left by the frame changes (a centre of mass of -2.22e-16 m on an axis) is zero:
    // lengths and angles below 1e-14 of the robot's size (a file's own 1e-12 stays), and inertia
    // products below 1e-14 of the link's largest moment.
    {
      const double tiny = 1e-14 * chainSize;
      const auto snap = [](double& v, double below) {
        if (std::abs(v) < below) v = 0.0;
      };
      for (Joint& j : robot.joints) {
        for (double* v : {&j.a, &j.d, &j.theta, &j.offset, &j.alpha})
          snap(*v, tiny);
      }
      for (Link& l : robot.links) {
        for (int r = 0; r < 3; ++r)
          snap(l.com(r), tiny);
        const double moment = l.inertia.diagonal().cwiseAbs().maxCoeff();
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            snap(l.inertia(r, c), 1e-14 * moment);
      }
      for (Isometry3d* frame : {&robot.base, &robot.tool})
        for (int r = 0; r < 3; ++r)
          snap(frame->translation()(r), tiny);
    }
  }

  /// The DH model must reproduce the chain, and be a valid robot.
  void check() const {
    for (int k = 0; k < 4; ++k) {
      Eigen::VectorXd q(n);
      for (int i = 0; i < n; ++i)
        q(i) = k == 0 ? 0.0 : 0.7 * std::sin(1.3 * (i + 1) + k);
      const Isometry3d want = chainPose(chain, q), got = toolPose(robot, q);
      const double error = std::max((want.translation() - got.translation()).norm() / chainSize,
                                    (want.linear() - got.linear()).cwiseAbs().maxCoeff());
      if (!(error <= kCheckTolerance))
        fail("the chain cannot be expressed in DH to " + show(kCheckTolerance) +
             " (the DH model's tool pose is off by " + show(error) +
             " of the robot's size; nearly parallel joint axes?)");
    }
    const std::vector<Problem> problems = validate(robot);
    if (!problems.empty()) {
      std::string why;
      for (const Problem& pr : problems)
        why += (why.empty() ? "" : "; ") + pr.toString();
      fail("the imported robot is not valid: " + why);
    }
  }

  /// What the user should know about the model.
  void notes() {
    std::vector<std::string> continuous, massless;
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      if (moving[static_cast<std::size_t>(i)]->joint->type == urdf::Joint::CONTINUOUS)
        continuous.push_back("'" + robot.joints[static_cast<std::size_t>(i)].name + "'");
      if (!(robot.links[static_cast<std::size_t>(i)].mass > 0.0))
        massless.push_back("'" + robot.joints[static_cast<std::size_t>(i)].name + "'");
      total += robot.links[static_cast<std::size_t>(i)].mass;
    }
    if (!continuous.empty())
      result.notes.push_back("continuous joint(s) " + listOf(continuous) + " have no limits");
    if (!zeroLimits.empty())
      result.notes.push_back("joint(s) " + listOf(zeroLimits) +
                             " give a velocity or effort limit of 0, read as not known");
    if (!(total > 0.0))
      result.notes.push_back("no link of the chain has mass (no <inertial>): the robot is "
                             "massless, so its mass matrix is zero and the dynamic indices DM "
                             "and DI are undefined");
    else if (!massless.empty())
      result.notes.push_back("the bodies moved by joint(s) " + listOf(massless) +
                             " have no mass (no <inertial>)");
  }

  const urdf::ModelInterface& model;
  const UrdfImportOptions& options;
  const std::string& sourceName;
  const UrdfTree tree;
  UrdfImport result;
  int rootIndex = 0, tipIndex = 0, count = 0;
  std::string rootName, tipName;
  std::vector<int> path;    ///< the chain's links below the root, root first
  std::vector<char> onPath; ///< per link of the tree
  std::vector<ChainJoint> chain;
  int n = 0; ///< moving joints
  Robot robot;
  std::vector<const ChainJoint*> moving; ///< the chain's moving joints
  std::vector<std::string> zeroLimits;   ///< joints with a velocity or effort limit of 0
  double chainSize = 1.0;                ///< [m], for tolerances
  std::vector<Isometry3d> X_W;           ///< per link: its pose at q = 0
  std::vector<int> carrier;              ///< per link: its moving joint (0: the base, -1: none)
  std::vector<std::vector<Mass>> bodies; ///< per moving joint (0: the base): its masses
  KinematicsData kin;                    ///< the DH model at q = 0
};

} // namespace

UrdfImport importUrdfModel(const urdf::ModelInterface& model, const UrdfImportOptions& options,
                           const std::string& sourceName) {
  if (!model.getRoot()) throw UrdfError(sourceName + ": the model has no root link");
  return UrdfImporter(model, options, sourceName).run();
}

std::string readUrdfFile(const std::filesystem::path& file) {
  try {
    return readFileLimited(file);
  } catch (const std::runtime_error& e) {
    throw UrdfError(file.string() + ": " + e.what());
  }
}

UrdfImport importUrdf(const std::string& xml, const UrdfImportOptions& options,
                      const std::string& sourceName) {
  const urdf::ModelInterfaceSharedPtr model = parseUrdfModel(xml, sourceName);
  return importUrdfModel(*model, options, sourceName);
}

UrdfImport importUrdfFile(const std::filesystem::path& file, const UrdfImportOptions& options) {
  return importUrdf(readUrdfFile(file), options, file.string());
}

Robot robotFromUrdf(const std::string& xml, const std::string& sourceName) {
  return importUrdf(xml, {}, sourceName).robot;
}

Robot loadUrdf(const std::filesystem::path& file) {
  return importUrdfFile(file).robot;
}

} // namespace ms
