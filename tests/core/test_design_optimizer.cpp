// The design optimiser: design space mapping, MetDisc and Eq. 3.3.2 on hand-built values,
// determinism across thread counts, seeding, and stopping.

#include "design/design_optimizer.hpp"
#include "test_support.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

namespace ms::test {
namespace {

Project plate() {
  return loadProject(resource("examples/thesis-plate.json"));
}

TEST(DesignSpace, MapsBothWaysAndChecksItself) {
  const Project p = plate();
  const DesignSpace s = DesignSpace::thesisDefault(p.robot("angular-3dof"));
  EXPECT_EQ(s.size(), 3 + 3 + 3); // d and a of three revolute joints, three masses
  EXPECT_TRUE(s.problems().empty());
  const Eigen::VectorXd x = s.vectorOf(s.robot);
  EXPECT_TRUE(compareMatrices(s.vectorOf(s.robotAt(x)), x, 0.0));
  Eigen::VectorXd y = x;
  y(1) = 2.5; // a1
  EXPECT_EQ(s.robotAt(y).joints[0].a, 2.5);
  EXPECT_TRUE((s.lower().array() <= x.array()).all() && (x.array() <= s.upper().array()).all());
  DesignSpace bad = s;
  bad.parameters.push_back({0, DesignQuantity::Theta, 0, 1});
  bad.parameters.push_back({7, DesignQuantity::A, 0, 1});
  bad.parameters.push_back({1, DesignQuantity::Mass, -1, 1});
  const auto problems = bad.problems();
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].code, ProblemCode::RevoluteTheta);
  EXPECT_NE(problems[0].toString().find("theta is the variable"), std::string::npos);
  EXPECT_EQ(problems[1].code, ProblemCode::NoSuchJoint);
  EXPECT_NE(problems[1].toString().find("no joint 8"), std::string::npos);
  EXPECT_EQ(problems[2].code, ProblemCode::NegativeMass);
  EXPECT_EQ(problems[2].path, "mass2");
}

TEST(DesignSpace, EveryFreeableQuantityWithDefaultBoundsIsAValidSpace) {
  const Project p = loadProject(resource("robots/thesis-b-scara.json")); // has a prismatic
  const Robot& r = p.robots.at(0);
  DesignSpace s;
  s.robot = r;
  s.parameters.clear();
  for (const DesignParameter& q : DesignSpace::freeableQuantities(r))
    s.parameters.push_back(DesignSpace::withDefaultBounds(r, q.joint, q.quantity));
  EXPECT_EQ(s.size(), 8 * r.dof()); // four DH quantities and four of the link each
  EXPECT_TRUE(s.problems().empty()) << s.problems().front().toString();
  const Eigen::VectorXd x = s.vectorOf(r);
  EXPECT_TRUE((s.lower().array() <= x.array()).all() && (x.array() <= s.upper().array()).all());
  for (const DesignParameter& q : s.parameters) {
    const double v = DesignSpace::valueOf(r, q);
    if (q.quantity == DesignQuantity::Alpha || q.quantity == DesignQuantity::Theta) {
      EXPECT_NEAR(q.upper - v, M_PI / 2, 1e-15) << q.name();
    }
    if (q.quantity == DesignQuantity::Offset) {
      EXPECT_EQ(DesignSpace::isLength(r, q), !r.joints[q.joint].isRevolute()) << q.name();
    }
  }
  // The thesis' default is the lengths and masses of that same rule.
  for (const DesignParameter& q : DesignSpace::thesisDefault(r).parameters) {
    const DesignParameter d = DesignSpace::withDefaultBounds(r, q.joint, q.quantity);
    EXPECT_EQ(q.lower, d.lower) << q.name();
    EXPECT_EQ(q.upper, d.upper) << q.name();
  }
}

TEST(ThesisFitness, MetDiscAndEquation332OnKnownValues) {
  // MetDisc penalises unless strictly better in the index's direction.
  EXPECT_EQ(metDisc(1.0, Index::CN, 2.0, 1.5), 0.0); // lower CN is better
  EXPECT_EQ(metDisc(1.0, Index::CN, 2.0, 2.0), 1.0); // equal is not better
  EXPECT_EQ(metDisc(1.0, Index::KM, 2.0, 3.0), 0.0); // higher KM is better
  EXPECT_EQ(metDisc(1.0, Index::KM, 2.0, 1.0), 1.0);
  EXPECT_EQ(metDisc(1.0, Index::DM, 2.0, std::numeric_limits<double>::quiet_NaN()), 1.0);

  DesignOptions o;
  DesignEvaluation e;
  e.qep = 0.6;
  // Better than the best so far on CN, KM, FM; worse on MSV, DM, DI: three penalties of QEP/6.
  e.indices = {1.5, 3.0, 0.5, 0.1, 0.1, 0.9};
  const PerIndex<double> best = {2.0, 2.0, 0.4, 0.2, 0.2, 0.5};
  EXPECT_NEAR(thesisFitness(e, &best, o), 0.6 + 3 * 0.1, 1e-15);
  EXPECT_EQ(thesisFitness(e, nullptr, o), 0.6); // generation 0: no best so far
  o.useIndex = {true, false, false, false, false, true};
  EXPECT_NEAR(thesisFitness(e, &best, o), 0.6 + 0.1, 1e-15);
  // Reversing CN's direction: 1.5 is no longer better than 2.0, a fourth penalty.
  DesignOptions reversed;
  reversed.directions[0] = Better::Higher;
  EXPECT_NEAR(thesisFitness(e, &best, reversed), 0.6 + 4 * 0.1, 1e-15);
  PerIndex<double> bestSoFar = best;
  updateBestSoFar(bestSoFar, e, reversed);
  EXPECT_EQ(bestSoFar[0], 2.0); // CN 1.5 does not replace 2.0 when higher is better
  EXPECT_EQ(bestSoFar[1], 3.0); // KM 3.0 replaces 2.0
  // The blind spot: QEP = 0 scores 0 whatever the indices.
  e.qep = 0.0;
  EXPECT_EQ(thesisFitness(e, &best, DesignOptions{}), 0.0);
  // The weighted form keeps rewarding them.
  const Task t = plate().task;
  DesignEvaluation good = e, worse = e;
  worse.indices[0] = 3.0; // higher CN
  EXPECT_LT(weightedFitness(good, t, DesignOptions{}), weightedFitness(worse, t, DesignOptions{}));
  worse.qep = 1.0; // unreached: the constraint dominates
  EXPECT_GT(weightedFitness(worse, t, DesignOptions{}), 1e6);
}

DesignOptions smallRun(int threads) {
  DesignOptions o;
  o.evonorm.population = 16;
  o.evonorm.generations = 4;
  o.evonorm.seed = 7;
  o.threads = threads;
  return o;
}

TEST(DesignEvaluation, AfterAMissedWaypointTheOthersAreSolvedFromTheWarmStartAlone) {
  // The thesis' 3-DOF arm with every joint held within [0, 0.01] rad: the plate's waypoints
  // are within its reach but none is reachable. The first waypoint gets the configured 4
  // random starts; each later one only its warm start (4 + 4 x 1, not 5 x 4).
  Robot arm = loadPreset("thesis-a-angular-3dof.json");
  for (Joint& j : arm.joints) {
    j.lower = 0.0;
    j.upper = 0.01;
  }
  const Project plate = loadProject(resource("examples/thesis-plate.json"));
  IkOptions o;
  o.closedForm = false;
  o.restarts = 4;
  IkSolver solver(o);
  IndexData data;
  const DesignEvaluation e = evaluateDesign(arm, plate.task, solver, data, 1.0);
  EXPECT_EQ(e.reached, 0);
  EXPECT_EQ(e.ikStarts, 4 + 4);
  EXPECT_TRUE(std::isfinite(e.qep));
  // Reached waypoints keep the solver's restarts: the free arm reaches all five.
  const DesignEvaluation free =
      evaluateDesign(loadPreset("thesis-a-angular-3dof.json"), plate.task, solver, data, 1.0);
  EXPECT_EQ(free.reached, 5);
}

TEST(DesignOptimizer, SameSeedSameHistoryOnOneAndTwoThreads) {
  const Project p = plate();
  const DesignSpace s = DesignSpace::thesisDefault(p.robot("angular-3dof"));
  const DesignResult a = optimizeDesign(s, p.task, smallRun(1));
  const DesignResult b = optimizeDesign(s, p.task, smallRun(2));
  ASSERT_EQ(a.history.size(), 4u);
  ASSERT_EQ(b.history.size(), 4u);
  for (std::size_t g = 0; g < 4; ++g) {
    EXPECT_EQ(a.history[g].bestFitness, b.history[g].bestFitness) << g;
    EXPECT_EQ(a.history[g].meanFitness, b.history[g].meanFitness) << g;
    EXPECT_EQ(a.history[g].bestDesign, b.history[g].bestDesign) << g;
  }
  EXPECT_EQ(a.bestDesign, b.bestDesign);
  for (std::size_t g = 1; g < 4; ++g)
    EXPECT_LE(a.history[g].bestFitness, a.history[g - 1].bestFitness);
  EXPECT_EQ(a.history.back().evaluations, 64);
  // The best design's robot is within the bounds and is the reported one.
  EXPECT_TRUE((a.bestDesign.array() >= s.lower().array()).all());
  EXPECT_TRUE((a.bestDesign.array() <= s.upper().array()).all());
  EXPECT_TRUE(compareMatrices(s.vectorOf(a.bestRobot), a.bestDesign, 0.0));
}

TEST(DesignOptimizer, SeedingWithTheTemplateIsAtLeastAsGoodAsTheTemplate) {
  const Project p = plate();
  const Robot& robot = p.robot("angular-3dof");
  const DesignSpace s = DesignSpace::thesisDefault(robot);
  DesignOptions o = smallRun(2);
  o.evonorm.generations = 1;
  o.seedWithTemplate = true;
  const DesignResult r = optimizeDesign(s, p.task, o);
  IkSolver solver(o.ik);
  IndexData data;
  const DesignEvaluation templ = evaluateDesign(robot, p.task, solver, data, 1.0);
  EXPECT_EQ(templ.reached, 5);
  EXPECT_LE(r.history[0].bestFitness, thesisFitness(templ, nullptr, o));
}

TEST(DesignOptimizer, StopReturnsPromptlyWithTheBestSoFar) {
  const Project p = plate();
  const DesignSpace s = DesignSpace::thesisDefault(p.robot("angular-6dof"));
  DesignOptions o;
  o.evonorm.population = 100;
  o.evonorm.generations = 100000;
  o.threads = 2;
  RunControl control;
  std::atomic<int> generations{0};
  DesignResult result;
  std::chrono::steady_clock::time_point returned;
  std::thread runner([&] {
    result = optimizeDesign(
        s, p.task, o, [&](const GenerationReport&) { ++generations; }, &control);
    returned = std::chrono::steady_clock::now();
  });
  while (generations.load() < 2)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto stopAt = std::chrono::steady_clock::now();
  control.stop = true;
  runner.join();
  const double ms = std::chrono::duration<double, std::milli>(returned - stopAt).count();
  // The goal is 100 ms; the bound is generous so that a loaded machine does not fail it.
  std::printf("stop returned after %.1f ms\n", ms);
  EXPECT_LT(ms, 2000.0);
  EXPECT_TRUE(result.stopped);
  EXPECT_GE(result.history.size(), 2u);
  EXPECT_EQ(result.bestDesign.size(), s.size());
}

TEST(DesignOptimizer, BadInputIsRefused) {
  const Project p = plate();
  DesignSpace s = DesignSpace::thesisDefault(p.robot("angular-3dof"));
  s.parameters.clear();
  EXPECT_THROW(optimizeDesign(s, p.task, smallRun(1)), std::invalid_argument);
  EXPECT_THROW(optimizeDesign(DesignSpace::thesisDefault(p.robots[0]), Task{}, smallRun(1)),
               std::invalid_argument);
}

} // namespace
} // namespace ms::test

namespace ms::test {
namespace {

TEST(Pagmo, Nsga2GivesANonDominatedFrontAndIsReproducible) {
  const Project p = plate();
  const DesignSpace s = DesignSpace::thesisDefault(p.robot("angular-3dof"));
  DesignOptions o = smallRun(1);
  o.evonorm.population = 14; // rounded up to 16
  const DesignResult a = optimizeDesignNsga2(s, p.task, o);
  o.threads = 2; // generations are evaluated as batches on two threads: the same run
  const DesignResult b = optimizeDesignNsga2(s, p.task, o);
  ASSERT_EQ(a.history.size(), 4u);
  ASSERT_EQ(b.history.size(), 4u);
  for (std::size_t g = 0; g < 4; ++g)
    EXPECT_EQ(a.history[g].meanFitness, b.history[g].meanFitness) << g;
  EXPECT_EQ(a.history.back().evaluations, 16 * 4);
  ASSERT_FALSE(a.pareto.empty());
  ASSERT_EQ(a.pareto.size(), b.pareto.size());
  for (std::size_t i = 0; i < a.pareto.size(); ++i)
    EXPECT_EQ(a.pareto[i].objectives, b.pareto[i].objectives);
  // No point of the front dominates another.
  for (const ParetoPoint& x : a.pareto) {
    EXPECT_EQ(x.objectives.size(), 7u); // QEP and six indices
    EXPECT_EQ(x.objectives, paretoObjectives(x.evaluation, o));
    for (const ParetoPoint& y : a.pareto) {
      bool noWorse = true, better = false;
      for (std::size_t k = 0; k < x.objectives.size(); ++k) {
        noWorse = noWorse && x.objectives[k] <= y.objectives[k];
        better = better || x.objectives[k] < y.objectives[k];
      }
      EXPECT_FALSE(noWorse && better);
    }
  }
}

TEST(Pagmo, CmaesImprovesTheThesisFitnessAndStops) {
  const Project p = plate();
  const DesignSpace s = DesignSpace::thesisDefault(p.robot("angular-3dof"));
  DesignOptions o = smallRun(1);
  o.evonorm.generations = 6;
  const DesignResult r = optimizeDesignCmaes(s, p.task, o);
  ASSERT_EQ(r.history.size(), 6u);
  for (std::size_t g = 1; g < r.history.size(); ++g)
    EXPECT_LE(r.history[g].bestFitness, r.history[g - 1].bestFitness);
  EXPECT_TRUE((r.bestDesign.array() >= s.lower().array()).all() &&
              (r.bestDesign.array() <= s.upper().array()).all());
  RunControl control;
  control.stop = true;
  const DesignResult stopped = optimizeDesignCmaes(s, p.task, o, {}, &control);
  EXPECT_TRUE(stopped.stopped);
  // As for EvoNorm: a stop before the first generation finishes leaves no generation.
  EXPECT_EQ(stopped.history.size(), 0u);
}

} // namespace
} // namespace ms::test

#include "io/design_json.hpp"

#include <nlohmann/json.hpp>

namespace ms::test {
namespace {

TEST(DesignOptimizer, ResumingFromACheckpointRepeatsTheUninterruptedRun) {
  const Project p = plate();
  const DesignSpace s = DesignSpace::thesisDefault(p.robot("angular-3dof"));
  DesignOptions whole = smallRun(2);
  whole.evonorm.generations = 6;
  const DesignResult full = optimizeDesign(s, p.task, whole);
  // Half the run, then through the JSON text, then the rest.
  DesignOptions half = whole;
  half.evonorm.generations = 3;
  const DesignResult first = optimizeDesign(s, p.task, half);
  const DesignCheckpoint restored = checkpointFromJson(checkpointToJson(first.checkpoint));
  const DesignResult rest = optimizeDesign(s, p.task, whole, {}, nullptr, &restored);
  ASSERT_EQ(rest.history.size(), full.history.size());
  for (std::size_t g = 0; g < full.history.size(); ++g) {
    EXPECT_EQ(rest.history[g].bestFitness, full.history[g].bestFitness) << g;
    EXPECT_EQ(rest.history[g].meanFitness, full.history[g].meanFitness) << g;
    EXPECT_EQ(rest.history[g].bestDesign, full.history[g].bestDesign) << g;
  }
  EXPECT_EQ(rest.bestDesign, full.bestDesign);
  EXPECT_EQ(rest.history.back().evaluations, full.history.back().evaluations);
  EXPECT_THROW(checkpointFromJson("{}"), std::invalid_argument);

  // An edit inside valid JSON (one digit of an individual, one character of the random state)
  // is refused by the checksum, not resumed into a run that never was.
  const nlohmann::json written = nlohmann::json::parse(checkpointToJson(first.checkpoint));
  ASSERT_TRUE(written.contains("checksum"));
  nlohmann::json digit = written;
  digit["evonorm"]["population"][0][0] = digit["evonorm"]["population"][0][0].get<double>() + 1e-9;
  nlohmann::json bit = written;
  std::string rng = bit["evonorm"]["rng"].get<std::string>();
  rng[rng.size() / 2] = rng[rng.size() / 2] == '1' ? '2' : '1';
  bit["evonorm"]["rng"] = rng;
  for (const nlohmann::json& edited : {digit, bit}) {
    try {
      checkpointFromJson(edited.dump());
      ADD_FAILURE() << "an edited checkpoint was read";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("checksum: does not match"), std::string::npos) << e.what();
    }
  }
  // Re-indented, it is the same checkpoint; without a checksum (an older file) it is read.
  EXPECT_NO_THROW(checkpointFromJson(written.dump(4)));
  nlohmann::json older = written;
  older.erase("checksum");
  EXPECT_NO_THROW(checkpointFromJson(older.dump()));

  // A running run's latest checkpoint (as another thread saves it) resumes the same way.
  RunControl control;
  control.keepCheckpoint = true;
  std::optional<DesignCheckpoint> seen;
  optimizeDesign(
      s, p.task, whole,
      [&](const GenerationReport& r) {
        if (r.generation == 2) {
          seen = control.latestCheckpoint();
          control.stop = true;
        }
      },
      &control);
  ASSERT_TRUE(seen.has_value());
  EXPECT_EQ(seen->history.size(), 3u);
  const DesignResult fromLatest = optimizeDesign(s, p.task, whole, {}, nullptr, &*seen);
  EXPECT_EQ(fromLatest.bestDesign, full.bestDesign);
  EXPECT_EQ(fromLatest.history.back().meanFitness, full.history.back().meanFitness);
}

} // namespace
} // namespace ms::test

namespace ms::test {
namespace {

TEST(DesignRun, SettingsAndResultSurviveTheProjectSection) {
  const Project p = plate();
  DesignRun run;
  run.settings.algorithm = Algorithm::Cmaes;
  run.settings.templateRobot = "angular-3dof";
  run.settings.fitness = FitnessForm::Weighted;
  run.settings.population = 12;
  run.settings.generations = 2;
  run.settings.seed = 9;
  run.settings.parameters = {parseDesignParameter("a2", 0.1, 0.9),
                             parseDesignParameter("mass3", 0.5, 2.0)};
  run.settings.useIndex = {true, false, true, false, false, true};
  run.settings.weights = {1, 1, 2.5, 1, 1, 0.5};
  run.settings.directions[1] = Better::Lower;
  const DesignSpace space = run.settings.space(p.robot("angular-3dof"));
  ASSERT_EQ(space.size(), 2);
  EXPECT_EQ(space.parameters[0].joint, 1);
  EXPECT_EQ(space.parameters[0].quantity, DesignQuantity::A);
  const DesignResult result = optimizeDesignCmaes(space, p.task, run.settings.options());
  run.resultRobot = "angular-3dof-designed";
  run.bestFitness = result.bestFitness;
  run.best = result.best;
  run.bestDesign = result.bestDesign;
  run.history = result.history;
  const DesignRun back = designRunFromJson(designRunToJson(run));
  EXPECT_EQ(back.settings.algorithm, Algorithm::Cmaes);
  EXPECT_EQ(back.settings.fitness, FitnessForm::Weighted);
  EXPECT_EQ(back.settings.seed, 9u);
  ASSERT_EQ(back.settings.parameters.size(), 2u);
  EXPECT_EQ(back.settings.parameters[1].name(), "mass3");
  EXPECT_EQ(back.settings.parameters[1].upper, 2.0);
  EXPECT_EQ(back.settings.useIndex, run.settings.useIndex);
  EXPECT_EQ(back.settings.weights, run.settings.weights);
  EXPECT_EQ(back.settings.directions, run.settings.directions);
  EXPECT_EQ(back.bestDesign, run.bestDesign);
  ASSERT_EQ(back.history.size(), run.history.size());
  EXPECT_EQ(back.history.back().bestFitness, run.history.back().bestFitness);
  EXPECT_EQ(back.best.indices[0], run.best.indices[0]);
  EXPECT_FALSE(back.checkpoint.has_value());
  // Settings alone are a valid section; defaults fill the rest.
  const DesignRun settingsOnly = designRunFromJson(R"({"template": "scara"})");
  EXPECT_EQ(settingsOnly.settings.algorithm, Algorithm::EvoNorm);
  EXPECT_TRUE(settingsOnly.settings.parameters.empty());
}

TEST(DesignRun, BadSectionsSayWhere) {
  const auto message = [](const std::string& text) {
    try {
      designRunFromJson(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"algorithm": "ga"})").rfind("design.algorithm:", 0), 0u);
  EXPECT_NE(message(R"({"parameters": [{"name": "b2", "lower": 0, "upper": 1}]})")
                .find("design.parameters[0]: 'b2' is not a design quantity"),
            std::string::npos);
  EXPECT_NE(message(R"({"indices": [{"index": "XX"}]})").find("'XX' is not a criterion (CN, KM, FM, MSV, DM, DI, CN_F, 1/CN)"),
            std::string::npos);
  EXPECT_NE(message(R"({"indices": [{"index": "CN", "better": "up"}]})").find("design.indices[0]"),
            std::string::npos);
  EXPECT_NE(message(R"({"population": 1})").find("design.population"), std::string::npos);
  EXPECT_NE(message("[1, 2").find("design:"), std::string::npos);
  // Names: the longest quantity wins ("alpha2" is not "a" + "lpha2"), joints count from 1.
  EXPECT_EQ(parseDesignParameter("alpha2", 0, 1).quantity, DesignQuantity::Alpha);
  EXPECT_EQ(parseDesignParameter("com_z12", 0, 1).joint, 11);
  EXPECT_THROW(parseDesignParameter("a0", 0, 1), std::invalid_argument);
  EXPECT_THROW(parseDesignParameter("a", 0, 1), std::invalid_argument);
  EXPECT_THROW(parseDesignParameter("a2x", 0, 1), std::invalid_argument);
}

} // namespace
} // namespace ms::test

namespace ms::test {
namespace {

TEST(DesignRun, BundledDesignResultsAreTheirRunsBestDesigns) {
  for (const char* file : {"examples/designs/thesis-plate-designed.json",
                           "examples/designs/thesis-tube-designed.json"}) {
    SCOPED_TRACE(file);
    const Project p = loadProject(resource(file));
    const DesignRun run = p.designs.back();
    const Robot& templ = p.robot(run.settings.templateRobot);
    const DesignSpace space = run.settings.space(templ);
    ASSERT_TRUE(space.problems().empty());
    ASSERT_EQ(run.bestDesign.size(), space.size());
    // The robot the run names as its result is the template with the best design applied.
    EXPECT_TRUE(compareMatrices(space.vectorOf(p.robot(run.resultRobot)), run.bestDesign, 0.0));
    ASSERT_FALSE(run.history.empty());
    EXPECT_EQ(run.history.back().bestFitness, run.bestFitness);
    ASSERT_TRUE(run.checkpoint.has_value());
    EXPECT_EQ(run.checkpoint->history.size(), run.history.size());
    // A run stores its reports once: the checkpoint's are the run's, and survive a round trip.
    const std::string text = designRunToJson(run);
    EXPECT_EQ(nlohmann::json::parse(text).at("checkpoint").count("history"), 0u);
    const DesignRun again = designRunFromJson(text);
    ASSERT_EQ(again.checkpoint->history.size(), run.history.size());
    EXPECT_EQ(again.checkpoint->history.back().bestDesign, run.history.back().bestDesign);
  }
}

} // namespace
} // namespace ms::test

namespace ms::test {
namespace {

TEST(ThesisFitness, EachIndexIsJudgedInItsOwnDirection) {
  // Against best-so-far values, an individual that ties on five indices and improves the sixth
  // in the thesis' direction pays MetDisc five times; moving that index the other way instead
  // makes it pay six times. A reversed direction for any one index fails here.
  const PerIndex<double> bestSoFar{2.0, 0.5, 2.0, 0.3, 0.1, 0.4};
  // The thesis' directions, written out here rather than taken from the code under test:
  // CN lower, KM, FM, MSV and DM higher, DI lower.
  const std::array<double, 6> improving{-0.05, 0.05, 0.05, 0.05, 0.05, -0.05};
  FitnessSettings s;
  for (std::size_t k = 0; k < kThesisIndexCount; ++k) {
    SCOPED_TRACE(std::string(indexName(kAllIndices[k])));
    DesignEvaluation e;
    e.qep = 0.6;
    e.indices = bestSoFar;
    const double step = improving[k];
    e.indices[k] = bestSoFar[k] + step;
    EXPECT_DOUBLE_EQ(thesisFitness(e, &bestSoFar, s), 0.6 + 5 * 0.1);
    e.indices[k] = bestSoFar[k] - step;
    EXPECT_DOUBLE_EQ(thesisFitness(e, &bestSoFar, s), 0.6 + 6 * 0.1);
  }
}

} // namespace
} // namespace ms::test
