#pragma once
/// \file
/// Task analysis (the thesis' section 4.2): for one robot and a task, at every waypoint a joint
/// solution, its status and residual, and the six indices; a summary per index; and the
/// comparison of several robots on the same task with the best value of each index marked.

#include "ik/ik_solver.hpp"
#include "indices/indices.hpp"
#include "search/evonorm.hpp"

#include <array>
#include <atomic>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ms {

enum class IkMethod { LevenbergMarquardt, EvoNorm };

/// Which of several IK solutions of a waypoint the analysis uses.
enum class SolutionChoice {
  BestIndices,    ///< the solution that is best on most of the thesis' six indices (thesis: "the IK with
                  ///< the best indices"); ties: lower CN, then closer to the previous waypoint
  BestIndex,      ///< the best on AnalysisOptions::preferredIndex
  ClosestToStart, ///< the closest to the warm start (the previous waypoint's solution)
  FirstFound,     ///< the first one found
};

struct AnalysisOptions {
  IkMethod method = IkMethod::LevenbergMarquardt;
  IkOptions ik = [] {
    IkOptions o;
    o.enumerate = true;
    o.restarts = 24;
    return o;
  }();
  EvoNormOptions evonorm;
  SolutionChoice choice = SolutionChoice::BestIndices;
  Index preferredIndex = Index::CN;
  /// Characteristic length [m]; unset: the one that minimises the mean CN over the solutions.
  std::optional<double> characteristicLength;
  /// First start of waypoint 1; later waypoints start from the previous one's solution.
  std::optional<Eigen::VectorXd> initialGuess;
  /// Looked at between waypoints: when set, analyzeTask throws Cancelled (search/run_control.hpp).
  const std::atomic<bool>* cancel = nullptr;
};

struct WaypointAnalysis {
  IkStatus status = IkStatus::Unreachable;
  Eigen::VectorXd q;             ///< chosen solution, or the closest attempt
  double positionError = 0.0;    ///< [m]
  double orientationError = 0.0; ///< [rad]
  Eigen::Isometry3d reached = Eigen::Isometry3d::Identity();
  int solutionsFound = 0;
  bool closedForm = false; ///< solved in closed form (every branch), else numerically
  ComponentMask rows;  ///< task rows of the indices (the waypoint's constraints)
  IndexValues indices; ///< at q (also for unreached waypoints, at the closest pose)
};

/// min, mean, max of one index over the reached waypoints where it is defined.
struct IndexSummary {
  double min = 0.0, mean = 0.0, max = 0.0;
  int count = 0;
};

struct TaskAnalysis {
  std::string robot;
  std::vector<WaypointAnalysis> waypoints;
  double characteristicLength = 1.0;
  bool lengthNeeded = false; ///< some waypoint mixes translation and rotation rows
  bool lengthAutomatic = false;
  PerIndex<IndexSummary> summary; ///< in kAllIndices order
  int reachedCount = 0;
  /// The arm's closed-form IK family ("" when none; ik/closed_form_ik.hpp), and the waypoints
  /// solved with it.
  std::string ikFamily;
  int closedFormCount = 0;
};

/// Which IK solver the analysis used, as a sentence: "IK in closed form (elbow arm ...) at every
/// waypoint, every branch", "numeric IK: ... has no finite solution set for these waypoints'
/// rows (redundant)", "numeric IK: no closed form for this structure", or both counts.
std::string describeIkSolver(const TaskAnalysis& analysis);

/// Analyses one robot on the task. Throws ValidationError for an invalid robot or task.
/// The solution of one waypoint that `o.choice` picks among `solutions` (their index values in
/// `values`; `start`, if any, the warm start that ClosestToStart and the ties measure from).
/// BestIndices counts the thesis' six indices only, whatever else the criteria table holds.
std::size_t chooseSolution(const Robot& robot, const std::vector<IkSolution>& solutions,
                           const std::vector<IndexValues>& values, const Eigen::VectorXd* start,
                           const AnalysisOptions& o);

TaskAnalysis analyzeTask(const Robot& robot, const Task& task, const AnalysisOptions& options = {});

/// The thesis' comparison tables (4.2.11, 4.3.21): robot x waypoint x index.
struct Comparison {
  std::vector<const TaskAnalysis*> analyses;
  int waypoints = 0;
  /// best[w][k][r]: robot r has the best value of index k at waypoint w (ties all marked).
  std::vector<PerIndex<std::vector<bool>>> best;
  /// bestMean[k][r]: robot r has the best mean of index k over the task.
  PerIndex<std::vector<bool>> bestMean;
};

/// Marks, per waypoint and index, the robots with the best value among those that reach the
/// waypoint and where the value is defined. Throws std::invalid_argument unless every analysis
/// has the same number of waypoints.
Comparison compareAnalyses(std::span<const TaskAnalysis> analyses);

} // namespace ms
