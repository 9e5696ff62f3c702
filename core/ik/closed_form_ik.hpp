#pragma once
/// \file
/// Closed-form inverse kinematics for the common arm families: every solution of a waypoint,
/// exactly, from the geometry of the joint axes.
///
/// The robot is read as a product of exponentials: at q = 0 every joint has a world axis
/// (direction w_i and a point r_i, from forwardKinematics) and turns (or slides) by sign_i q_i
/// about it, so that T(q) = exp(xi_1 s_1 q_1) ... exp(xi_n s_n q_n) T(0) in either DH
/// convention, with the base, the offsets and the tool in T(0). The solvers are the Paden-Kahan
/// subproblems: a rotation taking a point to a point (1), two rotations about intersecting axes
/// (2), a rotation taking a point to a given distance from another (3).
///
/// Families, recognised on the axes at q = 0 (the relations hold at every q), with lines
/// "parallel" when their directions' cross product is below 1e-9 and "intersecting" when they
/// are not parallel and pass within 1e-9 of the robot's size of each other; two parallel lines
/// are "distinct" when they are farther apart than that:
/// - Parallel (planar and SCARA-like arms, two to four joints): two or three revolute joints
///   whose axes are parallel and distinct from one to the next, and at most one prismatic joint
///   along them, in any order (a stroke along the axes commutes with turns about them, so it is
///   solved first, from the height). The turns are then a planar two-link arm (subproblems 3 and
///   1), the third turn from the yaw or kept from the start: up to 2.
/// - positioning, three joints that carry a point p to a target:
///   - Elbow: revolute 1, 2, 3 with axes 2 and 3 parallel and axis 1 not (Puma-, FANUC-, KUKA-
///     like arms with any offsets; the thesis' angular arms). Joint 1 from the plane in which
///     joints 2 and 3 move, then joint 3 from the distance to axis 2, then joint 2: up to 4.
///   - Shoulder: revolute 1, 2 with intersecting axes, then a revolute joint whose axis does not
///     pass through that point, or a prismatic one (Stanford-like): joint 3 from the distance to
///     the shoulder point, then joints 1 and 2 (subproblem 2): up to 4.
///   - Scara: revolute 1, 2 with parallel axes, then a prismatic joint along them (under a
///     spherical wrist; a three-joint arm of this kind is of the Parallel family): up to 2.
/// - Spherical wrist: six joints, the last three revolute with axes that meet in one point (the
///   wrist centre; Pieper), the first three a positioning family for that point: up to 4 x 2
///   solutions.
/// - UR-like: six revolute joints, axes 2, 3 and 4 parallel and distinct, axis 1 and axis 5 not
///   parallel to them, axes 5 and 6 intersecting (Universal Robots, Kinova Gen3 lite-like arms).
///   The point where axes 5 and 6 meet is fixed by joints 5 and 6, so joint 1 puts it in the
///   plane of joints 2 to 4 (2 roots); joint 5 from the angle between axis 6 and the parallel
///   axes (2 roots: the wrist flip); joint 6 from subproblem 1; joints 2 to 4 are then a planar
///   three-link arm (2 roots): up to 8.
///
/// A waypoint is solved in closed form when its rows fit:
/// - a full pose for a six-joint arm with a spherical wrist or a UR-like arm;
/// - a position (x, y, z) for a three-joint positioning arm (the tool point), or for a six-joint
///   arm with a spherical wrist whose tool point is the wrist centre (the wrist's joints then
///   keep the values of the start, as they do not move the point);
/// - for a Parallel arm, the position components across the axes (x and y when the axes are
///   along z; all three for oblique axes), with three turns also the yaw when the axes are along
///   z (roll and pitch, if constrained, are then checked), or without an orientation when the
///   tool point is on the last turning axis (that joint keeps the start's value). A stroke whose
///   height is not constrained keeps the start's value too.
/// Any other case (other rows, a redundant arm such as a 6-joint arm on positions with a tool
/// offset, another structure) has no finite solution set here and is left to the numeric
/// solver.
///
/// Every solution is checked by forward kinematics (to 1e-9 of the robot's size and 1e-9 rad),
/// revolute values are shifted by whole turns into the joint limits (the representative nearest
/// the start), and solutions outside the limits are dropped. A degenerate subproblem (a double
/// root: the arm stretched, a wrist axis aligned with another, the wrist centre on the first
/// axis) gives its one solution, marked singular, never NaN.

#include "model/robot.hpp"
#include "model/task.hpp"

#include <string>
#include <vector>

namespace ms {

enum class PositioningFamily { None, Elbow, Shoulder, Scara };

/// What detectIkFamily() found; cheap to compute (one forward kinematics at q = 0).
struct IkFamily {
  PositioningFamily positioning = PositioningFamily::None; ///< of the first three joints
  bool sphericalWrist = false; ///< six joints, the last three revolute meeting in a point
  bool parallel = false;       ///< planar or SCARA-like: turns about parallel axes, a stroke along
  bool withStroke = false;     ///< (parallel) one of the joints is the stroke
  bool urLike = false;         ///< six revolute joints, axes 2-4 parallel, axes 5 and 6 meeting
  /// Axes at q = 0 in the world, and each joint's sign.
  std::array<Eigen::Vector3d, kMaxJoints> axis{}, point{};
  std::array<double, kMaxJoints> sign{};
  Eigen::Isometry3d home = Eigen::Isometry3d::Identity(); ///< tool pose at q = 0
  /// At q = 0: the wrist centre (sphericalWrist), or where axes 5 and 6 meet (urLike).
  Eigen::Vector3d wristCentre = Eigen::Vector3d::Zero();
  double scale = 1.0;                                     ///< robot size for tolerances [m]

  /// True when some family was recognised.
  bool any() const { return positioning != PositioningFamily::None || parallel || urLike; }
  /// "elbow arm (axes 2 and 3 parallel) with a spherical wrist", ..., "" when none.
  std::string description() const;
};

IkFamily detectIkFamily(const Robot& robot);

/// True when `target` is solved in closed form for this robot (see the file comment).
bool closedFormApplies(const IkFamily& family, const Robot& robot, const Waypoint& target);

struct ClosedFormSolution {
  JointVector q;
  bool singular = false; ///< a degenerate subproblem gave it (a double root or a free joint)
  double positionError = 0.0, orientationError = 0.0; ///< of its forward kinematics [m], [rad]
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity(); ///< its tool pose
};

/// The solutions of `target` within the joint limits (every one: at most 8), the nearest
/// `start` first when it is given (dim dof, or empty): the least joint travel from the start,
/// each revolute value on its turn nearest the start within the limits; `start` also chooses
/// the wrist joints of a position-only waypoint. With `most` < 8 the arms are tried nearest
/// first and only the first `most` solutions found are returned (a design run needs one): the
/// nearest arm's nearest wrist, which is not always the nearest branch (ask for every branch,
/// as a PTP segment's end does, for that). Only when closedFormApplies(); returns the number
/// found. `out` should have room for 8 (no allocation).
int solveClosedForm(const IkFamily& family, const Robot& robot, const Waypoint& target,
                    const JointVector& start, std::vector<ClosedFormSolution>& out, int most = 8);

} // namespace ms
