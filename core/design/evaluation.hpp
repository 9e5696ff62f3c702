#pragma once
/// \file
/// One candidate robot on a task, as every design run scores it: IK at every waypoint, warm
/// started from the previous waypoint's solution, QEP (the squared, weighted end-effector error
/// summed over the waypoints) and the mean of each index over the reached waypoints.

#include "ik/ik_solver.hpp"
#include "model/drive.hpp"
#include "indices/indices.hpp"

#include <array>
#include <limits>
#include <optional>

namespace ms {

/// The drives' outcome on a path.
struct PathDriveOutcome {
  double mass = 0.0;        ///< [kg], of the sized or checked drives
  double utilisation = 0.0; ///< the worst
  int failures = 0;         ///< joints without a passing drive (at least 1 for a sizing that did not converge)
};

struct DesignEvaluation {
  double qep = 0.0;                ///< sum over waypoints of the squared (weighted) residual [m^2]
  int reached = 0;                 ///< waypoints within their tolerances
  PerIndex<double> indices{}; ///< mean of each criterion over the reached waypoints (NaN: none)
  int ikStarts = 0;                ///< numeric IK starts tried over the waypoints (0: closed form)
  int joints = 0;                  ///< the design's number of joints
  bool closedForm = false;         ///< every waypoint is one the closed-form IK solves
  /// The design's GCI when the run asks for it (designGci(); NaN when no sample counts).
  std::optional<double> gci;
  /// Path mode: the events of the task's timed path (trajectory/trajectory.hpp; 0: feasible),
  /// when it was planned. `indices` are then the path's time means.
  std::optional<int> pathEvents;
  /// Drive sizing (DriveTerm), when the drives were sized or checked on the path: their total
  /// mass, worst utilisation and the joints without a passing pair.
  std::optional<PathDriveOutcome> drives;
};

/// The evaluation of a design that is not a valid robot: QEP infinite, no index defined.
DesignEvaluation invalidDesignEvaluation();

/// Evaluates one robot on a task (IK with warm starts from waypoint to waypoint); the indices
/// use the characteristic length L for waypoints that mix translation and rotation rows. After
/// the first missed waypoint the others are solved from the warm start alone (no random
/// restarts): they only add their error to QEP.
DesignEvaluation evaluateDesign(const Robot& robot, const Task& task, IkSolver& solver,
                                IndexData& data, double characteristicLength);

/// Path mode: a plan that cannot be made counts as this many events.
inline constexpr int kUnplannablePath = 1000;

/// What the drives of a design do on its path.
enum class PathDrives {
  None,  ///< not looked at
  Size,  ///< sized from the catalogue (drive/sizing.hpp): the lightest pairs that pass
  Check, ///< the drives the design has are checked (a run whose drives are genes); a joint
         ///< without one fails
};

struct PathEvaluationOptions {
  double timeStep = 0.05;           ///< [s]
  double characteristicLength = 0.0; ///< for mixed rows; 0: the task analysis' choice
  PathDrives drives = PathDrives::None;
  const DriveCatalogue* catalogue = nullptr; ///< PathDrives::Size: the catalogue to size from
  double margin = 0.2;                       ///< the drives' safety margin
};

/// A design's timed path: its events, the criteria's time means and, when asked and the path
/// has no event, what the drives do.
struct PathEvaluation {
  int events = 0;           ///< capped at kUnplannablePath, which a plan that cannot be made has
  PerIndex<double> indices; ///< time means (NaN: undefined, or no plan)
  std::optional<PathDriveOutcome> drives;
};

/// Plans the task's timed path for the design (the task must have one; without, or when the
/// plan fails, the evaluation has kUnplannablePath events and no index).
PathEvaluation evaluatePath(const Robot& robot, const Task& task, const PathEvaluationOptions& options);

/// A design's evaluation in path mode: `path` replaces e's indices and sets its path events and
/// drive outcome (left unset without one).
void applyPath(const PathEvaluation& path, DesignEvaluation& e);

/// Gosselin and Angeles' global conditioning index of a design for a task: the mean of 1/CN over
/// `samples` joint-space samples (workspace/workspace.hpp: two scrambled Sobol replicas of one
/// fixed seed, the same for every design, so designs are compared on the same points), on the
/// rows the task's waypoints constrain (their union) with the characteristic length L, and only
/// over the samples whose tool point lies in the task's region when it has one. One thread (the
/// design run parallelises over designs). NaN when no sample lies in the region or the robot
/// cannot be sampled (a prismatic joint without limits).
double designGci(const Robot& robot, const Task& task, long samples, double characteristicLength);

} // namespace ms
