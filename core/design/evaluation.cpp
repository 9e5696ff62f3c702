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

PathEvaluation evaluatePath(const Robot& robot, const Task& task, const PathEvaluationOptions& po) {
  PathEvaluation out;
  out.indices.fill(std::numeric_limits<double>::quiet_NaN());
  try {
    TrajectoryOptions o;
    o.timeStep = po.timeStep;
    o.characteristicLength = po.characteristicLength;
    const TrajectoryResult r = planTrajectory(robot, task, o);
    out.events = static_cast<int>(std::min<std::size_t>(r.events.size(), kUnplannablePath));
    for (std::size_t k = 0; k < kIndexCount; ++k)
      if (r.indices[k].defined > 0) out.indices[k] = r.indices[k].mean;
    if (out.events != 0) return out;
    if (po.drives == PathDrives::Check) {
      const DriveReport checked = checkDrives(robot, task.path->payload, r.samples, po.margin);
      PathDriveOutcome d{checked.driveMass, checked.worstUtilisation, 0};
      for (int j = 0; j < robot.dof(); ++j) {
        const auto& u = j < static_cast<int>(checked.joints.size())
                            ? checked.joints[static_cast<std::size_t>(j)]
                            : std::optional<DriveUtilisation>{};
        d.failures += !u || !u->passes(po.margin);
      }
      out.drives = d;
    } else if (po.drives == PathDrives::Size) {
      if (!po.catalogue) throw std::invalid_argument("drive sizing needs a catalogue");
      SizingOptions so;
      so.margin = po.margin;
      const SizingResult sized = sizeDrives(robot, task.path->payload, r.samples, *po.catalogue, so);
      PathDriveOutcome d{sized.report.driveMass, sized.report.worstUtilisation, 0};
      for (const JointSizing& j : sized.joints)
        d.failures += j.sized && !j.found;
      if (!sized.converged) d.failures = std::max(d.failures, 1);
      out.drives = d;
    }
  } catch (const std::exception&) {
    out.events = kUnplannablePath;
    out.indices.fill(std::numeric_limits<double>::quiet_NaN());
    out.drives.reset();
  }
  return out;
}

void applyPath(const PathEvaluation& path, DesignEvaluation& e) {
  e.pathEvents = path.events;
  e.indices = path.indices;
  if (path.drives) e.drives = path.drives;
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
