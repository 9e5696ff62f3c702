// The design optimiser on the thesis' 6-DOF plate case (robot C, five waypoints): the time of one
// design's evaluation and the share of it spent in IK; EvoNorm on 1 and 2 threads, on an idle
// machine and with one core about half busy (a spinning thread: 1 ms on, 1 ms off); EvoNorm,
// CMA-ES and NSGA-II on the same budget (100 individuals x 500 generations), with the quality
// each reaches. Prints a summary table at the end.
// Not part of pass/fail: run `build/release/tests/benchmarks/ms_design_benchmarks`.

#include "io/project_file.hpp"
#include "model/validation.hpp"
#include "design/design_optimizer.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace {

using namespace ms;

struct Case {
  Project project;
  DesignSpace space;
  std::vector<Robot> designs; // random designs in the bounds, cycled
  double L = 1.0;
};

const Case& plateCase() {
  static const Case c = [] {
    Case k;
    k.project = loadProject(std::string(MS_RESOURCE_DIR) + "/examples/thesis-plate.json");
    k.space = DesignSpace::thesisDefault(k.project.robot("angular-6dof"));
    std::mt19937_64 rng(1);
    const Eigen::VectorXd lo = k.space.lower(), hi = k.space.upper();
    while (k.designs.size() < 64) {
      Eigen::VectorXd x(lo.size());
      for (Eigen::Index i = 0; i < x.size(); ++i)
        x(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
      Robot r = k.space.robotAt(x);
      if (validate(r).empty()) k.designs.push_back(std::move(r));
    }
    return k;
  }();
  return c;
}

std::map<std::string, double> g_seconds;      // per benchmark: seconds per iteration
std::map<std::string, DesignResult> g_result; // per optimiser run

/// One design evaluated as the optimiser does (IK at every waypoint, then the indices).
void BM_EvaluateDesign(benchmark::State& st) {
  const Case& c = plateCase();
  IkSolver solver(DesignOptions{}.ik);
  IndexData data;
  std::size_t i = 0;
  for (auto _ : st) {
    solver.reseed(i);
    benchmark::DoNotOptimize(
        evaluateDesign(c.designs[i % c.designs.size()], c.project.task, solver, data, c.L));
    ++i;
  }
}

/// The IK part of BM_EvaluateDesign alone: the same solves with the same warm starts.
void BM_IkOfADesign(benchmark::State& st) {
  const Case& c = plateCase();
  IkSolver solver(DesignOptions{}.ik);
  std::size_t i = 0;
  for (auto _ : st) {
    solver.reseed(i);
    const Robot& robot = c.designs[i % c.designs.size()];
    JointVector previous;
    bool havePrevious = false;
    for (const Waypoint& w : c.project.task.waypoints) {
      const IkResult& r = havePrevious
                              ? solver.solve(robot, w, std::span<const JointVector>(&previous, 1))
                              : solver.solve(robot, w, {});
      if (r.best.q.size() == robot.dof()) {
        previous = r.best.q;
        havePrevious = true;
      }
      benchmark::DoNotOptimize(r.status);
    }
    ++i;
  }
}

DesignOptions budget(int threads) {
  DesignOptions o;
  o.evonorm.population = 100;
  o.evonorm.generations = 500;
  o.evonorm.seed = 1;
  o.threads = threads;
  return o;
}

template <typename Run> void runOptimizer(benchmark::State& st, const std::string& name, Run run) {
  const Case& c = plateCase();
  DesignResult result;
  for (auto _ : st)
    result = run(c.space, c.project.task, budget(static_cast<int>(st.range(0))));
  const long evaluations = result.history.empty() ? 0 : result.history.back().evaluations;
  st.counters["evaluations/s"] =
      benchmark::Counter(static_cast<double>(evaluations) * static_cast<double>(st.iterations()),
                         benchmark::Counter::kIsRate);
  st.counters["best QEP"] = result.best.qep;
  g_result[name + "/" + std::to_string(st.range(0))] = std::move(result);
}

void BM_EvoNorm(benchmark::State& st) {
  runOptimizer(st, "EvoNorm", [](const DesignSpace& s, const Task& t, const DesignOptions& o) {
    return optimizeDesign(s, t, o);
  });
}
/// Keeps one core about half busy while it lives, as another program on the desktop would.
class HalfBusyCore {
public:
  HalfBusyCore()
      : m_thread([this] {
          using clock = std::chrono::steady_clock;
          while (!m_stop.load(std::memory_order_relaxed)) {
            const auto until = clock::now() + std::chrono::milliseconds(1);
            while (clock::now() < until) {
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
          }
        }) {}
  ~HalfBusyCore() {
    m_stop = true;
    m_thread.join();
  }

private:
  std::atomic<bool> m_stop{false};
  std::thread m_thread;
};

void BM_EvoNormBusy(benchmark::State& st) {
  const HalfBusyCore busy;
  runOptimizer(st, "EvoNorm (a core half busy)",
               [](const DesignSpace& s, const Task& t, const DesignOptions& o) {
                 return optimizeDesign(s, t, o);
               });
}
void BM_Cmaes(benchmark::State& st) {
  runOptimizer(st, "CMA-ES", [](const DesignSpace& s, const Task& t, const DesignOptions& o) {
    return optimizeDesignCmaes(s, t, o);
  });
}
void BM_Nsga2(benchmark::State& st) {
  runOptimizer(st, "NSGA-II", [](const DesignSpace& s, const Task& t, const DesignOptions& o) {
    return optimizeDesignNsga2(s, t, o);
  });
}

BENCHMARK(BM_EvaluateDesign)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IkOfADesign)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvoNorm)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EvoNormBusy)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Cmaes)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Nsga2)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Collects the seconds per iteration of each benchmark for the summary.
class Collector : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      g_seconds[r.benchmark_name()] =
          r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
    ConsoleReporter::ReportRuns(runs);
  }
};

/// The quality of a design, free of a run's history: the weighted fitness over all six indices
/// (reachability as a constraint, then log-scaled indices; lower is better).
double score(const DesignEvaluation& e) {
  return weightedFitness(e, plateCase().project.task, DesignOptions{});
}

void printSummary() {
  const auto sec = [](const std::string& name) {
    const auto found = g_seconds.find(name);
    return found == g_seconds.end() ? 0.0 : found->second;
  };
  const double evaluate = sec("BM_EvaluateDesign"), ik = sec("BM_IkOfADesign");
  std::printf("\nOne design (5 waypoints): %.1f us, of which IK %.1f us (%.0f %%)\n",
              evaluate * 1e6, ik * 1e6, evaluate > 0 ? 100.0 * ik / evaluate : 0.0);
  const double e1 = sec("BM_EvoNorm/1/iterations:1/real_time"),
               e2 = sec("BM_EvoNorm/2/iterations:1/real_time");
  if (e1 > 0 && e2 > 0)
    std::printf("EvoNorm 100 x 500: %.2f s on 1 thread, %.2f s on 2 (%.2fx); evaluation alone "
                "would take %.2f s on 1 thread\n",
                e1, e2, e1 / e2, evaluate * 50000);
  const double b1 = sec("BM_EvoNormBusy/1/iterations:1/real_time"),
               b2 = sec("BM_EvoNormBusy/2/iterations:1/real_time");
  if (b1 > 0 && b2 > 0)
    std::printf("the same with one core about half busy: %.2f s on 1 thread, %.2f s on 2 "
                "(%.2fx)\n",
                b1, b2, b1 / b2);
  std::printf("\n| algorithm | threads | wall time | best QEP | reached | CN | KM | "
              "score (weighted, all indices) |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [name, r] : g_result) {
    const std::string algorithm = name.substr(0, name.find('/'));
    const std::string threads = name.substr(name.find('/') + 1);
    const std::string bench = algorithm == "EvoNorm"   ? "BM_EvoNorm"
                              : algorithm == "CMA-ES"  ? "BM_Cmaes"
                              : algorithm == "NSGA-II" ? "BM_Nsga2"
                                                       : "BM_EvoNormBusy";
    const double s = sec(bench + "/" + threads + "/iterations:1/real_time");
    // NSGA-II has no single best: its front's member of least QEP, and its best score.
    DesignEvaluation best = r.best;
    double bestScore = score(best);
    for (const ParetoPoint& p : r.pareto) {
      if (p.evaluation.qep < best.qep) best = p.evaluation;
      bestScore = std::min(bestScore, score(p.evaluation));
    }
    std::printf("| %s | %s | %.2f s | %.2g | %d | %.3g | %.3g | %.3g%s |\n", algorithm.c_str(),
                threads.c_str(), s, best.qep, best.reached, best.indices[0], best.indices[1],
                bestScore, r.pareto.empty() ? "" : " (best on the front)");
  }
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Collector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  printSummary();
  return 0;
}
