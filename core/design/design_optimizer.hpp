#pragma once
/// \file
/// Task-based design of a robot with EvoNorm (the thesis' chapter 3): each individual is a
/// design vector of a DesignSpace; its robot is evaluated by IK at every waypoint of the task
/// (QEP, the squared residual summed over the waypoints) and by the six indices at the
/// solutions (their mean over the reached waypoints).
///
/// The fitness forms (the thesis' Eq. 3.3.2 and a weighted one) are in design/fitness.hpp.
///
/// Runs are deterministic for a seed at any thread count: individual i of generation g solves
/// its IK with a random stream seeded from (seed, g, i), and results are placed by index.

#include "design/design_space.hpp"
#include "design/evaluation.hpp"
#include "design/fitness.hpp"
#include "ik/ik_solver.hpp"
#include "search/evonorm.hpp"
#include "search/history.hpp"
#include "search/run_control.hpp"

#include <array>
#include <functional>
#include <mutex>
#include <optional>

namespace ms {

/// What a design run needs besides the space and the task: the fitness (its form, indices,
/// weights and directions), the EvoNorm settings (population, generations and seed serve
/// NSGA-II and CMA-ES too), threads, seeding and the IK of each evaluation.
struct DesignOptions : FitnessSettings {
  EvoNormOptions evonorm;
  /// Structure-free design (a space with choices): the largest share of EvoNorm's selected set
  /// that designs of one structure may take (EvoNormOptions::maxGroupShare), so that the
  /// population keeps several structures; 1: no cap.
  double structureShare = 0.5;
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

/// The best design of one structure that a structure-free run has met (DesignSpace::
/// structureKey()). A run keeps the kMaxStructuresKept best structures, best first.
struct StructureBest {
  std::string key;
  std::string family; ///< the closed-form IK family of the best design (detectIkFamily), or ""
  int joints = 0;
  long evaluations = 0; ///< designs of this structure evaluated since it was first kept
  double fitness = 0.0; ///< the run's scalar fitness (NSGA-II: QEP)
  Eigen::VectorXd design;
  DesignEvaluation evaluation;
};
inline constexpr std::size_t kMaxStructuresKept = 200;

/// Counts a design (x, its fitness and evaluation) in `structures`: a new structure is added,
/// a known one counts the evaluation and keeps the better design (the earlier on a tie); the
/// list stays sorted best first (stable) and at most kMaxStructuresKept long.
void recordStructure(std::vector<StructureBest>& structures, const DesignSpace& space,
                     const Eigen::VectorXd& x, double fitness, const DesignEvaluation& e);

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
  std::vector<StructureBest> structures; ///< structure-free runs: the best structures so far
};

/// Appends a report to a run's history, which keeps the Pareto front and the structures of its
/// last generation only (an NSGA-II front of 100 designs is about 30 kB; kept for every generation, a long run's
/// history would grow without need, since only the latest front is shown and stored), and at
/// most kMaxHistoryKept reports, spread evenly over the run (search/history.hpp).
void appendToHistory(std::vector<GenerationReport>& history, GenerationReport report);

/// The state after a finished generation, from which optimizeDesign() continues exactly.
struct DesignCheckpoint {
  EvoNormState evonorm;
  PerIndex<double> bestSoFar{};
  bool haveBestSoFar = false;
  std::vector<GenerationReport> history;
  Eigen::VectorXd bestDesign;
  double bestFitness = 0.0;
  DesignEvaluation best;
  long evaluations = 0;
  std::vector<StructureBest> structures;
};

/// Stop and pause, shared with the thread that runs a design optimisation. Every algorithm
/// pauses between evaluations and stops within one evaluation (a stopped run keeps the best
/// of its finished generations).
struct RunControl : StopPause {
  /// When set before the run, optimizeDesign() (EvoNorm) keeps the checkpoint of the last
  /// finished generation in `latest`, so that another thread can save a running run.
  bool keepCheckpoint = false;
  mutable std::mutex mutex; ///< guards latest
  std::optional<DesignCheckpoint> latest;

  /// A copy of `latest` (empty before the first generation or without keepCheckpoint).
  std::optional<DesignCheckpoint> latestCheckpoint() const {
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
  std::vector<StructureBest> structures; ///< structure-free runs, best first
  DesignCheckpoint checkpoint;     ///< EvoNorm: to continue this run (see optimizeDesign)
};

/// NSGA-II (pagmo2) over paretoObjectives(); the population is rounded up to a multiple of 4, as
/// pagmo's NSGA-II needs. Reports carry the first non-dominated front.
DesignResult
optimizeDesignNsga2(const DesignSpace& space, const Task& task, const DesignOptions& options,
                    const std::function<void(const GenerationReport&)>& onGeneration = {},
                    RunControl* control = nullptr);

/// CMA-ES (pagmo2) on the options' scalar fitness: Eq. 3.3.2 with the best-so-far index values
/// updated after each generation as for EvoNorm, or the weighted fitness.
DesignResult
optimizeDesignCmaes(const DesignSpace& space, const Task& task, const DesignOptions& options,
                    const std::function<void(const GenerationReport&)>& onGeneration = {},
                    RunControl* control = nullptr);

/// Throws std::invalid_argument unless the space and the task can be optimised over.
void requireRunnable(const DesignSpace& space, const Task& task);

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
