#include "design/design_optimizer.hpp"

#include "ik/closed_form_ik.hpp"
#include "model/validation.hpp"
#include "search/statistics.hpp"
#include "search/worker_pool.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace ms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::uint64_t mix(std::uint64_t seed, std::uint64_t g, std::uint64_t i) {
  // splitmix64 over the three numbers: independent, reproducible streams per individual.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (g * 1000003ull + i + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

} // namespace

void appendToHistory(std::vector<GenerationReport>& history, GenerationReport report) {
  if (!history.empty()) {
    history.back().pareto.clear();
    history.back().pareto.shrink_to_fit();
    history.back().structures.clear();
    history.back().structures.shrink_to_fit();
  }
  appendThinned(history, std::move(report));
}

void recordStructure(std::vector<StructureBest>& structures, const DesignSpace& space,
                     const Eigen::VectorXd& x, double fitness, const DesignEvaluation& e) {
  const std::string key = space.structureKey(x);
  if (std::isnan(fitness)) fitness = kInf;
  auto found = std::find_if(structures.begin(), structures.end(),
                            [&](const StructureBest& s) { return s.key == key; });
  long evaluations = 1;
  if (found != structures.end()) {
    ++found->evaluations;
    if (!(fitness < found->fitness)) return;
    evaluations = found->evaluations;
    structures.erase(found);
  } else if (structures.size() >= kMaxStructuresKept && !(fitness < structures.back().fitness)) {
    return;
  }
  StructureBest b;
  b.key = key;
  b.design = space.canonical(x);
  const Robot robot = space.robotAt(b.design);
  b.family = detectIkFamily(robot).description();
  b.joints = robot.dof();
  b.evaluations = evaluations;
  b.fitness = fitness;
  b.evaluation = e;
  const auto at = std::upper_bound(
      structures.begin(), structures.end(), fitness,
      [](double f, const StructureBest& s) { return f < s.fitness; });
  structures.insert(at, std::move(b));
  if (structures.size() > kMaxStructuresKept) structures.pop_back();
}

void requireRunnable(const DesignSpace& space, const Task& task) {
  const std::vector<Problem> problems = space.problems();
  if (!problems.empty()) throw std::invalid_argument("design space: " + problems.front().toString());
  requireValid(task);
  if (task.waypoints.empty()) throw std::invalid_argument("the task has no waypoints");
}

DesignResult optimizeDesign(const DesignSpace& given, const Task& task, const DesignOptions& o,
                            const std::function<void(const GenerationReport&)>& onGeneration,
                            RunControl* control, const DesignCheckpoint* resume) {
  requireRunnable(given, task);
  const DesignSpace space = given.forTask(task); // structures the task cannot tell apart merge
  const double L = o.characteristicLength > 0.0 ? o.characteristicLength : 1.0;

  std::vector<Eigen::VectorXd> seeds;
  if (o.seedWithTemplate) seeds.push_back(space.vectorOf(space.robot));
  EvoNormOptions eo = o.evonorm;
  eo.discrete = space.discreteSize();
  if (space.hasChoices()) eo.maxGroupShare = o.structureShare;
  EvoNorm evo = resume ? EvoNorm(space.lower(), space.upper(), eo, resume->evonorm)
                       : EvoNorm(space.lower(), space.upper(), eo, seeds);

  const auto start = std::chrono::steady_clock::now();
  const int n = o.evonorm.population;
  std::vector<DesignEvaluation> evals(static_cast<std::size_t>(n));
  std::vector<double> fitness(static_cast<std::size_t>(n));
  PerIndex<double> bestSoFar; // NaN: none yet (NaN is never better, anything beats it)
  bestSoFar.fill(kNaN);
  bool haveBestSoFar = false;
  DesignResult result;
  result.bestFitness = kInf;
  long evaluations = 0;
  if (resume) {
    bestSoFar = resume->bestSoFar;
    haveBestSoFar = resume->haveBestSoFar;
    result.history = resume->history;
    result.bestDesign = resume->bestDesign;
    result.bestFitness = resume->bestFitness;
    result.best = resume->best;
    evaluations = resume->evaluations;
    result.structures = resume->structures;
  }
  std::vector<std::uint64_t> groups;
  std::vector<std::vector<char>> masks;

  struct Worker {
    IkSolver solver;
    IndexData data;
  };
  WorkerPool pool(o.threads);
  std::vector<Worker> workers(static_cast<std::size_t>(pool.size()),
                              Worker{IkSolver(o.ik), IndexData{}});

  // The generation being evaluated.
  const std::vector<Eigen::VectorXd>* population = nullptr;
  int g = 0;
  const std::function<void(int, int)> evaluate = [&](int t, int i) {
    Worker& w = workers[static_cast<std::size_t>(t)];
    w.solver.reseed(
        mix(o.evonorm.seed, static_cast<std::uint64_t>(g), static_cast<std::uint64_t>(i)));
    const Robot robot = space.robotAt((*population)[static_cast<std::size_t>(i)]);
    DesignEvaluation& e = evals[static_cast<std::size_t>(i)];
    e = validate(robot).empty() ? evaluateDesign(robot, task, w.solver, w.data, L)
                                : invalidDesignEvaluation();
    if (o.gci.use && std::isfinite(e.qep)) e.gci = designGci(robot, task, o.gci.samples, L);
    if (o.path.use && std::isfinite(e.qep))
      applyPath(evaluatePath(robot, task, pathOptions(o, L, space.hasDriveChoices())), e);
  };

  while (!evo.done()) {
    population = &evo.population();
    g = evo.generation();
    if (!pool.run(n, evaluate, control)) {
      result.stopped = true;
      break;
    }
    evaluations += n;
    for (int i = 0; i < n; ++i)
      fitness[i] = o.fitness == FitnessForm::Thesis
                       ? thesisFitness(evals[i], haveBestSoFar ? &bestSoFar : nullptr, o)
                       : weightedFitness(evals[i], task, o);
    // Best of this generation and of the run; then the best-so-far index values (after the
    // generation, so the evaluation order cannot matter).
    const FitnessStatistics stats = fitnessStatistics(fitness);
    const int top = stats.best;
    if (fitness[top] < result.bestFitness || result.bestDesign.size() == 0) {
      result.bestFitness = fitness[top];
      result.bestDesign = (*population)[static_cast<std::size_t>(top)];
      result.best = evals[top];
    }
    for (const DesignEvaluation& e : evals)
      updateBestSoFar(bestSoFar, e, o);
    haveBestSoFar = true;
    if (space.hasChoices()) {
      // Equal structures form one group of the selection; genes a structure ignores are left
      // out of the distribution's estimate.
      groups.resize(static_cast<std::size_t>(n));
      masks.resize(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd& x = (*population)[static_cast<std::size_t>(i)];
        groups[i] = std::hash<std::string>{}(space.structureKey(x));
        masks[i] = space.activeMask(x);
        recordStructure(result.structures, space, x, fitness[i], evals[i]);
      }
    }
    evo.tell(fitness, groups, masks);

    GenerationReport report;
    report.generation = g;
    report.generations = o.evonorm.generations;
    report.bestFitness = result.bestFitness;
    report.best = result.best;
    report.bestDesign = result.bestDesign;
    report.meanFitness = stats.mean;
    report.spread = stats.spread;
    report.evaluations = evaluations;
    report.structures = result.structures;
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    appendToHistory(result.history, report);
    if (control && control->keepCheckpoint) {
      DesignCheckpoint c{evo.state(),       bestSoFar,          haveBestSoFar, result.history,
                         result.bestDesign, result.bestFitness, result.best,   evaluations,
                         result.structures};
      std::lock_guard<std::mutex> lock(control->mutex);
      control->latest = std::move(c);
    }
    if (onGeneration) onGeneration(report);
    if (control && control->stop.load()) {
      result.stopped = true;
      break;
    }
  }
  // The state after the last finished generation (an interrupted one is not counted).
  result.checkpoint = {evo.state(),       bestSoFar,          haveBestSoFar, result.history,
                       result.bestDesign, result.bestFitness, result.best,   evaluations,
                       result.structures};
  if (result.bestDesign.size() == space.size()) result.bestRobot = space.robotAt(result.bestDesign);
  return result;
}

} // namespace ms
