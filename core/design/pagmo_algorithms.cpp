// NSGA-II and CMA-ES from pagmo2 on the same design space and evaluation as EvoNorm. pagmo's
// headers stay in this file (they are slow to compile).

#include "design/design_optimizer.hpp"

#include "model/validation.hpp"
#include "search/statistics.hpp"
#include "search/worker_pool.hpp"

#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace ms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Order-independent seed from a design vector: the same design gets the same IK restarts
/// whenever and wherever it is evaluated.
std::uint64_t hashOf(const pagmo::vector_double& x, std::uint64_t seed) {
  std::uint64_t h = seed ^ 0xcbf29ce484222325ull;
  for (double v : x) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 0x100000001b3ull;
  }
  return h;
}

/// What the pagmo problem copies share: the evaluation machinery and, for CMA-ES, the
/// best-so-far index values and the evaluations of the current generation.
struct Shared {
  DesignSpace space;
  Task task;
  DesignOptions options;
  double L = 1.0;
  bool multiObjective = false;
  struct Worker {
    IkSolver solver;
    IndexData data;
  };
  /// One per thread of batch evaluations; the first also serves single evaluations (all
  /// evaluations hold the mutex, so they never overlap on it).
  std::vector<Worker> workers;
  std::unique_ptr<WorkerPool> pool; ///< batch evaluations, one worker per pool thread
  const StopPause* control = nullptr;
  bool stopped = false; ///< an evaluation was skipped because of a stop: discard the generation
  PerIndex<double> bestSoFar{};
  bool haveBestSoFar = false;
  std::vector<std::pair<pagmo::vector_double, DesignEvaluation>> generationLog;
  std::unordered_map<std::uint64_t, DesignEvaluation> evaluated; ///< by hashOf(x, 0)
  std::mutex mutex;

  /// Evaluates x with a solver seeded from x alone, so the result does not depend on which
  /// thread or worker evaluates it.
  DesignEvaluation evaluate(const double* x, std::size_t size, IkSolver& ik, IndexData& d) const {
    const Eigen::Map<const Eigen::VectorXd> v(x, static_cast<Eigen::Index>(size));
    const Robot robot = space.robotAt(v);
    if (!validate(robot).empty()) return invalidDesignEvaluation();
    ik.reseed(hashOf(pagmo::vector_double(x, x + size), options.evonorm.seed));
    DesignEvaluation e = evaluateDesign(robot, task, ik, d, L);
    if (options.gci.use) e.gci = designGci(robot, task, options.gci.samples, L);
    if (options.path.use && std::isfinite(e.qep))
      applyPath(evaluatePath(robot, task, pathOptions(options, L, space.hasDriveChoices())), e);
    return e;
  }
  /// The scalar fitness the options choose (CMA-ES): Eq. 3.3.2 with the best-so-far values,
  /// or the weighted one.
  double scalarFitness(const DesignEvaluation& e) const {
    return options.fitness == FitnessForm::Weighted
               ? weightedFitness(e, task, options)
               : thesisFitness(e, haveBestSoFar ? &bestSoFar : nullptr, options);
  }
  DesignEvaluation evaluate(const pagmo::vector_double& x) {
    return evaluate(x.data(), x.size(), workers.front().solver, workers.front().data);
  }
};

struct DesignProblem {
  std::shared_ptr<Shared> s;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    std::lock_guard<std::mutex> lock(s->mutex);
    if (s->control && !s->control->waitWhilePaused()) {
      s->stopped = true;
      return record(x, invalidDesignEvaluation());
    }
    return record(x, s->evaluate(x));
  }

  /// A generation at once, on all workers (pagmo's member_bfe calls this). The evaluations are
  /// recorded in the order of the batch, so the run does not depend on the thread count.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    std::lock_guard<std::mutex> lock(s->mutex);
    const std::size_t dim = static_cast<std::size_t>(s->space.size());
    const std::size_t n = dim ? dvs.size() / dim : 0;
    std::vector<DesignEvaluation> evals(n, invalidDesignEvaluation());
    const std::function<void(int, int)> evaluate = [&](int t, int i) {
      Shared::Worker& w = s->workers[static_cast<std::size_t>(t)];
      evals[static_cast<std::size_t>(i)] =
          s->evaluate(dvs.data() + static_cast<std::size_t>(i) * dim, dim, w.solver, w.data);
    };
    if (!s->pool->run(static_cast<int>(n), evaluate, s->control)) s->stopped = true;
    pagmo::vector_double out;
    for (std::size_t i = 0; i < n; ++i) {
      const pagmo::vector_double f =
          record(pagmo::vector_double(dvs.begin() + static_cast<std::ptrdiff_t>(i * dim),
                                      dvs.begin() + static_cast<std::ptrdiff_t>((i + 1) * dim)),
                 evals[i]);
      out.insert(out.end(), f.begin(), f.end());
    }
    return out;
  }
  bool has_batch_fitness() const { return true; }

  /// Logs an evaluation (the caller holds the mutex) and returns its fitness vector.
  pagmo::vector_double record(const pagmo::vector_double& x, const DesignEvaluation& e) const {
    s->generationLog.emplace_back(x, e);
    s->evaluated[hashOf(x, 0)] = e;
    if (s->multiObjective) return paretoObjectives(e, s->options);
    const double f = s->scalarFitness(e);
    return {std::isfinite(f) ? f : 1e300};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const Eigen::VectorXd lo = s->space.lower(), hi = s->space.upper();
    return {pagmo::vector_double(lo.data(), lo.data() + lo.size()),
            pagmo::vector_double(hi.data(), hi.data() + hi.size())};
  }
  pagmo::vector_double::size_type get_nobj() const {
    if (!s->multiObjective) return 1;
    return paretoObjectives(DesignEvaluation{}, s->options).size(); // the one rule of the count
  }
  /// The choices of a structure-free space are the last entries, as pagmo's integer part.
  pagmo::vector_double::size_type get_nix() const {
    return static_cast<pagmo::vector_double::size_type>(s->space.discreteSize());
  }
  std::string get_name() const { return "Manipulator Studio design"; }
};

template <typename Algorithm>
DesignResult run(const DesignSpace& space, const Task& task, const DesignOptions& o,
                 bool multiObjective, int population, Algorithm algorithm,
                 const std::function<void(const GenerationReport&)>& onGeneration,
                 RunControl* control) {
  requireRunnable(space, task);
  auto shared = std::make_shared<Shared>();
  shared->space = space.forTask(task); // structures the task cannot tell apart merge
  shared->task = task;
  shared->options = o;
  shared->L = o.characteristicLength > 0 ? o.characteristicLength : 1.0;
  shared->multiObjective = multiObjective;
  shared->bestSoFar.fill(kNaN); // none yet: anything beats NaN
  shared->pool = std::make_unique<WorkerPool>(o.threads);
  shared->control = control;
  for (int t = 0; t < shared->pool->size(); ++t)
    shared->workers.push_back({IkSolver(o.ik), IndexData{}});
  pagmo::problem prob{DesignProblem{shared}};
  // The initial population (and NSGA-II's offspring) are evaluated as batches on all threads.
  pagmo::population pop{prob, pagmo::bfe{pagmo::member_bfe{}},
                        static_cast<pagmo::population::size_type>(population),
                        static_cast<unsigned>(o.evonorm.seed)};
  if (o.seedWithTemplate) {
    const Eigen::VectorXd x = space.vectorOf(space.robot);
    pop.set_x(0, pagmo::vector_double(x.data(), x.data() + x.size()));
  }
  const auto start = std::chrono::steady_clock::now();
  DesignResult result;
  result.bestFitness = kInf;
  auto logToResult = [&](int g) {
    GenerationReport r;
    r.generation = g;
    r.generations = o.evonorm.generations;
    std::lock_guard<std::mutex> lock(shared->mutex);
    std::vector<double> values;
    values.reserve(shared->generationLog.size());
    for (const auto& [x, e] : shared->generationLog) {
      const double f =
          multiObjective
              ? e.qep
              : shared->scalarFitness(e);
      values.push_back(f);
      if (space.hasChoices()) {
        const Eigen::Map<const Eigen::VectorXd> v(x.data(), static_cast<Eigen::Index>(x.size()));
        // Structures rank by a scalar: NSGA-II's by the weighted fitness of its terms.
        recordStructure(result.structures, shared->space, v,
                        multiObjective ? weightedFitness(e, task, o) : f, e);
      }
      if (f < result.bestFitness) {
        result.bestFitness = f;
        result.bestDesign =
            Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
        result.best = e;
      }
    }
    const FitnessStatistics stats = fitnessStatistics(values);
    for (const auto& entry : shared->generationLog)
      updateBestSoFar(shared->bestSoFar, entry.second, shared->options);
    shared->haveBestSoFar = true;
    r.evaluations = static_cast<long>(pop.get_problem().get_fevals());
    shared->generationLog.clear();
    r.bestFitness = result.bestFitness;
    r.best = result.best;
    r.bestDesign = result.bestDesign;
    r.meanFitness = stats.mean;
    r.spread = stats.spread;
    r.structures = result.structures;
    if (multiObjective) {
      const auto fronts = std::get<0>(pagmo::fast_non_dominated_sorting(pop.get_f()));
      for (auto i : fronts.front()) {
        ParetoPoint p;
        const auto& x = pop.get_x()[i];
        p.design = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
        p.objectives = pop.get_f()[i];
        const auto found = shared->evaluated.find(hashOf(x, 0));
        p.evaluation = found != shared->evaluated.end() ? found->second : shared->evaluate(x);
        r.pareto.push_back(std::move(p));
      }
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  // Stops are seen between generations (after a pause) and inside them (an evaluation skipped:
  // shared->stopped, set on this thread); a generation cut short is not reported.
  auto stopping = [&] { return shared->stopped || (control && !control->waitWhilePaused()); };
  if (!shared->stopped) {
    appendToHistory(result.history, logToResult(0)); // the initial population is generation 0
    if (onGeneration) onGeneration(result.history.back());
  }
  for (int g = 1; g < o.evonorm.generations && !stopping(); ++g) {
    pop = algorithm.evolve(pop);
    if (shared->stopped) break;
    appendToHistory(result.history, logToResult(g));
    if (onGeneration) onGeneration(result.history.back());
  }
  result.stopped = generationsRun(result.history) < o.evonorm.generations;
  if (result.history.empty()) return result;
  result.pareto = result.history.back().pareto;
  if (result.bestDesign.size() == space.size()) result.bestRobot = space.robotAt(result.bestDesign);
  return result;
}

} // namespace

DesignResult optimizeDesignNsga2(const DesignSpace& space, const Task& task, const DesignOptions& o,
                                 const std::function<void(const GenerationReport&)>& onGeneration,
                                 RunControl* control) {
  const int population = std::max(8, (o.evonorm.population + 3) / 4 * 4);
  pagmo::nsga2 nsga2(1u, 0.95, 10.0, 0.01, 50.0, static_cast<unsigned>(o.evonorm.seed));
  nsga2.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
  return run(space, task, o, true, population, nsga2, onGeneration, control);
}

DesignResult optimizeDesignCmaes(const DesignSpace& space, const Task& task, const DesignOptions& o,
                                 const std::function<void(const GenerationReport&)>& onGeneration,
                                 RunControl* control) {
  return run(space, task, o, false, std::max(5, o.evonorm.population),
             pagmo::cmaes(1u, -1, -1, -1, -1, 0.5, 1e-6, 1e-6, true, true,
                          static_cast<unsigned>(o.evonorm.seed)),
             onGeneration, control);
}

} // namespace ms
