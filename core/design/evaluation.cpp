#include "design/evaluation.hpp"

#include "drive/drive_check.hpp"
#include "drive/sizing.hpp"
#include "kinematics/pose_error.hpp"
#include "trajectory/trajectory.hpp"
#include "workspace/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ms {

DesignEvaluation invalidDesignEvaluation() {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  DesignEvaluation e;
  e.qep = std::numeric_limits<double>::infinity();
  e.indices.fill(kNaN);
  return e;
}

void evaluatePath(const Robot& robot, const Task& task, double timeStep, double L,
                  DesignEvaluation& e, const DriveCatalogue* drives, double margin, bool size) {
  try {
    TrajectoryOptions o;
    o.timeStep = timeStep;
    o.characteristicLength = L;
    const TrajectoryResult r = planTrajectory(robot, task, o);
    e.pathEvents = static_cast<int>(std::min<std::size_t>(r.events.size(), kUnplannablePath));
    for (std::size_t k = 0; k < kIndexCount; ++k)
      e.indices[k] = r.indices[k].defined > 0 ? r.indices[k].mean
                                              : std::numeric_limits<double>::quiet_NaN();
    if (drives && e.pathEvents == 0 && !size) {
      const DriveReport checked = checkDrives(robot, task.path->payload, r.samples, margin);
      e.driveMass = checked.driveMass;
      e.driveUtilisation = checked.worstUtilisation;
      e.driveFailures = 0;
      for (int j = 0; j < robot.dof(); ++j) {
        const auto& u = j < static_cast<int>(checked.joints.size())
                            ? checked.joints[static_cast<std::size_t>(j)]
                            : std::optional<DriveUtilisation>{};
        e.driveFailures += !u || !u->passes(margin);
      }
    } else if (drives && e.pathEvents == 0) {
      SizingOptions so;
      so.margin = margin;
      const SizingResult sized = sizeDrives(robot, task.path->payload, r.samples, *drives, so);
      e.driveMass = sized.report.driveMass;
      e.driveUtilisation = sized.report.worstUtilisation;
      e.driveFailures = 0;
      for (const JointSizing& j : sized.joints)
        e.driveFailures += j.sized && !j.found;
      if (!sized.converged) e.driveFailures = std::max(e.driveFailures, 1);
    }
  } catch (const std::exception&) {
    e.pathEvents = kUnplannablePath;
    e.indices.fill(std::numeric_limits<double>::quiet_NaN());
  }
}

double designGci(const Robot& robot, const Task& task, long samples, double L) {
  WorkspaceOptions o;
  o.samples = std::max(samples, 2L);
  o.replicas = 2;
  o.seed = 1;
  o.threads = 1;
  o.region = task.region;
  ComponentMask rows;
  for (const Waypoint& w : task.waypoints)
    rows = ComponentMask::fromBits(rows.bits() | w.constrained.bits());
  o.rows = rows.empty() ? ComponentMask::position() : rows;
  o.characteristicLength = L > 0.0 ? L : 1.0;
  try {
    return analyzeWorkspace(robot, o).gciJoint.value;
  } catch (const std::invalid_argument&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

DesignEvaluation evaluateDesign(const Robot& robot, const Task& task, IkSolver& solver,
                                IndexData& data, double L) {
  DesignEvaluation e;
  PerIndex<double> sum{};
  PerIndex<int> count{};
  JointVector previous;
  bool havePrevious = false;
  // Once a waypoint is missed the design carries the miss in its QEP (and in the weighted
  // fitness it violates the reach constraint): the later waypoints only need their error, and
  // are solved from the warm start alone. Random restarts there cost most of such a design's
  // evaluation and rarely change its rank.
  int restarts = -1; // the solver's own count
  e.joints = robot.dof();
  e.closedForm = true;
  for (const Waypoint& w : task.waypoints) {
    const IkResult& r =
        havePrevious ? solver.solve(robot, w, std::span<const JointVector>(&previous, 1), restarts)
                     : solver.solve(robot, w, {}, restarts);
    e.ikStarts += r.starts;
    e.closedForm = e.closedForm && r.closedFormApplies;
    if (r.status != IkStatus::Converged) restarts = 0;
    const PoseError pe = poseError(r.reached, w);
    e.qep += pe.weightedSquared;
    if (r.best.q.size() == robot.dof()) {
      previous = r.best.q;
      havePrevious = true;
    }
    if (r.status != IkStatus::Converged) continue;
    ++e.reached;
    const IndexValues v = evaluateIndices(robot, data, r.best.q, {w.constrained, L});
    for (std::size_t k = 0; k < kIndexCount; ++k) {
      const double x = v.value(kAllIndices[k]);
      if (std::isnan(x)) continue;
      sum[k] += x;
      ++count[k];
    }
  }
  for (std::size_t k = 0; k < kIndexCount; ++k)
    e.indices[k] = count[k] ? sum[k] / count[k] : std::numeric_limits<double>::quiet_NaN();
  return e;
}

} // namespace ms
