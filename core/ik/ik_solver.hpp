#pragma once
/// \file
/// Numerical inverse kinematics: Levenberg-Marquardt (damped least squares with adaptive
/// damping) on the rows a waypoint constrains, with joint limits, warm starts, seeded random
/// restarts, several distinct solutions, and an honest status.
///
/// Error and rows. Constrained position components give rows of p_target - p_tool. A waypoint
/// that constrains all of roll, pitch and yaw gives the three rows of the rotation vector of
/// R_target R_tool^T with the geometric Jacobian's omega rows; one that constrains only some of
/// them gives the wrapped differences of those angles with the roll-pitch-yaw Jacobian's rows.
/// Orientation rows are weighted by tolerance / orientation_tolerance so that both tolerances
/// count alike. A solution has converged when the position error (norm of the constrained
/// components) is within the waypoint's tolerance and the orientation error (rotation angle, or
/// the largest constrained angle difference) within its orientation tolerance.
///
/// Status when no start converges, from the best attempt (smallest weighted residual):
/// - Unreachable: the best attempt is a stationary point of the residual (J^T e ~ 0), i.e. the
///   closest the arm gets; the result carries that pose and its residual.
/// - JointLimit: stationary only because joints sit at limits that block the descent.
/// - Singular: the solver stalled at a rank-deficient Jacobian away from a stationary point.

#include "ik/closed_form_ik.hpp"
#include "kinematics/jacobian.hpp"
#include "kinematics/pose_error.hpp"
#include "model/task.hpp"

#include <cstdint>
#include <random>
#include <span>
#include <string_view>
#include <vector>

namespace ms {

enum class IkStatus { Converged, Unreachable, JointLimit, Singular };
std::string_view ikStatusName(IkStatus status);


struct IkOptions {
  int maxIterations = 100;         ///< per start
  int restarts = 20;               ///< random starts tried after the given starts
  bool enumerate = false;          ///< keep going after the first solution, to find several
  int maxSolutions = 8;            ///< distinct solutions kept when enumerating
  double distinctTolerance = 1e-3; ///< two solutions are the same if no joint differs more [rad, m]
  double initialDamping = 1e-3;    ///< lambda, relative to the largest diagonal entry of J^T J
  std::uint64_t seed = 1;          ///< random restarts are reproducible
  bool respectLimits = true;
  /// Refine converged solutions to 1e-6 of the tolerance (up to 4 more iterations).
  bool polish = true;
  /// Solve in closed form where the arm's family and the waypoint's rows allow it
  /// (ik/closed_form_ik.hpp): every branch, exactly; false forces the numeric solver.
  bool closedForm = true;
  /// When the closed form applies and finds no solution, still search numerically (the target
  /// may be within its tolerance of the reachable set, and the closest pose is reported); false
  /// reports Unreachable at once, without a pose (a membership test such as dexterity).
  bool numericAfterClosedForm = true;
};

struct IkSolution {
  JointVector q;
  double positionError = 0.0;    ///< [m]
  double orientationError = 0.0; ///< [rad]
  int iterations = 0;
  bool singular = false; ///< closed form: a degenerate branch (stretched arm, aligned wrist axes)
};

struct IkResult {
  IkStatus status = IkStatus::Unreachable;
  /// Distinct converged solutions, in the order found; empty unless status is Converged.
  std::vector<IkSolution> solutions;
  /// The first converged solution, or the best attempt when none converged.
  IkSolution best;
  /// Tool pose at best.q.
  Eigen::Isometry3d reached = Eigen::Isometry3d::Identity();
  int starts = 0;     ///< starts tried
  int iterations = 0; ///< LM iterations over all starts
  /// Solved in closed form: `solutions` are every branch within the limits, the one nearest the
  /// first start first (all of them only when enumerating).
  bool closedForm = false;
  /// The closed form applied to this arm and waypoint: `closedForm`, or it proved that no exact
  /// solution lies within the limits.
  bool closedFormApplies = false;
  /// The constrained position lies farther from the base than the arm reaches (a bound from
  /// its DH lengths, strokes and tool): only the given starts were tried, for the closest pose.
  bool beyondReach = false;
};

/// Random restarts the numeric solver still tries after the closed form found no solution
/// (the target is then unreachable exactly, but may be reached within its tolerance).
inline constexpr int kRestartsAfterClosedForm = 2;

/// Holds the workspace of the solver; reuse one per thread. solve() does not allocate once the
/// solver has seen a robot of that size (solutions are kept in reserved storage).
class IkSolver {
public:
  explicit IkSolver(IkOptions options = {});

  const IkOptions& options() const { return m_options; }
  void setOptions(const IkOptions& options);

  /// Solves for one waypoint: the given starts first (warm starts, in order), then random
  /// restarts drawn within the joint limits (`restarts` of them; < 0: the options' count; none
  /// for a target beyond the arm's reach, at most kRestartsAfterClosedForm when the closed
  /// form applied and found no solution; at least one start in all). Returns a reference to
  /// the solver's result, valid until the next call.
  const IkResult& solve(const Robot& robot, const Waypoint& target,
                        std::span<const JointVector> starts, int restarts = -1);

  /// True when the waypoint's constrained position components are farther from the base than
  /// the arm can reach, by more than the waypoint's tolerance (a necessary test, cheap).
  static bool beyondReach(const Robot& robot, const Waypoint& target);

  /// Reseeds the random restarts (the optimiser gives each evaluation its own stream).
  void reseed(std::uint64_t seed) { m_rng.seed(seed); }

  /// True when the two joint vectors describe the same solution within `tolerance` (revolute
  /// joints compared modulo 2 pi).
  static bool sameSolution(const Robot& robot, const JointVector& a, const JointVector& b,
                           double tolerance);

private:
  struct Attempt;
  struct Rows;
  Rows rowsFor(const Waypoint& target) const;
  void attempt(const Robot& robot, const Waypoint& target, const Rows& rows, JointVector q,
               Attempt& out);
  double residual(const Robot& robot, const Waypoint& target, const Rows& rows,
                  const KinematicsData& kin,
                  Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>& e, int& m,
                  double& posErr, double& oriErr) const;
  void taskJacobianRows(
      const Robot& robot, const Waypoint& target, const Rows& rows, const KinematicsData& kin,
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMaxJoints>& Jt) const;
  void randomStart(const Robot& robot, JointVector& q);
  void clampToLimits(const Robot& robot, JointVector& q) const;
  void normalise(const Robot& robot, JointVector& q) const;
  bool solveInClosedForm(const Robot& robot, const Waypoint& target,
                         std::span<const JointVector> starts, bool& applies);

  IkOptions m_options;
  bool m_limitsActive = true; ///< whether the current phase of attempt() enforces joint limits
  IkResult m_result;
  std::mt19937_64 m_rng;
  KinematicsData m_kin[2];
  Jacobian m_J;
  std::vector<ClosedFormSolution> m_closed;
  /// The family of the robot last solved, and what it was detected from (a design run solves
  /// every waypoint of one candidate in turn: detection runs once per candidate).
  IkFamily m_family;
  std::array<double, 7 * kMaxJoints + 33> m_familyKey{};
  int m_familyKeySize = -1;
  const IkFamily& familyOf(const Robot& robot);
};

} // namespace ms
