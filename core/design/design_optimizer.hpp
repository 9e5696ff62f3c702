#pragma once
/// \file
/// Task-based design of a robot with EvoNorm (the thesis' chapter 3): each individual is a
/// design vector of a DesignSpace; its robot is evaluated by IK at every waypoint of the task
/// (QEP, the squared residual summed over the waypoints) and by the six indices at the
/// solutions (their mean over the reached waypoints).
///
/// Fitness, to minimise:
/// - FitnessForm::Thesis, Eq. 3.3.2: fe = QEP + sum over the chosen indices k of
///   w_k MetDisc(QEP / 6, BV_k, AV_k), where MetDisc (Eq. 3.3.1) adds QEP / 6 when the
///   individual's index value AV_k is not better than BV_k in that index's direction. Readings
///   chosen where the thesis is ambiguous: BV_k is, per index, the best value any individual
///   has shown since generation 0, updated after each generation (so the order of evaluation
///   inside a generation cannot matter); in generation 0 there is no BV and no penalty; an
///   undefined index value (NaN) is never better. Known blind spot: a design that reaches every
///   waypoint exactly has fe = 0 whatever its indices.
/// - FitnessForm::Weighted keeps rewarding the indices: reachability as a constraint (a design
///   with QEP above the task's squared tolerances scores 1e6 + QEP) plus
///   sum_k w_k s_k, s_k = log(v_k) for "lower is better" and -log(v_k) for "higher is better"
///   (scale-free; an undefined or non-positive value scores +50).
///
/// Runs are deterministic for a seed at any thread count: individual i of generation g solves
/// its IK with a random stream seeded from (seed, g, i), and results are placed by index.

#include "ik/ik_solver.hpp"
#include "indices/indices.hpp"
#include "design/design_space.hpp"
#include "search/evonorm.hpp"

#include <array>
#include <atomic>
#include <functional>
#include <mutex>
#include <optional>

namespace ms {

enum class FitnessForm { Thesis, Weighted };

struct DesignEvaluation {
  double qep = 0.0;                ///< sum over waypoints of the squared (weighted) residual [m^2]
  int reached = 0;                 ///< waypoints within their tolerances
  std::array<double, 6> indices{}; ///< mean of each index over the reached waypoints (NaN: none)
};

struct DesignOptions {
  EvoNormOptions evonorm;
  FitnessForm fitness = FitnessForm::Thesis;
  std::array<bool, 6> useIndex{true, true, true, true, true, true}; ///< in kAllIndices order
  std::array<double, 6> weights{1, 1, 1, 1, 1, 1};
  /// Direction of each index (kAllIndices order); the default is the thesis' (indexDirection()).
  std::array<Better, 6> directions = [] {
    std::array<Better, 6> d{};
    for (std::size_t k = 0; k < 6; ++k)
      d[k] = indexDirection(kAllIndices[k]);
    return d;
  }();
  int threads = 0;                 ///< 0: all hardware threads
  bool seedWithTemplate = false;   ///< put the template robot into the first generation
  double characteristicLength = 0; ///< for mixed-row tasks; 0: 1 m
  IkOptions ik = [] {
    IkOptions o;
    o.restarts = 4;
    o.maxIterations = 60;
    o.polish = false;
    return o;
  }();
};

/// A non-dominated design of a multi-objective run (NSGA-II).
struct ParetoPoint {
  Eigen::VectorXd design;
  DesignEvaluation evaluation;
  std::vector<double>
      objectives; ///< QEP, then the chosen indices as minimised (see paretoObjectives)
};

struct GenerationReport {
  int generation = 0;
  int generations = 0;
  double bestFitness = 0.0; ///< best ever
  DesignEvaluation best;    ///< evaluation of the best ever
  Eigen::VectorXd bestDesign;
  double meanFitness = 0.0;        ///< of this generation (finite values)
  double spread = 0.0;             ///< standard deviation of this generation's fitness
  long evaluations = 0;            ///< so far
  double seconds = 0.0;            ///< since the start
  std::vector<ParetoPoint> pareto; ///< NSGA-II: the first non-dominated front of the population
};

/// The state after a finished generation, from which optimizeDesign() continues exactly.
struct DesignCheckpoint {
  EvoNormState evonorm;
  std::array<double, 6> bestSoFar{};
  bool haveBestSoFar = false;
  std::vector<GenerationReport> history;
  Eigen::VectorXd bestDesign;
  double bestFitness = 0.0;
  DesignEvaluation best;
  long evaluations = 0;
};

/// Stop and pause, shared with the thread that runs optimizeDesign().
struct RunControl {
  std::atomic<bool> stop{false};
  std::atomic<bool> pause{false};
  /// When set before the run, optimizeDesign() (EvoNorm) keeps the checkpoint of the last
  /// finished generation in `latest`, so that another thread can save a running run.
  bool keepCheckpoint = false;
  std::mutex mutex; ///< guards latest
  std::optional<DesignCheckpoint> latest;

  /// A copy of `latest` (empty before the first generation or without keepCheckpoint).
  std::optional<DesignCheckpoint> latestCheckpoint() {
    std::lock_guard<std::mutex> lock(mutex);
    return latest;
  }
};

struct DesignResult {
  Eigen::VectorXd bestDesign;
  Robot bestRobot;
  double bestFitness = 0.0;
  DesignEvaluation best;
  std::vector<GenerationReport> history;
  bool stopped = false;
  std::vector<ParetoPoint> pareto; ///< NSGA-II: the final non-dominated front
  DesignCheckpoint checkpoint;     ///< EvoNorm: to continue this run (see optimizeDesign)
};

/// Objectives of NSGA-II, all minimised: QEP, then for each chosen index log(v) ("lower is
/// better") or -log(v) ("higher is better"); an undefined or non-positive value gives +50.
std::vector<double> paretoObjectives(const DesignEvaluation& e, const DesignOptions& options);

/// NSGA-II (pagmo2) over paretoObjectives(); the population is rounded up to a multiple of 4, as
/// pagmo's NSGA-II needs. Reports carry the first non-dominated front.
DesignResult
optimizeDesignNsga2(const DesignSpace& space, const Task& task, const DesignOptions& options,
                    const std::function<void(const GenerationReport&)>& onGeneration = {},
                    RunControl* control = nullptr);

/// CMA-ES (pagmo2) on the thesis' scalar fitness, with the best-so-far index values updated
/// after each generation as for EvoNorm.
DesignResult
optimizeDesignCmaes(const DesignSpace& space, const Task& task, const DesignOptions& options,
                    const std::function<void(const GenerationReport&)>& onGeneration = {},
                    RunControl* control = nullptr);

/// Evaluates one robot on a task (IK with warm starts from waypoint to waypoint).
DesignEvaluation evaluateDesign(const Robot& robot, const Task& task, IkSolver& solver,
                                IndexData& data, double characteristicLength);

/// True when a is strictly better than b in direction `better` (NaN is never better; anything
/// beats NaN).
bool betterOn(Better better, double a, double b);
/// betterOn() in the index's own direction.
bool betterOn(Index index, double a, double b);

/// Raises each best-so-far index value (NaN: none yet) to the evaluation's where it is better
/// in the options' directions.
void updateBestSoFar(std::array<double, 6>& bestSoFar, const DesignEvaluation& e,
                     const DesignOptions& options);

/// Throws std::invalid_argument unless the space and the task can be optimised over.
void requireRunnable(const DesignSpace& space, const Task& task);

/// MetDisc (thesis Eq. 3.3.1, direction-aware): `penalty` unless `current` is better than
/// `bestSoFar` in direction `better`.
double metDisc(double penalty, Better better, double bestSoFar, double current);
/// metDisc() in the index's own direction.
double metDisc(double penalty, Index index, double bestSoFar, double current);

/// s_k of the weighted fitness and of NSGA-II's objectives: log(v) when lower is better,
/// -log(v) when higher is; an undefined or non-positive value gives +50.
double indexScore(Better better, double value);

/// Eq. 3.3.2 for one evaluation, given the best-so-far values (bestSoFar empty: generation 0).
double thesisFitness(const DesignEvaluation& e, const std::array<double, 6>* bestSoFar,
                     const DesignOptions& options);
double weightedFitness(const DesignEvaluation& e, const Task& task, const DesignOptions& options);

/// Runs EvoNorm on the design space. `onGeneration` is called on the calling thread after each
/// generation. `control` (optional) stops within one individual's evaluation (a few ms) and
/// pauses between individuals; a stopped run returns the best of the finished generations.
/// `resume` continues a run from its checkpoint (same space, task and options but possibly more
/// generations); the continued run is identical to one that was never interrupted.
DesignResult optimizeDesign(const DesignSpace& space, const Task& task,
                            const DesignOptions& options,
                            const std::function<void(const GenerationReport&)>& onGeneration = {},
                            RunControl* control = nullptr,
                            const DesignCheckpoint* resume = nullptr);

} // namespace ms
