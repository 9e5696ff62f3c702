#include "analysis/task_analysis.hpp"

#include "ik/closed_form_ik.hpp"
#include "ik/evonorm_ik.hpp"
#include "model/validation.hpp"
#include "search/run_control.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ms {
namespace {

double jointDistance(const Robot& robot, const JointVector& a, const Eigen::VectorXd& b) {
  double d = 0.0;
  for (int i = 0; i < robot.dof(); ++i) {
    double x = a(i) - b(i);
    if (robot.joints[i].isRevolute()) x = std::remainder(x, 2.0 * M_PI);
    d += x * x;
  }
  return std::sqrt(d);
}

} // namespace

std::size_t chooseSolution(const Robot& robot, const std::vector<IkSolution>& solutions,
                           const std::vector<IndexValues>& values, const Eigen::VectorXd* start,
                           const AnalysisOptions& o) {
  const std::size_t count = solutions.size();
  if (count <= 1 || o.choice == SolutionChoice::FirstFound) return 0;
  auto distance = [&](std::size_t i) {
    return start ? jointDistance(robot, solutions[i].q, *start) : 0.0;
  };
  std::size_t chosen = 0;
  if (o.choice == SolutionChoice::ClosestToStart) {
    for (std::size_t i = 1; i < count; ++i)
      if (distance(i) < distance(chosen)) chosen = i;
    return chosen;
  }
  if (o.choice == SolutionChoice::BestIndex) {
    for (std::size_t i = 1; i < count; ++i)
      if (isBetter(o.preferredIndex, values[i].value(o.preferredIndex),
                 values[chosen].value(o.preferredIndex)))
        chosen = i;
    return chosen;
  }
  // BestIndices: count the thesis' six indices on which each solution is (jointly) best.
  std::vector<int> score(count, 0);
  for (const Criterion& c : criteria()) {
    if (!c.thesis) continue;
    const Index k = c.id;
    std::size_t top = 0;
    for (std::size_t i = 1; i < count; ++i)
      if (isBetter(k, values[i].value(k), values[top].value(k))) top = i;
    for (std::size_t i = 0; i < count; ++i)
      if (!std::isnan(values[i].value(k)) && tiesWith(values[i].value(k), values[top].value(k)))
        ++score[i];
  }
  for (std::size_t i = 1; i < count; ++i) {
    if (score[i] != score[chosen]) {
      if (score[i] > score[chosen]) chosen = i;
      continue;
    }
    if (isBetter(Index::CN, values[i].cn, values[chosen].cn))
      chosen = i;
    else if (tiesWith(values[i].cn, values[chosen].cn) && distance(i) < distance(chosen))
      chosen = i;
  }
  return chosen;
}

TaskAnalysis analyzeTask(const Robot& robot, const Task& task, const AnalysisOptions& o) {
  requireValid(robot);
  requireValid(task);
  if (o.initialGuess) requireJointVector(robot, *o.initialGuess, "initial guess");
  if (o.characteristicLength && !(*o.characteristicLength > 0.0))
    throw std::invalid_argument("the characteristic length must be positive");

  TaskAnalysis out;
  out.robot = robot.name;
  out.ikFamily = detectIkFamily(robot).description();
  const std::size_t W = task.waypoints.size();

  // 1. IK at every waypoint, warm-started from the previous waypoint's first solution.
  IkSolver solver(o.ik);
  std::vector<IkResult> results(W);
  std::vector<JointVector> starts;
  if (o.initialGuess) starts.push_back(*o.initialGuess);
  for (std::size_t w = 0; w < W; ++w) {
    throwIfCancelled(o.cancel);
    if (o.method == IkMethod::EvoNorm) {
      EvoNormOptions eo = o.evonorm;
      eo.seed = o.evonorm.seed + w;
      results[w] = solveIkEvoNorm(robot, task.waypoints[w], eo);
    } else {
      results[w] = solver.solve(robot, task.waypoints[w], starts);
    }
    starts.assign(1, results[w].best.q);
  }

  // 2. The characteristic length, over every solution found.
  IndexData data;
  ComponentMask mixedRows;
  for (const Waypoint& wp : task.waypoints)
    if (needsCharacteristicLength(wp.constrained)) {
      out.lengthNeeded = true;
      mixedRows = wp.constrained;
      break;
    }
  if (o.characteristicLength) {
    out.characteristicLength = *o.characteristicLength;
  } else if (out.lengthNeeded) {
    std::vector<Eigen::VectorXd> qs;
    for (const IkResult& r : results)
      for (const IkSolution& s : r.solutions)
        qs.push_back(s.q);
    if (qs.empty())
      for (const IkResult& r : results)
        qs.push_back(r.best.q);
    out.characteristicLength = optimalCharacteristicLength(robot, data, qs, mixedRows);
    out.lengthAutomatic = true;
  }

  // 3. Indices of every solution; the chosen one per waypoint.
  std::optional<Eigen::VectorXd> previous = o.initialGuess;
  for (std::size_t w = 0; w < W; ++w) {
    throwIfCancelled(o.cancel);
    const Waypoint& wp = task.waypoints[w];
    const IkResult& r = results[w];
    const IndexOptions io{wp.constrained, out.characteristicLength};
    WaypointAnalysis a;
    a.status = r.status;
    a.rows = wp.constrained;
    a.solutionsFound = static_cast<int>(r.solutions.size());
    a.closedForm = r.closedForm;
    out.closedFormCount += r.closedForm ? 1 : 0;
    if (r.solutions.empty()) {
      a.q = r.best.q;
      a.positionError = r.best.positionError;
      a.orientationError = r.best.orientationError;
      a.reached = r.reached;
      a.indices = evaluateIndices(robot, data, a.q, io);
    } else {
      std::vector<IndexValues> values;
      for (const IkSolution& s : r.solutions)
        values.push_back(evaluateIndices(robot, data, s.q, io));
      const std::size_t c = chooseSolution(robot, r.solutions, values, previous ? &*previous : nullptr, o);
      const IkSolution& s = r.solutions[c];
      a.q = s.q;
      a.positionError = s.positionError;
      a.orientationError = s.orientationError;
      a.indices = values[c];
      a.reached = toolPose(robot, a.q);
      ++out.reachedCount;
    }
    previous = a.q;
    out.waypoints.push_back(std::move(a));
  }

  // 4. Summary over the reached waypoints.
  for (std::size_t k = 0; k < kAllIndices.size(); ++k) {
    IndexSummary& s = out.summary[k];
    s.min = std::numeric_limits<double>::infinity();
    s.max = -std::numeric_limits<double>::infinity();
    double sum = 0.0;
    for (const WaypointAnalysis& a : out.waypoints) {
      const double v = a.indices.value(kAllIndices[k]);
      if (a.status != IkStatus::Converged || std::isnan(v)) continue;
      s.min = std::min(s.min, v);
      s.max = std::max(s.max, v);
      sum += v;
      ++s.count;
    }
    if (s.count == 0)
      s.min = s.max = s.mean = std::numeric_limits<double>::quiet_NaN();
    else
      s.mean = sum / s.count;
  }
  return out;
}

std::string describeIkSolver(const TaskAnalysis& a) {
  const int n = static_cast<int>(a.waypoints.size());
  if (n > 0 && a.closedFormCount == n)
    return "IK in closed form (" + a.ikFamily + ") at every waypoint, every branch";
  if (a.closedFormCount > 0)
    return "IK in closed form (" + a.ikFamily + ") at " + std::to_string(a.closedFormCount) +
           " of " + std::to_string(n) + " waypoints, numeric at the others";
  if (!a.ikFamily.empty())
    return "numeric IK: the " + a.ikFamily +
           " has no finite solution set for these waypoints' rows (redundant, or other rows)";
  return "numeric IK: no closed form for this structure";
}

Comparison compareAnalyses(std::span<const TaskAnalysis> analyses) {
  Comparison c;
  if (analyses.empty()) return c;
  c.waypoints = static_cast<int>(analyses.front().waypoints.size());
  for (const TaskAnalysis& a : analyses) {
    if (static_cast<int>(a.waypoints.size()) != c.waypoints)
      throw std::invalid_argument("robot '" + a.robot + "' was analysed on " +
                                  std::to_string(a.waypoints.size()) + " waypoints, not " +
                                  std::to_string(c.waypoints));
    c.analyses.push_back(&a);
  }
  const std::size_t R = analyses.size();
  auto mark = [&](auto value, auto eligible, Index index, std::vector<bool>& out) {
    out.assign(R, false);
    int top = -1;
    for (std::size_t r = 0; r < R; ++r) {
      if (!eligible(r) || std::isnan(value(r))) continue;
      if (top < 0 || isBetter(index, value(r), value(static_cast<std::size_t>(top))))
        top = static_cast<int>(r);
    }
    if (top < 0) return;
    for (std::size_t r = 0; r < R; ++r)
      out[r] = eligible(r) && !std::isnan(value(r)) &&
               tiesWith(value(r), value(static_cast<std::size_t>(top)));
  };
  c.best.resize(static_cast<std::size_t>(c.waypoints));
  for (int w = 0; w < c.waypoints; ++w)
    for (std::size_t k = 0; k < kIndexCount; ++k) {
      const Index index = kAllIndices[k];
      mark([&](std::size_t r) { return analyses[r].waypoints[w].indices.value(index); },
           [&](std::size_t r) { return analyses[r].waypoints[w].status == IkStatus::Converged; },
           index, c.best[w][k]);
    }
  for (std::size_t k = 0; k < kIndexCount; ++k)
    mark([&](std::size_t r) { return analyses[r].summary[k].mean; },
         [&](std::size_t r) { return analyses[r].summary[k].count > 0; }, kAllIndices[k],
         c.bestMean[k]);
  return c;
}

} // namespace ms
