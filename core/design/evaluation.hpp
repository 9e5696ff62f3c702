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

namespace ms {

struct DesignEvaluation {
  double qep = 0.0;                ///< sum over waypoints of the squared (weighted) residual [m^2]
  int reached = 0;                 ///< waypoints within their tolerances
  PerIndex<double> indices{}; ///< mean of each criterion over the reached waypoints (NaN: none)
  int ikStarts = 0;                ///< numeric IK starts tried over the waypoints (0: closed form)
  int joints = 0;                  ///< the design's number of joints
  bool closedForm = false;         ///< every waypoint is one the closed-form IK solves
  /// The design's GCI when the run asks for it (designGci()); NaN otherwise.
  double gci = std::numeric_limits<double>::quiet_NaN();
  /// Path mode: the events of the task's timed path (trajectory/trajectory.hpp; 0: feasible);
  /// -1 when the path was not planned. `indices` are then the path's time means.
  int pathEvents = -1;
  /// Drive sizing (DriveTerm): the sized drives' total mass [kg] and worst utilisation, and the
  /// joints without a passing pair (-1: not sized).
  double driveMass = std::numeric_limits<double>::quiet_NaN();
  double driveUtilisation = std::numeric_limits<double>::quiet_NaN();
  int driveFailures = -1;
};

/// The evaluation of a design that is not a valid robot: QEP infinite, no index defined.
DesignEvaluation invalidDesignEvaluation();

/// Evaluates one robot on a task (IK with warm starts from waypoint to waypoint); the indices
/// use the characteristic length L for waypoints that mix translation and rotation rows. After
/// the first missed waypoint the others are solved from the warm start alone (no random
/// restarts): they only add their error to QEP.
DesignEvaluation evaluateDesign(const Robot& robot, const Task& task, IkSolver& solver,
                                IndexData& data, double characteristicLength);

/// Path mode: plans the task's timed path for the design at `timeStep` (the task must have one)
/// and replaces e's indices by the path's time means; e.pathEvents counts the path's events (a
/// plan that cannot be made counts as kUnplannablePath events). With `drives`, a path without
/// events also sizes the design's drives (drive/sizing.hpp) with `margin` and fills e.drive*.
inline constexpr int kUnplannablePath = 1000;
/// With `size` false (a run whose drives are genes) the drives the design has are checked
/// instead, and a joint without one counts as failing.
void evaluatePath(const Robot& robot, const Task& task, double timeStep, double characteristicLength,
                  DesignEvaluation& e, const DriveCatalogue* drives = nullptr,
                  double margin = 0.2, bool size = true);

/// Gosselin and Angeles' global conditioning index of a design for a task: the mean of 1/CN over
/// `samples` joint-space samples (workspace/workspace.hpp: two scrambled Sobol replicas of one
/// fixed seed, the same for every design, so designs are compared on the same points), on the
/// rows the task's waypoints constrain (their union) with the characteristic length L, and only
/// over the samples whose tool point lies in the task's region when it has one. One thread (the
/// design run parallelises over designs). NaN when no sample lies in the region or the robot
/// cannot be sampled (a prismatic joint without limits).
double designGci(const Robot& robot, const Task& task, long samples, double characteristicLength);

} // namespace ms
