// Core against Orocos KDL in the same run, on the Puma 560 and the thesis' robot C: FK,
// Jacobian, RNEA, M, and a full six-index evaluation. Prints a table of time ratios at the end.
// Not part of pass/fail: run `build/release/tests/benchmarks/ms_benchmarks`.

#include "dynamics/dynamics.hpp"
#include "indices/indices.hpp"
#include "io/project_file.hpp"
#include "kdl_indices.hpp"
#include "kdl_oracle.hpp"
#include "kinematics/jacobian.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <benchmark/benchmark.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <cstdio>
#include <map>
#include <random>

namespace {

using namespace ms;

struct Case {
  std::string name;
  Robot robot;
  KDL::Chain chain;
  std::vector<Eigen::VectorXd> qs; // a few random configurations, cycled
};

std::vector<Case> loadCases() {
  std::vector<Case> cases;
  for (const auto& [name, file] : std::vector<std::pair<std::string, std::string>>{
           {"puma560", "puma560.json"}, {"thesis-C", "thesis-c-angular-6dof.json"}}) {
    Case c;
    c.name = name;
    c.robot = loadProject(std::string(MS_RESOURCE_DIR) + "/robots/" + file).robots.at(0);
    c.chain = test::toKdlChain(c.robot);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    for (int k = 0; k < 64; ++k) {
      Eigen::VectorXd q(c.robot.dof());
      for (int i = 0; i < q.size(); ++i)
        q(i) = u(rng);
      c.qs.push_back(q);
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

KDL::JntArray kdlArray(const Eigen::VectorXd& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

std::vector<KDL::JntArray> kdlArrays(const Case& c) {
  std::vector<KDL::JntArray> out;
  for (const auto& q : c.qs)
    out.push_back(kdlArray(q));
  return out;
}

// ----- ours -----

void oursFk(benchmark::State& s, const Case* c) {
  KinematicsData kin;
  std::size_t k = 0;
  for (auto _ : s) {
    forwardKinematics(c->robot, c->qs[k++ & 63], kin);
    benchmark::DoNotOptimize(kin.tool);
  }
}
void oursJacobian(benchmark::State& s, const Case* c) {
  KinematicsData kin;
  Jacobian J;
  std::size_t k = 0;
  for (auto _ : s) {
    geometricJacobian(c->robot, c->qs[k++ & 63], kin, J);
    benchmark::DoNotOptimize(J.data());
  }
}
void oursRnea(benchmark::State& s, const Case* c) {
  DynamicsData dyn;
  const Eigen::VectorXd qd = Eigen::VectorXd::Constant(c->robot.dof(), 0.5);
  const Eigen::VectorXd qdd = Eigen::VectorXd::Constant(c->robot.dof(), -0.3);
  std::size_t k = 0;
  for (auto _ : s)
    benchmark::DoNotOptimize(rnea(c->robot, dyn, c->qs[k++ & 63], qd, qdd).data());
}
void oursMass(benchmark::State& s, const Case* c) {
  DynamicsData dyn;
  std::size_t k = 0;
  for (auto _ : s)
    benchmark::DoNotOptimize(massMatrix(c->robot, dyn, c->qs[k++ & 63]).data());
}
void oursIndices(benchmark::State& s, const Case* c, ComponentMask rows) {
  IndexData data;
  std::size_t k = 0;
  for (auto _ : s) {
    const IndexValues v = evaluateIndices(c->robot, data, c->qs[k++ & 63], {rows, 0.5});
    benchmark::DoNotOptimize(v.cn);
  }
}
void oursIndicesPose(benchmark::State& s, const Case* c) {
  oursIndices(s, c, ComponentMask::fullPose());
}
void oursIndicesPosition(benchmark::State& s, const Case* c) {
  oursIndices(s, c, ComponentMask::position());
}

// ----- KDL -----

void kdlFk(benchmark::State& s, const Case* c) {
  KDL::ChainFkSolverPos_recursive fk(c->chain);
  const auto qs = kdlArrays(*c);
  KDL::Frame f;
  std::size_t k = 0;
  for (auto _ : s) {
    fk.JntToCart(qs[k++ & 63], f);
    benchmark::DoNotOptimize(f);
  }
}
void kdlJacobian(benchmark::State& s, const Case* c) {
  KDL::ChainJntToJacSolver solver(c->chain);
  const auto qs = kdlArrays(*c);
  KDL::Jacobian J(c->chain.getNrOfJoints());
  std::size_t k = 0;
  for (auto _ : s) {
    solver.JntToJac(qs[k++ & 63], J);
    benchmark::DoNotOptimize(J.data.data());
  }
}
void kdlRnea(benchmark::State& s, const Case* c) {
  KDL::ChainIdSolver_RNE solver(c->chain, KDL::Vector(0, 0, -9.81));
  const auto qs = kdlArrays(*c);
  const unsigned n = c->chain.getNrOfJoints();
  KDL::JntArray qd(n), qdd(n), tau(n);
  for (unsigned i = 0; i < n; ++i)
    qd(i) = 0.5, qdd(i) = -0.3;
  KDL::Wrenches f(c->chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::size_t k = 0;
  for (auto _ : s) {
    solver.CartToJnt(qs[k++ & 63], qd, qdd, f, tau);
    benchmark::DoNotOptimize(tau.data.data());
  }
}
void kdlMass(benchmark::State& s, const Case* c) {
  KDL::ChainDynParam dp(c->chain, KDL::Vector(0, 0, -9.81));
  const auto qs = kdlArrays(*c);
  KDL::JntSpaceInertiaMatrix M(c->chain.getNrOfJoints());
  std::size_t k = 0;
  for (auto _ : s) {
    dp.JntToMass(qs[k++ & 63], M);
    benchmark::DoNotOptimize(M.data.data());
  }
}
// The same six indices computed the usual way on KDL's J and M (kdl_indices.hpp).
void kdlIndices(benchmark::State& s, const Case* c, int rows) {
  KDL::ChainJntToJacSolver jac(c->chain);
  KDL::ChainDynParam dp(c->chain, KDL::Vector(0, 0, -9.81));
  const auto qs = kdlArrays(*c);
  const unsigned n = c->chain.getNrOfJoints();
  KDL::Jacobian J(n);
  KDL::JntSpaceInertiaMatrix M(n);
  std::size_t k = 0;
  for (auto _ : s)
    benchmark::DoNotOptimize(bench::kdlSixIndices(jac, dp, qs[k++ & 63], rows, J, M));
}

void kdlIndicesPose(benchmark::State& s, const Case* c) {
  kdlIndices(s, c, 6);
}
void kdlIndicesPosition(benchmark::State& s, const Case* c) {
  kdlIndices(s, c, 3);
}

/// Collects mean times per benchmark name so that ratios can be printed after the run.
class RatioReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0)
        times[r.benchmark_name()] = r.GetAdjustedRealTime(); // in the run's time unit (ns)
  }
  std::map<std::string, double> times;
};

} // namespace

int main(int argc, char** argv) {
  static const std::vector<Case> cases = loadCases();
  const std::vector<std::pair<std::string, std::pair<void (*)(benchmark::State&, const Case*),
                                                     void (*)(benchmark::State&, const Case*)>>>
      pairs = {{"fk", {oursFk, kdlFk}},
               {"jacobian", {oursJacobian, kdlJacobian}},
               {"rnea", {oursRnea, kdlRnea}},
               {"mass-matrix", {oursMass, kdlMass}},
               {"indices-pose", {oursIndicesPose, kdlIndicesPose}},
               {"indices-xyz", {oursIndicesPosition, kdlIndicesPosition}}};
  for (const Case& c : cases)
    for (const auto& [what, fns] : pairs) {
      benchmark::RegisterBenchmark((what + "/ours/" + c.name).c_str(), fns.first, &c);
      benchmark::RegisterBenchmark((what + "/kdl/" + c.name).c_str(), fns.second, &c);
    }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\n%-14s %-10s %12s %12s %10s\n", "what", "robot", "ours [ns]", "KDL [ns]",
              "KDL/ours");
  for (const Case& c : cases)
    for (const auto& p : pairs) {
      const auto ours = reporter.times.find(p.first + "/ours/" + c.name);
      const auto kdl = reporter.times.find(p.first + "/kdl/" + c.name);
      if (ours == reporter.times.end() || kdl == reporter.times.end()) continue;
      std::printf("%-14s %-10s %12.1f %12.1f %9.2fx\n", p.first.c_str(), c.name.c_str(),
                  ours->second, kdl->second, kdl->second / ours->second);
    }
  benchmark::Shutdown();
  return 0;
}
