#pragma once
/// \file
/// The task as a timed path (model/task.hpp's TaskPath): the tool's motion through the
/// waypoints, segment by segment, solved for the joints at a fixed time step, with the joint
/// speeds, accelerations and torques (with the payload) and the six indices along it, and every
/// place where the path fails reported with its time, never smoothed over.
///
/// Time law (the table of laws is trajectory/time_law.hpp). Each segment goes from rest to rest over a distance D: the path length (LIN, CIRC;
/// the rotation angle when the position does not move) or, for PTP, the normalised parameter
/// 0 to 1 whose speed and acceleration bounds are the tightest of speed_j / |dq_j| and
/// acceleration_j / |dq_j| over the joints (so every joint stays within its own bounds and all
/// of them start and stop together). The trapezoid: with v and a the peak speed and
/// acceleration, it accelerates for v / a, cruises, and decelerates, over T = D / v + v / a; a
/// short segment (D < v^2 / a) never reaches v, and takes T = 2 sqrt(D / a) with peak speed
/// sqrt(D a). The quintic s = D (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T, peaks at
/// 1.875 D / T in speed and 5.7735 D / T^2 in acceleration, so T is the larger of 1.875 D / v and
/// sqrt(5.7735 D / a). A given duration T: the trapezoid whose acceleration phases take T / 3
/// each (peak speed 1.5 D / T), or the quintic over T.
///
/// Geometry. LIN: p = p0 + s u. CIRC: the circle through p0, via and p1, from p0 to p1 through
/// via, s the arc length. The orientation turns from R0 to R1 about the fixed axis of R0^T R1 in
/// proportion to s / D (slerp), when both waypoints give one. A sample constrains the components
/// both of its segment's waypoints constrain, within the tighter of their tolerances.
///
/// Joints. PTP interpolates the joint values at the two waypoints (the end's IK warm-started
/// from the start's: the branch nearest to it). LIN and CIRC solve the IK at every sample,
/// warm-started from the previous sample's joints without random restarts (in closed form the
/// branch nearest to them). Joint speeds and accelerations: PTP exactly from the time law;
/// LIN and CIRC by differentiating q(t) (three-point differences on the sample times, zero speed
/// at the ends of a segment, which starts and stops at rest), and `velocityConsistency`
/// compares J qd with the tool's velocity from the time law.
///
/// Events (each with its time span and place):
/// - Unreachable / JointLimit: the IK at a sample does not reach its target (the joints then
///   stay at the closest pose found);
/// - BranchJump: some joint moves more than `maxJointStep` between two samples (a revolute joint
///   modulo 2 pi): the IK changed branch, or the path crossed a singularity where the joints
///   must turn instantly;
/// - Singularity: 1/CN of the sample's rows below `singularInverseCn`, or, for a square task
///   Jacobian, det J changing sign between two samples (the time then interpolated linearly);
/// - VelocityLimit / EffortLimit: |qd| or |tau| above the joint's limit (Joint::velocityLimit,
///   Joint::effortLimit).
/// A path is feasible when it has no event.
///
/// Torques. tau = RNEA(q, qd, qdd) plus the payload's reaction: the payload's spatial inertia
/// I_p (about the world origin) on the last link's motion v, a (gravity as the base's upward
/// acceleration) needs the force I_p a + v x* I_p v, which the tool exerts on it.

#include "indices/indices.hpp"
#include "ik/ik_solver.hpp"
#include "model/robot.hpp"
#include "model/task.hpp"
#include "trajectory/time_law.hpp"

#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ms {

/// "ptp", "lin", "circ".
std::string_view segmentKindName(SegmentKind kind);
std::optional<SegmentKind> segmentKindFromName(std::string_view name);

/// The robot with the payload merged into its last link (mass, centre of mass and inertia,
/// combined about the new centre by the parallel-axis theorem): the body the indices see.
Robot withPayload(const Robot& robot, const Payload& payload);

/// The joint torques of `robot` carrying `payload` at (q, qd, qdd): RNEA plus the payload's
/// reaction at the tool (see the file comment).
JointVector torquesWithPayload(const Robot& robot, DynamicsData& data, const Payload& payload,
                               const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& qdd);

struct TrajectoryOptions {
  double timeStep = 0.01; ///< [s]
  /// A joint moving more than this between two samples is a branch jump [rad; for a prismatic
  /// joint this times the robot's size, in m].
  double maxJointStep = 0.25;
  double singularInverseCn = 1e-3; ///< 1/CN below this is a singularity
  /// The indices' characteristic length for mixed rows [m]; 0: the task analysis' choice.
  double characteristicLength = 0.0;
  IkOptions ik = [] {
    IkOptions o;
    o.restarts = 0; // warm starts only: a restart would hide a branch change
    return o;
  }();
  /// Looked at between samples: when set, planTrajectory throws Cancelled
  /// (search/run_control.hpp).
  const std::atomic<bool>* cancel = nullptr;
};

struct PathEvent {
  enum class Kind { Unreachable, JointLimit, BranchJump, Singularity, VelocityLimit, EffortLimit };
  Kind kind = Kind::Unreachable;
  double time = 0.0, endTime = 0.0; ///< [s]: the span of consecutive samples it holds for
  int segment = 0;                  ///< 0-based: from waypoint segment to segment + 1
  int joint = -1;                   ///< 0-based, for jumps and limits
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< the tool's target at `time`
  double value = 0.0; ///< the joint's step, |qd| or |tau|; 1/CN for a singularity
  double limit = 0.0; ///< what it exceeded
  std::string message;
};
std::string_view pathEventName(PathEvent::Kind kind);

struct TrajectorySample {
  double time = 0.0;
  int segment = 0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero(); ///< the tool's planned position [m]
  JointVector q, qd, qdd, tau;
  bool reached = true; ///< the IK reached the target within its tolerances
  IndexValues indices; ///< on the sample's rows, with the payload
};

struct JointPathStatistics {
  double peakSpeed = 0.0, peakEffort = 0.0, rmsEffort = 0.0;
  double velocityLimit = 0.0, effortLimit = 0.0; ///< the joint's (infinite when not known)
  /// 1 - peak / limit: negative when the limit is exceeded; 1 without a limit.
  double speedMargin = 1.0, effortMargin = 1.0;
};

struct IndexPathStatistics {
  double min = 0.0, mean = 0.0, max = 0.0; ///< over the samples where it is defined; mean over time
  int defined = 0;
};

struct TrajectoryResult {
  std::vector<TrajectorySample> samples;
  std::vector<double> segmentStart; ///< time each segment starts [s]
  std::vector<MotionProfile> profiles;
  double duration = 0.0;
  double characteristicLength = 1.0;
  std::vector<JointPathStatistics> joints;
  PerIndex<IndexPathStatistics> indices; ///< kAllIndices order
  std::vector<PathEvent> events;
  /// The worst margin over the joints' speed and effort limits, and where: joint, time.
  double worstMargin = 1.0;
  int worstJoint = -1;
  double worstTime = 0.0;
  bool worstIsEffort = false;
  /// max |J qd - xdot| / max |xdot| over the LIN and CIRC samples (position rows and, where the
  /// full orientation is constrained, the angular velocity; velocities in m/s and rad/s).
  double velocityConsistency = 0.0;
  bool feasible() const { return events.empty(); }
};

/// Several robots' plans of the same path, for the comparison tables: the best duration and the
/// best time mean of each index, marked only among the feasible paths (ties all marked; the
/// index directions of indices/indices.hpp).
struct PathComparison {
  std::vector<const TrajectoryResult*> results; ///< per robot; nullptr: not planned
  std::vector<bool> bestDuration;
  PerIndex<std::vector<bool>> bestMean;
};
PathComparison comparePaths(std::vector<const TrajectoryResult*> results);

/// Plans and checks the task's path (task.path must be set, with one segment per pair of
/// waypoints). \throws std::invalid_argument naming the problem: no path, a bad segment (a CIRC
/// whose via point is on the line of its ends), a start of the wrong size, a time step <= 0, a
/// path of more than 10^6 samples; ValidationError for an invalid robot or task.
TrajectoryResult planTrajectory(const Robot& robot, const Task& task,
                                const TrajectoryOptions& options = {});

} // namespace ms
