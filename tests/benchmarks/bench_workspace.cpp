// Workspace sampling (workspace/workspace.hpp) on the Puma 560, position rows: samples per
// second on 1 and 2 threads, against a naive loop of the existing calls per sample (forward
// kinematics, geometric Jacobian, a Jacobi SVD of its position rows for 1/CN) on one thread, in
// the same run. Not part of pass/fail: run `build/release/tests/benchmarks/ms_workspace_benchmarks`.

#include "io/project_file.hpp"
#include "kinematics/jacobian.hpp"
#include "workspace/workspace.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/SVD>

#include <cstdio>
#include <map>
#include <random>
#include <string>

namespace {

using namespace ms;

const Robot& puma() {
  static const Robot r =
      loadProject(std::string(MS_RESOURCE_DIR) + "/robots/puma560.json").robots.at(0);
  return r;
}

constexpr long kSamples = 400000;
std::map<std::string, double> g_rate; // samples per second per benchmark

void BM_Workspace(benchmark::State& st) {
  WorkspaceOptions o;
  o.samples = kSamples;
  o.threads = static_cast<int>(st.range(0));
  for (auto _ : st)
    benchmark::DoNotOptimize(analyzeWorkspace(puma(), o).gciJoint.value);
  st.counters["samples/s"] = benchmark::Counter(static_cast<double>(kSamples),
                                                benchmark::Counter::kIsIterationInvariantRate);
}

/// The reachable workspace alone (forward kinematics per sample).
void BM_WorkspaceVolumeOnly(benchmark::State& st) {
  WorkspaceOptions o;
  o.samples = kSamples;
  o.threads = static_cast<int>(st.range(0));
  o.indices = false;
  for (auto _ : st)
    benchmark::DoNotOptimize(analyzeWorkspace(puma(), o).volume);
  st.counters["samples/s"] = benchmark::Counter(static_cast<double>(kSamples),
                                                benchmark::Counter::kIsIterationInvariantRate);
}

/// The same number of samples through the plain calls: FK, J, an SVD of the position rows.
void BM_NaiveLoop(benchmark::State& st) {
  const Robot& r = puma();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  KinematicsData kin;
  Jacobian J;
  for (auto _ : st) {
    double sum = 0.0;
    for (long k = 0; k < kSamples; ++k) {
      Eigen::VectorXd q(r.dof());
      for (int i = 0; i < r.dof(); ++i)
        q(i) = angle(rng);
      geometricJacobian(r, q, kin, J);
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J.topRows<3>());
      const auto& s = svd.singularValues();
      sum += s(2) / s(0);
    }
    benchmark::DoNotOptimize(sum);
  }
  st.counters["samples/s"] = benchmark::Counter(static_cast<double>(kSamples),
                                                benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_Workspace)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WorkspaceVolumeOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NaiveLoop)->Unit(benchmark::kMillisecond)->UseRealTime();

class Collector : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      g_rate[r.benchmark_name()] =
          static_cast<double>(kSamples) * benchmark::GetTimeUnitMultiplier(r.time_unit) /
          r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Collector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const double one = g_rate["BM_Workspace/1/real_time"], two = g_rate["BM_Workspace/2/real_time"],
               naive = g_rate["BM_NaiveLoop/real_time"];
  std::printf("\nPuma 560, position rows, %ld samples: workspace analysis %.0f samples/s on 1 "
              "thread, %.0f on 2 (%.2fx); the naive loop (FK, J, SVD for 1/CN only) %.0f "
              "samples/s on 1 thread: the analysis on 1 thread is %.2fx its rate with all six "
              "indices, the volume and the percentiles\n",
              kSamples, one, two, one > 0 ? two / one : 0.0, naive, naive > 0 ? one / naive : 0.0);
  const double v1 = g_rate["BM_WorkspaceVolumeOnly/1/real_time"],
               v2 = g_rate["BM_WorkspaceVolumeOnly/2/real_time"];
  std::printf("reachable workspace alone (FK per sample): %.0f samples/s on 1 thread, %.0f on 2 "
              "(%.2fx); %.1fx the naive loop's rate on 2 threads\n",
              v1, v2, v1 > 0 ? v2 / v1 : 0.0, naive > 0 ? v2 / naive : 0.0);
  return 0;
}
