#include "design/design_optimizer.hpp"

#include "model/validation.hpp"

#include <barrier>
#include <chrono>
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

DesignEvaluation evaluateDesign(const Robot& robot, const Task& task, IkSolver& solver,
                                IndexData& data, double L) {
  DesignEvaluation e;
  std::array<double, 6> sum{};
  std::array<int, 6> count{};
  JointVector previous;
  bool havePrevious = false;
  for (const Waypoint& w : task.waypoints) {
    const IkResult& r = havePrevious
                            ? solver.solve(robot, w, std::span<const JointVector>(&previous, 1))
                            : solver.solve(robot, w, {});
    const PoseError pe = poseError(r.reached, w);
    e.qep += pe.weightedSquared;
    if (r.best.q.size() == robot.dof()) {
      previous = r.best.q;
      havePrevious = true;
    }
    if (r.status != IkStatus::Converged) continue;
    ++e.reached;
    const IndexValues v = evaluateIndices(robot, data, r.best.q, {w.constrained, L});
    for (std::size_t k = 0; k < 6; ++k) {
      const double x = v.value(kAllIndices[k]);
      if (std::isnan(x)) continue;
      sum[k] += x;
      ++count[k];
    }
  }
  for (std::size_t k = 0; k < 6; ++k)
    e.indices[k] = count[k] ? sum[k] / count[k] : kNaN;
  return e;
}

bool betterOn(Better better, double a, double b) {
  if (std::isnan(a)) return false;
  if (std::isnan(b)) return true;
  return better == Better::Lower ? a < b : a > b;
}

bool betterOn(Index index, double a, double b) {
  return betterOn(indexDirection(index), a, b);
}

void updateBestSoFar(std::array<double, 6>& bestSoFar, const DesignEvaluation& e,
                     const DesignOptions& o) {
  for (std::size_t k = 0; k < 6; ++k)
    if (betterOn(o.directions[k], e.indices[k], bestSoFar[k])) bestSoFar[k] = e.indices[k];
}

double indexScore(Better better, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return 50.0;
  return better == Better::Lower ? std::log(v) : -std::log(v);
}

void requireRunnable(const DesignSpace& space, const Task& task) {
  const std::vector<std::string> problems = space.problems();
  if (!problems.empty()) throw std::invalid_argument("design space: " + problems.front());
  requireValid(task);
  if (task.waypoints.empty()) throw std::invalid_argument("the task has no waypoints");
}

double metDisc(double penalty, Better better, double bestSoFar, double current) {
  return betterOn(better, current, bestSoFar) ? 0.0 : penalty;
}

double metDisc(double penalty, Index index, double bestSoFar, double current) {
  return metDisc(penalty, indexDirection(index), bestSoFar, current);
}

double thesisFitness(const DesignEvaluation& e, const std::array<double, 6>* bestSoFar,
                     const DesignOptions& o) {
  double fe = e.qep;
  if (!bestSoFar) return fe;
  for (std::size_t k = 0; k < 6; ++k)
    if (o.useIndex[k])
      fe += o.weights[k] * metDisc(e.qep / 6.0, o.directions[k], (*bestSoFar)[k], e.indices[k]);
  return fe;
}

double weightedFitness(const DesignEvaluation& e, const Task& task, const DesignOptions& o) {
  double tol2 = 0.0;
  for (const Waypoint& w : task.waypoints)
    tol2 += 2.0 * w.tolerance * w.tolerance; // position + weighted orientation
  if (e.qep > tol2) return 1e6 + e.qep;
  double score = 0.0;
  for (std::size_t k = 0; k < 6; ++k) {
    if (!o.useIndex[k]) continue;
    score += o.weights[k] * indexScore(o.directions[k], e.indices[k]);
  }
  return score;
}

DesignResult optimizeDesign(const DesignSpace& space, const Task& task, const DesignOptions& o,
                            const std::function<void(const GenerationReport&)>& onGeneration,
                            RunControl* control, const DesignCheckpoint* resume) {
  requireRunnable(space, task);
  const double L = o.characteristicLength > 0.0 ? o.characteristicLength : 1.0;
  const int threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());

  std::vector<Eigen::VectorXd> seeds;
  if (o.seedWithTemplate) seeds.push_back(space.vectorOf(space.robot));
  EvoNorm evo = resume ? EvoNorm(space.lower(), space.upper(), o.evonorm, resume->evonorm)
                       : EvoNorm(space.lower(), space.upper(), o.evonorm, seeds);

  const auto start = std::chrono::steady_clock::now();
  const int n = o.evonorm.population;
  std::vector<DesignEvaluation> evals(static_cast<std::size_t>(n));
  std::vector<double> fitness(static_cast<std::size_t>(n));
  std::array<double, 6> bestSoFar; // NaN: none yet (NaN is never better, anything beats it)
  bestSoFar.fill(kNaN);
  bool haveBestSoFar = false;
  DesignResult result;
  result.bestFitness = kInf;
  long evaluations = 0;
  std::atomic<bool> aborted{false};
  if (resume) {
    bestSoFar = resume->bestSoFar;
    haveBestSoFar = resume->haveBestSoFar;
    result.history = resume->history;
    result.bestDesign = resume->bestDesign;
    result.bestFitness = resume->bestFitness;
    result.best = resume->best;
    evaluations = resume->evaluations;
  }

  struct Worker {
    IkSolver solver;
    IndexData data;
  };
  std::vector<Worker> workers(static_cast<std::size_t>(threads),
                              Worker{IkSolver(o.ik), IndexData{}});

  // The generation being evaluated; individuals are taken in turn from `next`.
  const std::vector<Eigen::VectorXd>* population = nullptr;
  int g = 0;
  std::atomic<int> next{0};
  auto work = [&](Worker& w) {
    const std::vector<Eigen::VectorXd>& pop = *population;
    for (int i = next++; i < n; i = next++) {
      while (control && control->pause.load() && !control->stop.load())
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (control && control->stop.load()) {
        aborted = true;
        return;
      }
      w.solver.reseed(
          mix(o.evonorm.seed, static_cast<std::uint64_t>(g), static_cast<std::uint64_t>(i)));
      const Robot robot = space.robotAt(pop[i]);
      evals[i] = validate(robot).empty()
                     ? evaluateDesign(robot, task, w.solver, w.data, L)
                     : DesignEvaluation{kInf, 0, {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN}};
    }
  };
  // threads - 1 helpers live for the whole run (starting threads for every generation cost
  // about 5 % of a 100 x 500 run) and meet the calling thread, which works too, at two
  // barriers per generation.
  std::barrier begin(threads), finish(threads);
  bool quit = false;
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t)
    helpers.emplace_back([&, t] {
      for (;;) {
        begin.arrive_and_wait();
        if (quit) return;
        work(workers[static_cast<std::size_t>(t)]);
        finish.arrive_and_wait();
      }
    });
  struct Helpers { // ends the helpers on every way out of this function
    std::barrier<>& begin;
    bool& quit;
    std::vector<std::thread>& threads;
    ~Helpers() {
      if (threads.empty()) return;
      quit = true;
      begin.arrive_and_wait();
      for (std::thread& t : threads)
        t.join();
    }
  } helpersGuard{begin, quit, helpers};

  while (!evo.done()) {
    population = &evo.population();
    g = evo.generation();
    next = 0;
    begin.arrive_and_wait();
    work(workers[0]);
    finish.arrive_and_wait();
    if (aborted) {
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
    int top = 0;
    double sum = 0.0, sumSq = 0.0;
    int finite = 0;
    for (int i = 0; i < n; ++i) {
      if (fitness[i] < fitness[top]) top = i;
      if (std::isfinite(fitness[i])) {
        sum += fitness[i];
        sumSq += fitness[i] * fitness[i];
        ++finite;
      }
    }
    if (fitness[top] < result.bestFitness || result.bestDesign.size() == 0) {
      result.bestFitness = fitness[top];
      result.bestDesign = (*population)[static_cast<std::size_t>(top)];
      result.best = evals[top];
    }
    for (const DesignEvaluation& e : evals)
      updateBestSoFar(bestSoFar, e, o);
    haveBestSoFar = true;
    evo.tell(fitness);

    GenerationReport report;
    report.generation = g;
    report.generations = o.evonorm.generations;
    report.bestFitness = result.bestFitness;
    report.best = result.best;
    report.bestDesign = result.bestDesign;
    report.meanFitness = finite ? sum / finite : kNaN;
    report.spread =
        finite ? std::sqrt(std::max(0.0, sumSq / finite - report.meanFitness * report.meanFitness))
               : kNaN;
    report.evaluations = evaluations;
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.history.push_back(report);
    if (control && control->keepCheckpoint) {
      DesignCheckpoint c{evo.state(),       bestSoFar,          haveBestSoFar, result.history,
                         result.bestDesign, result.bestFitness, result.best,   evaluations};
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
                       result.bestDesign, result.bestFitness, result.best,   evaluations};
  if (result.bestDesign.size() == space.size()) result.bestRobot = space.robotAt(result.bestDesign);
  return result;
}

} // namespace ms
