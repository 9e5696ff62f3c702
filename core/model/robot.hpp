#pragma once
/// \file
/// The robot model: a serial chain described by a Denavit-Hartenberg table.
///
/// Conventions (SI units throughout: m, rad, kg, kg m^2):
/// - Standard (distal) DH, thesis Eq. 2.2.1: A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
///   Joint i turns about (or slides along) z_{i-1}.
/// - Modified (Craig) DH: A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i). Row i of the table
///   stores alpha_{i-1} and a_{i-1} in `alpha` and `a`; joint i turns about z_i.
/// - The joint variable q_i enters as theta_i = sign_i q_i + offset_i (revolute) or
///   d_i = sign_i q_i + offset_i (prismatic). The other of theta_i, d_i is a constant of the row.
/// - Link i is the body moved by joint i. Its centre of mass and its inertia tensor (about the
///   centre of mass) are expressed in the DH frame {S_i} at the end of row i.
/// - Gravity is a vector in the base frame, (0, 0, -9.81) m/s^2 by default.

#include "model/drive.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ms {

/// Largest number of joints the fixed-size workspaces hold. The hot paths (kinematics, dynamics,
/// indices) use Eigen types with this compile-time maximum, so they never allocate.
inline constexpr int kMaxJoints = 12;

/// A vector of joint values (q, qd, qdd, tau) that lives on the stack.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
/// An n x n joint-space matrix (M, C) that lives on the stack.
using JointMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;
/// A 6 x n Jacobian, rows [v; omega], that lives on the stack.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

enum class JointType { Revolute, Prismatic };
enum class DhConvention { Standard, Modified };

/// One row of the DH table and the joint it drives.
struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  /// Constant angle of a prismatic joint's row [rad]. A revolute joint's angle is the joint
  /// variable, so this must stay 0 for it (use `offset`).
  double theta = 0.0;
  /// Constant offset of a revolute joint's row along z [m]. A prismatic joint's d is the joint
  /// variable, so this must stay 0 for it (use `offset`).
  double d = 0.0;
  double a = 0.0;      ///< link length [m] (a_i, or a_{i-1} in the modified convention)
  double alpha = 0.0;  ///< link twist [rad] (alpha_i, or alpha_{i-1} in the modified convention)
  double sign = 1.0;   ///< +1 or -1: direction in which q turns the joint
  double offset = 0.0; ///< added to sign * q [rad or m]
  double lower = -std::numeric_limits<double>::infinity(); ///< joint limit on q [rad or m]
  double upper = std::numeric_limits<double>::infinity();  ///< joint limit on q [rad or m]
  /// Largest |dq/dt| [rad/s or m/s] (URDF's velocity limit); infinite when not known.
  double velocityLimit = std::numeric_limits<double>::infinity();
  /// Largest |torque| [N m] or |force| [N] (URDF's effort limit); infinite when not known.
  double effortLimit = std::numeric_limits<double>::infinity();
  /// Viscous friction [N m s/rad or N s/m] and Coulomb friction [N m or N], as URDF's
  /// <dynamics damping friction>. Kept and exported; not part of the dynamics (yet).
  double damping = 0.0;
  double friction = 0.0;

  bool isRevolute() const { return type == JointType::Revolute; }
};

/// A visual or collision shape of a body as URDF holds it: kept from an imported file so that
/// export writes it back (the 3D view draws the DH geometry, not these).
struct Shape {
  enum class Kind { Mesh, Box, Cylinder, Sphere };
  Kind kind = Kind::Mesh;
  bool collision = false; ///< a <collision> shape, else a <visual>
  /// Pose in the body's frame: {S_i} for Link::shapes, the world (base) frame for
  /// Robot::baseShapes.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  std::string mesh;                              ///< a mesh's file name as the URDF gives it
  Eigen::Vector3d size = Eigen::Vector3d::Ones(); ///< a mesh's scale, a box's size [m]
  double radius = 0.0;                           ///< cylinder, sphere [m]
  double length = 0.0;                           ///< cylinder [m]
  std::string material;                          ///< material name ("" for none)
  bool hasColor = false;
  std::array<double, 4> color{0.0, 0.0, 0.0, 1.0}; ///< rgba in [0, 1], when hasColor
};

/// Mass properties of the body moved by a joint.
struct Link {
  double mass = 0.0;                                 ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();     ///< centre of mass in {S_i} [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); ///< about the COM, in {S_i} [kg m^2]
  std::string name;          ///< the link's own name (URDF's); "" when it has none
  std::vector<Shape> shapes; ///< visual and collision shapes, in {S_i}
};

/// A serial robot: an ordered DH table with one link per joint.
struct Robot {
  std::string name;
  std::string description;
  DhConvention convention = DhConvention::Standard;
  std::vector<Joint> joints;
  std::vector<Link> links;                                ///< links[i] is moved by joints[i]
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity(); ///< world (base) frame to frame {S_0}
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity(); ///< last DH frame {S_n} to the tool
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};               ///< in the base frame [m/s^2]
  std::string baseName;          ///< the base (world) link's name (URDF's root); "" for none
  std::string toolName;          ///< the tool frame's name (URDF's tip); "" for none
  std::vector<Shape> baseShapes; ///< shapes of the bodies fixed to the base, in the world frame
  /// The joints' drives (model/drive.hpp): empty, or one entry per joint (unset: no drive).
  std::vector<std::optional<Drive>> drives;

  int dof() const { return static_cast<int>(joints.size()); }
  /// The drive of joint i (0-based), or nullptr.
  const Drive* drive(int i) const {
    return i < static_cast<int>(drives.size()) && drives[i] ? &*drives[i] : nullptr;
  }
  bool hasDrives() const {
    for (const auto& d : drives)
      if (d) return true;
    return false;
  }
};

/// Where the mass of joint i's drive sits (0-based i): the drive's own placement, or by default
/// on the body before the joint (frame i of the DH frames {S_0} ... {S_n}) at the joint's origin
/// at q = 0, expressed in that frame.
struct DrivePlacement {
  int frame = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};
DrivePlacement drivePlacement(const Robot& robot, int joint);

/// Value of a joint's DH variable (theta for revolute, d for prismatic) at joint value q.
inline double dhVariable(const Joint& joint, double q) {
  return joint.sign * q + joint.offset;
}

/// How big the robot is, the one definition every size in the program starts from (IK sampling
/// ranges, the characteristic-length scan, default design bounds, the 3D view's glyphs, URDF
/// visuals): the sum over the joints of |a| and of |d| (for a prismatic joint, the largest
/// |d| within its limits, or |offset| without limits), plus the tool's distance [m]. Angles do
/// not count. A size for ranges and scales, not the exact reach.
double lengthScale(const Robot& robot);

/// A name that `taken` refuses: `wanted` itself, else wanted + separator + 2, 3, ...
std::string uniqueName(const std::string& wanted, const std::function<bool(const std::string&)>& taken,
                       const std::string& separator = "-");
/// uniqueName() among the names of `robots` (the rule for every robot the program adds: an
/// imported, preset, duplicated or designed one).
std::string uniqueRobotName(const std::string& wanted, const std::vector<Robot>& robots);

/// R = Rz(yaw) Ry(pitch) Rx(roll), with rpy = (roll mu, pitch beta, yaw gamma) as in the thesis.
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);
/// Inverse of rotationFromRpy, with pitch in [-pi/2, pi/2]; the angles reproduce R to rounding
/// also near pitch = +-pi/2. At pitch = +-pi/2 (to rounding) roll is set to 0.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R);
/// A rigid transform from a translation and roll-pitch-yaw angles (the URDF origin form).
Eigen::Isometry3d transformFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

} // namespace ms
