// Inverse kinematics against KDL's ChainIkSolverPos_LMA on the same random reachable full-pose
// targets of the Puma 560 and of the UR5 (the Google Benchmark entries use the Puma): success
// rate, median and 95th-percentile time, cold start (a fixed
// initial guess) and warm start (from a nearby solution), for our closed form (every branch),
// our Levenberg-Marquardt and KDL's LMA; then one (candidate, waypoint) evaluation of a design
// run, warm IK plus the six indices, against the same pipeline on KDL (LMA IK, KDL Jacobian
// and mass matrix, Eigen SVD). Not part of pass/fail.

#include "ik/ik_solver.hpp"
#include "indices/indices.hpp"
#include "io/project_file.hpp"
#include "kdl_indices.hpp"
#include "kdl_oracle.hpp"

#include <benchmark/benchmark.h>
#include <kdl/chainiksolverpos_lma.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using namespace ms;
constexpr double kTol = 1e-5;
constexpr int kTargets = 1000;

struct Setup {
  Robot robot;
  KDL::Chain chain;
  std::vector<Waypoint> targets;
  std::vector<JointVector> truth, nearby;
};

const char* const kRobots[] = {"puma560.json", "ur5.json"};
int g_robot = 0; ///< the robot setup() gives

Setup makeSetup(const char* file) {
  Setup x;
  x.robot = loadProject(std::string(MS_RESOURCE_DIR) + "/robots/" + file).robots.at(0);
  x.chain = test::toKdlChain(x.robot);
  std::mt19937_64 rng(5);
  for (int k = 0; k < kTargets; ++k) {
    JointVector q(6), n(6);
    for (int i = 0; i < 6; ++i) {
      const Joint& j = x.robot.joints[i];
      q(i) = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      n(i) = q(i) + std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
    }
    const Eigen::Isometry3d X = toolPose(x.robot, q);
    Waypoint w;
    w.position = X.translation();
    w.rpy = rpyFromRotation(X.linear());
    w.constrained = ComponentMask::fullPose();
    w.tolerance = kTol;
    w.orientationTolerance = kTol;
    x.targets.push_back(w);
    x.truth.push_back(q);
    x.nearby.push_back(n);
  }
  return x;
}

const Setup& setup() {
  static const Setup s[] = {makeSetup(kRobots[0]), makeSetup(kRobots[1])};
  return s[g_robot];
}

struct Stats {
  int success = 0;  ///< reaches the pose
  int inLimits = 0; ///< reaches it with every joint within its limits (revolute modulo 2 pi)
  std::vector<double> ns;
};

/// Runs one solver over every target; success is checked independently with FK.
template <typename Solve> Stats measure(bool warm, Solve&& solve) {
  const Setup& s = setup();
  Stats st;
  for (int k = 0; k < kTargets; ++k) {
    const JointVector start = warm ? s.nearby[k] : JointVector::Zero(6);
    const auto t0 = std::chrono::steady_clock::now();
    const JointVector q = solve(k, start);
    const auto t1 = std::chrono::steady_clock::now();
    st.ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    const bool reached = poseError(toolPose(s.robot, q), s.targets[k]).within(s.targets[k]);
    bool inside = true;
    for (int i = 0; i < 6; ++i) {
      const Joint& j = s.robot.joints[i];
      const double w = std::remainder(q(i), 2.0 * M_PI);
      inside = inside && ((q(i) >= j.lower && q(i) <= j.upper) || (w >= j.lower && w <= j.upper));
    }
    st.success += reached;
    st.inLimits += reached && inside;
  }
  std::sort(st.ns.begin(), st.ns.end());
  return st;
}

JointVector oursSolve(IkSolver& solver, int k, const JointVector& start) {
  const JointVector starts[] = {start};
  return solver.solve(setup().robot, setup().targets[k], starts).best.q;
}

JointVector kdlSolve(KDL::ChainIkSolverPos_LMA& solver, int k, const JointVector& start) {
  const Waypoint& w = setup().targets[k];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotationFromRpy(*w.rpy);
  X.translation() = w.position;
  KDL::JntArray q0(6), q(6);
  q0.data = start;
  solver.CartToJnt(q0, test::toKdl(X), q);
  return q.data;
}

Eigen::Matrix<double, 6, 1> kdlWeights() {
  return Eigen::Matrix<double, 6, 1>::Ones();
}

/// Our numeric solver alone (no closed form), without restarts.
IkOptions numeric() {
  IkOptions o;
  o.restarts = 0;
  o.closedForm = false;
  return o;
}

void BM_ClosedForm(benchmark::State& st) {
  IkSolver solver; // the closed form; all branches found, the nearest the start returned
  int k = 0;
  for (auto _ : st) {
    const int i = k++ % kTargets;
    benchmark::DoNotOptimize(oursSolve(solver, i, setup().nearby[i]).data());
  }
}
void BM_OursCold(benchmark::State& st) {
  IkOptions o = numeric();
  IkSolver solver(o);
  int k = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(oursSolve(solver, k++ % kTargets, JointVector::Zero(6)).data());
}
void BM_KdlCold(benchmark::State& st) {
  KDL::ChainIkSolverPos_LMA solver(setup().chain, kdlWeights(), kTol, 500);
  int k = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(kdlSolve(solver, k++ % kTargets, JointVector::Zero(6)).data());
}
void BM_OursWarm(benchmark::State& st) {
  IkOptions o = numeric();
  IkSolver solver(o);
  int k = 0;
  for (auto _ : st) {
    const int i = k++ % kTargets;
    benchmark::DoNotOptimize(oursSolve(solver, i, setup().nearby[i]).data());
  }
}
void BM_KdlWarm(benchmark::State& st) {
  KDL::ChainIkSolverPos_LMA solver(setup().chain, kdlWeights(), kTol, 500);
  int k = 0;
  for (auto _ : st) {
    const int i = k++ % kTargets;
    benchmark::DoNotOptimize(kdlSolve(solver, i, setup().nearby[i]).data());
  }
}
/// One (candidate, waypoint) evaluation: warm IK, then the six indices on the full pose rows.
double oursEvaluate(IkSolver& solver, IndexData& data, int k) {
  const JointVector q = oursSolve(solver, k, setup().nearby[k]);
  return evaluateIndices(setup().robot, data, q, {ComponentMask::fullPose(), 0.5}).cn;
}
void oursEvaluation(benchmark::State& st, const IkOptions& options) {
  IkSolver solver(options);
  IndexData data;
  int k = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(oursEvaluate(solver, data, k++ % kTargets));
}
void BM_EvaluationClosedForm(benchmark::State& st) {
  oursEvaluation(st, IkOptions{});
}
void BM_EvaluationNumeric(benchmark::State& st) {
  oursEvaluation(st, numeric());
}
void BM_EvaluationKdl(benchmark::State& st);
BENCHMARK(BM_ClosedForm);
BENCHMARK(BM_OursCold);
BENCHMARK(BM_KdlCold);
BENCHMARK(BM_OursWarm);
BENCHMARK(BM_KdlWarm);
BENCHMARK(BM_EvaluationClosedForm);
BENCHMARK(BM_EvaluationNumeric);
BENCHMARK(BM_EvaluationKdl);

void BM_EvaluationKdl(benchmark::State& st) {
  KDL::ChainIkSolverPos_LMA solver(setup().chain, kdlWeights(), kTol, 500);
  KDL::ChainJntToJacSolver jac(setup().chain);
  KDL::ChainDynParam dynamics(setup().chain, KDL::Vector(0, 0, -9.81));
  KDL::Jacobian J(6);
  KDL::JntSpaceInertiaMatrix M(6);
  KDL::JntArray q(6);
  int k = 0;
  for (auto _ : st) {
    const int i = k++ % kTargets;
    q.data = kdlSolve(solver, i, setup().nearby[i]);
    benchmark::DoNotOptimize(bench::kdlSixIndices(jac, dynamics, q, 6, J, M));
  }
}

/// The success, timing and ratio tables for the robot setup() gives.
void summary() {
  IkOptions noRestarts = numeric();
  IkOptions withRestarts = numeric();
  withRestarts.restarts = 20;
  IkOptions free = noRestarts;
  free.respectLimits = false;
  free.maxIterations = 500;
  IkOptions unpolished = noRestarts;
  unpolished.polish = false;
  IkSolver ours(noRestarts), oursRestarts(withRestarts), oursFree(free), oursUnpolished(unpolished);
  IkSolver closed;
  KDL::ChainIkSolverPos_LMA kdl(setup().chain, kdlWeights(), kTol, 500);

  std::printf("\n%s, %d random reachable full poses, tolerance %g m and %g rad, one thread\n",
              setup().robot.name.c_str(), kTargets, kTol, kTol);
  std::printf("%-34s %9s %11s %12s %12s\n", "solver", "success", "in limits", "median [us]",
              "p95 [us]");
  auto row = [](const char* name, const Stats& s) {
    std::printf("%-34s %8.1f%% %10.1f%% %12.2f %12.2f\n", name, 100.0 * s.success / kTargets,
                100.0 * s.inLimits / kTargets, s.ns[s.ns.size() / 2] / 1000.0,
                s.ns[s.ns.size() * 95 / 100] / 1000.0);
    return s.ns[s.ns.size() / 2];
  };
  for (bool warm : {false, true}) {
    const char* mode = warm ? "warm" : "cold";
    std::printf("-- %s start (%s)\n", mode,
                warm ? "from the true solution + U(-0.05, 0.05) rad" : "from q = 0");
    const double c = row("ours, closed form", measure(warm, [&](int k, const JointVector& q0) {
                           return oursSolve(closed, k, q0);
                         }));
    const double a =
        row("ours, LM, no restarts",
            measure(warm, [&](int k, const JointVector& q0) { return oursSolve(ours, k, q0); }));
    row("ours, LM, up to 20 restarts", measure(warm, [&](int k, const JointVector& q0) {
          return oursSolve(oursRestarts, k, q0);
        }));
    row("ours, LM, no limits, 500 iterations",
        measure(warm, [&](int k, const JointVector& q0) { return oursSolve(oursFree, k, q0); }));
    row("ours, LM, no polishing", measure(warm, [&](int k, const JointVector& q0) {
          return oursSolve(oursUnpolished, k, q0);
        }));
    const double b =
        row("KDL ChainIkSolverPos_LMA",
            measure(warm, [&](int k, const JointVector& q0) { return kdlSolve(kdl, k, q0); }));
    std::printf("median KDL / ours LM (no restarts): %.1fx; KDL / closed form: %.1fx; LM / "
                "closed form: %.1fx\n",
                b / a, b / c, a / c);
  }

  // One (candidate, waypoint) evaluation of a design run, as BM_Evaluation*: the mean over the
  // 1000 targets, best of three passes (each pass in one timed loop).
  const auto perEvaluation = [](auto&& evaluate) {
    double best = 1e300;
    for (int pass = 0; pass < 3; ++pass) {
      const auto t0 = std::chrono::steady_clock::now();
      double sink = 0.0;
      for (int k = 0; k < kTargets; ++k)
        sink += evaluate(k);
      const auto t1 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(sink);
      best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count() / kTargets);
    }
    return best;
  };
  IndexData data;
  const auto evaluationWith = [&](IkSolver& solver) {
    return [&](int k) { return oursEvaluate(solver, data, k); };
  };
  KDL::ChainJntToJacSolver jac(setup().chain);
  KDL::ChainDynParam dynamics(setup().chain, KDL::Vector(0, 0, -9.81));
  KDL::Jacobian J(6);
  KDL::JntSpaceInertiaMatrix M(6);
  KDL::JntArray qk(6);
  const double tClosed = perEvaluation(evaluationWith(closed));
  const double tNumeric = perEvaluation(evaluationWith(ours));
  const double tKdl = perEvaluation([&](int k) {
    qk.data = kdlSolve(kdl, k, setup().nearby[k]);
    return bench::kdlSixIndices(jac, dynamics, qk, 6, J, M);
  });
  std::printf("\n%s: (candidate, waypoint) evaluation, warm IK + six indices, full pose, mean "
              "per evaluation\n", setup().robot.name.c_str());
  std::printf("%-44s %10.2f us\n", "ours, closed form", tClosed);
  std::printf("%-44s %10.2f us\n", "ours, LM", tNumeric);
  std::printf("%-44s %10.2f us\n", "KDL (LMA, Jacobian, mass matrix, Eigen SVD)", tKdl);
  std::printf("KDL / closed form: %.1fx; KDL / LM: %.1fx; LM / closed form: %.1fx\n",
              tKdl / tClosed, tKdl / tNumeric, tNumeric / tClosed);
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  for (g_robot = 0; g_robot < 2; ++g_robot)
    summary();
  return 0;
}
