// The design-run service and the rules it rests on: validation with problem codes, pause and
// stop for every algorithm (a paused run does not move, and a run paused and resumed equals one
// never paused), the mid-run snapshot, the designed robot's unique name, the worker pool, the
// generation statistics, the one "better than" rule, and non-finite numbers as JSON null.

#include "design/design_service.hpp"
#include "io/design_json.hpp"
#include "kinematics/jacobian.hpp"
#include "search/statistics.hpp"
#include "search/worker_pool.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <thread>

#include <sys/resource.h>

namespace ms::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string readText(const std::string& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Project plate() {
  return loadProject(resource("examples/thesis-plate.json"));
}

DesignJob smallJob(Algorithm algorithm, int threads = 2) {
  const Project p = plate();
  DesignJob job;
  job.templ = p.robot("angular-3dof");
  job.task = p.task;
  job.threads = threads;
  job.settings.algorithm = algorithm;
  job.settings.templateRobot = job.templ.name;
  job.settings.population = 12;
  job.settings.generations = 4;
  job.settings.seed = 3;
  return job;
}

std::vector<ProblemCode> codes(const std::vector<Problem>& problems) {
  std::vector<ProblemCode> out;
  for (const Problem& p : problems)
    out.push_back(p.code);
  return out;
}

TEST(DesignService, ValidatesTheJobWithCodesAndPaths) {
  DesignJob job = smallJob(Algorithm::EvoNorm);
  EXPECT_TRUE(validate(job).empty());

  job.settings.population = 1;
  job.settings.weights[2] = -1.0;
  auto problems = validate(job);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].code, ProblemCode::TooSmall);
  EXPECT_EQ(problems[0].path, "population");
  EXPECT_EQ(problems[0].values, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(problems[1].code, ProblemCode::NegativeWeight);
  EXPECT_EQ(problems[1].path, "indices[2].weight");
  EXPECT_THROW(DesignService{job}, ValidationError);

  // Population 2 is the smallest allowed: the edge passes.
  job = smallJob(Algorithm::EvoNorm);
  job.settings.population = 2;
  EXPECT_TRUE(validate(job).empty());

  // A real checkpoint: the state after 4 generations of the small EvoNorm run.
  const DesignCheckpoint checkpoint = [] {
    DesignService first(smallJob(Algorithm::EvoNorm));
    return *first.run().checkpoint;
  }();
  job = smallJob(Algorithm::Nsga2);
  job.resume = checkpoint;
  job.settings.generations = 5;
  EXPECT_EQ(codes(validate(job)), (std::vector<ProblemCode>{ProblemCode::CannotContinue}));

  // Continuing needs more generations than the checkpoint has: 4 after 4 is refused, 5 is not.
  job = smallJob(Algorithm::EvoNorm);
  job.resume = checkpoint;
  EXPECT_EQ(codes(validate(job)), (std::vector<ProblemCode>{ProblemCode::NothingToContinue}));
  job.settings.generations = 5;
  EXPECT_TRUE(validate(job).empty());

  // A checkpoint that does not belong to the run is refused, with the path of what is wrong.
  job.resume->evonorm.population[3](0) = job.settings.space(job.templ).upper()(0) + 1.0;
  problems = validate(job);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].code, ProblemCode::BadCheckpoint);
  EXPECT_EQ(problems[0].path, "checkpoint.evonorm.population[3][0]");
  job.resume = checkpoint;
  job.resume->evonorm.generation = 2147483647;
  EXPECT_EQ(codes(validate(job)), (std::vector<ProblemCode>{ProblemCode::BadCheckpoint}));
  job.resume = checkpoint;
  job.resume->evonorm.population.pop_back();
  EXPECT_EQ(codes(validate(job)), (std::vector<ProblemCode>{ProblemCode::BadCheckpoint}));
  job.resume = checkpoint;
  job.settings.parameters = {{0, DesignQuantity::A, 0.0, 1.0}}; // another space
  EXPECT_FALSE(validate(job).empty());

  job = smallJob(Algorithm::Cmaes);
  job.task.waypoints.clear();
  EXPECT_EQ(codes(validate(job)), (std::vector<ProblemCode>{ProblemCode::NoWaypoints}));

  job = smallJob(Algorithm::Cmaes);
  job.settings.parameters = {{5, DesignQuantity::A, 0.0, 1.0}, {0, DesignQuantity::A, 1.0, 0.0}};
  problems = validate(job);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].code, ProblemCode::NoSuchJoint);
  EXPECT_EQ(problems[0].path, "a6");
  EXPECT_EQ(problems[1].code, ProblemCode::BoundsOrder);
}

TEST(DesignService, TheAlgorithmsTableSaysWhatEachSupports) {
  // Written out here, not taken from the table under test.
  struct Expected {
    Algorithm id;
    const char* name;
    const char* title;
    bool multiObjective, discrete, resumable;
  };
  const Expected expected[] = {{Algorithm::EvoNorm, "evonorm", "EvoNorm", false, true, true},
                               {Algorithm::Nsga2, "nsga2", "NSGA-II", true, true, false},
                               {Algorithm::Cmaes, "cmaes", "CMA-ES", false, false, false}};
  ASSERT_EQ(algorithms().size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const AlgorithmInfo& a = algorithms()[i];
    SCOPED_TRACE(expected[i].name);
    EXPECT_EQ(a.id, expected[i].id);
    EXPECT_EQ(a.id, kAllAlgorithms[i]);
    EXPECT_EQ(a.name, expected[i].name);
    EXPECT_EQ(a.title, expected[i].title);
    EXPECT_EQ(a.multiObjective, expected[i].multiObjective);
    EXPECT_EQ(a.discrete, expected[i].discrete);
    EXPECT_EQ(a.resumable, expected[i].resumable);
    EXPECT_NE(a.run, nullptr);
    EXPECT_FALSE(a.label.empty());
  }
  EXPECT_EQ(algorithmNameList(), "evonorm, nsga2 or cmaes");
  EXPECT_EQ(algorithmTitlesWhere(&AlgorithmInfo::discrete), "EvoNorm or NSGA-II");
  EXPECT_EQ(algorithmTitlesWhere(&AlgorithmInfo::resumable), "EvoNorm");
  // The validation asks the capability: path mode with the thesis' fitness is refused for the
  // scalar algorithms and taken by the multi-objective one, naming it.
  DesignSettings s;
  s.path.use = true;
  for (const AlgorithmInfo& a : algorithms()) {
    s.algorithm = a.id;
    const std::vector<Problem> problems = validate(s);
    const auto path = std::find_if(problems.begin(), problems.end(),
                                   [](const Problem& p) { return p.path == "path"; });
    EXPECT_EQ(path != problems.end(), !a.multiObjective) << a.name;
    if (path != problems.end()) {
      EXPECT_EQ(path->message, "path mode needs the weighted fitness or NSGA-II; the thesis' "
                               "fitness (Eq. 3.3.2) has no path term");
    }
  }
}

TEST(DesignService, AlgorithmAndDirectionNamesRoundTrip) {
  for (Algorithm a : kAllAlgorithms)
    EXPECT_EQ(algorithmFromName(algorithmName(a)), a);
  EXPECT_FALSE(algorithmFromName("EvoNorm").has_value()); // files spell it "evonorm"
  EXPECT_TRUE(canContinue(Algorithm::EvoNorm));
  EXPECT_FALSE(canContinue(Algorithm::Nsga2));
  EXPECT_FALSE(canContinue(Algorithm::Cmaes));
  for (Better b : {Better::Lower, Better::Higher})
    EXPECT_EQ(betterFromName(betterName(b)), b);
  EXPECT_FALSE(betterFromName("up").has_value());
  for (FitnessForm f : {FitnessForm::Thesis, FitnessForm::Weighted})
    EXPECT_EQ(fitnessFromName(fitnessName(f)), f);
  for (Index i : kAllIndices)
    EXPECT_EQ(indexFromName(indexName(i)), i);
}

/// Runs the job, pausing it from its own report of generation 1 and resuming it from another
/// thread after a while; while paused, no further report may arrive.
DesignRun runPausedOnce(const DesignJob& job, int& reportsWhilePaused) {
  DesignService service(job);
  std::atomic<int> reports{0};
  std::thread resumer;
  std::atomic<bool> pausedSeen{false};
  const DesignRun run = service.run([&](const GenerationReport& r) {
    ++reports;
    if (r.generation == 1) {
      service.pause();
      resumer = std::thread([&] {
        const int before = reports.load();
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        reportsWhilePaused = reports.load() - before;
        pausedSeen = service.paused();
        service.resume();
      });
    }
  });
  resumer.join();
  EXPECT_TRUE(pausedSeen.load());
  return run;
}

// A population the machine cannot hold is refused before the run (it sat in generation 1 at
// 3.6 GB after 90 s with 2^24 individuals), with the memory in the message.
TEST(DesignService, ARunThatNeedsMoreMemoryThanTheMachineHasIsRefused) {
  DesignJob job = smallJob(Algorithm::EvoNorm);
  const DesignSpace space = job.settings.space(job.templ);
  job.settings.population = 1 << 24; // within the field's limits
  const double needed = estimatedRunBytes(job.settings, space);
  EXPECT_GT(needed, 24.0 * (1 << 30)); // more than this kind of machine has
  // The rule at its edge: a byte beyond what there is fails, exactly what there is passes.
  EXPECT_FALSE(memoryProblem(needed, needed).has_value());
  const std::optional<Problem> over = memoryProblem(needed, needed - 1.0);
  ASSERT_TRUE(over.has_value());
  EXPECT_EQ(over->code, ProblemCode::TooMuchMemory);
  EXPECT_EQ(over->path, "population");
  EXPECT_NE(over->message.find("GiB"), std::string::npos) << over->message;
  EXPECT_FALSE(memoryProblem(needed, 0.0).has_value()); // unknown memory: no refusal
  const double machine = physicalMemoryBytes();
  EXPECT_GT(machine, 1e8);
  const std::vector<ProblemCode> found = codes(validate(job));
  const bool refused =
      std::find(found.begin(), found.end(), ProblemCode::TooMuchMemory) != found.end();
  EXPECT_EQ(refused, needed > machine);
  job.settings.population = 12;
  EXPECT_TRUE(validate(job).empty());
  // Non-dominated sorting grows with the square of the population: NSGA-II needs more.
  DesignSettings nsga = job.settings;
  nsga.algorithm = Algorithm::Nsga2;
  nsga.population = 80000;
  DesignSettings evo = nsga;
  evo.algorithm = Algorithm::EvoNorm;
  EXPECT_GT(estimatedRunBytes(nsga, space), 4.0 * estimatedRunBytes(evo, space));
}

// The estimate is not below what a run holds: the growth of the peak RSS over a run and the
// writing of its result (each test is its own process; sanitizers change every allocation).
TEST(DesignService, TheMemoryEstimateIsNotBelowWhatARunHolds) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer changes what every allocation costs";
#endif
  auto peakBytes = [] {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) * 1024.0;
  };
  {
    const char* robot = "angular-6dof";
    DesignJob job = smallJob(Algorithm::EvoNorm);
    job.templ = plate().robot(robot);
    job.settings.templateRobot = robot;
    job.settings.population = 20000;
    job.settings.generations = 2;
    const double before = peakBytes();
    DesignService service(job);
    const double estimate = estimatedRunBytes(service.job().settings, service.space());
    Project out = plate();
    out.designs.push_back(service.run());
    const std::string saved = serializeProject(out);
    const double grown = peakBytes() - before;
    EXPECT_GT(saved.size(), 100000u);
    EXPECT_LE(grown, estimate) << robot << ": the run grew the peak by " << grown
                               << " bytes; the estimate is " << estimate;
    EXPECT_GT(grown, estimate / 20.0) << robot << ": the estimate " << estimate
                                      << " is far above the " << grown << " bytes held";
  }
}

TEST(DesignService, PauseHoldsEveryAlgorithmAndChangesNothing) {
  for (Algorithm a : kAllAlgorithms) {
    SCOPED_TRACE(std::string(algorithmName(a)));
    const DesignJob job = smallJob(a);
    int whilePaused = -1;
    const DesignRun paused = runPausedOnce(job, whilePaused);
    EXPECT_EQ(whilePaused, 0) << "a paused run went on";
    DesignService straight(job);
    const DesignRun once = straight.run();
    ASSERT_EQ(paused.history.size(), 4u);
    ASSERT_EQ(once.history.size(), 4u);
    EXPECT_FALSE(paused.stopped);
    EXPECT_EQ(paused.bestFitness, once.bestFitness);
    EXPECT_EQ(paused.bestDesign, once.bestDesign);
    EXPECT_EQ(paused.checkpoint.has_value(), canContinue(a));
  }
}

TEST(DesignService, StopEndsEveryAlgorithmKeepingItsFinishedGenerations) {
  for (Algorithm a : kAllAlgorithms) {
    SCOPED_TRACE(std::string(algorithmName(a)));
    DesignJob job = smallJob(a);
    job.settings.generations = 50;
    DesignService service(job);
    const auto start = std::chrono::steady_clock::now();
    const DesignRun run = service.run([&](const GenerationReport& r) {
      if (r.generation == 1) service.stop();
    });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(run.stopped);
    EXPECT_EQ(run.history.size(), 2u); // generations 0 and 1; the one after the stop is dropped
    EXPECT_EQ(run.bestDesign.size(), service.space().size());
    // Generous: 50 generations would take far longer than this on any machine.
    EXPECT_LT(seconds, 30.0);
    std::printf("%s: stopped after 2 of 50 generations in %.3f s\n",
                std::string(algorithmName(a)).c_str(), seconds);
  }
}

TEST(DesignService, SnapshotOfARunningEvoNormRunContinuesExactly) {
  DesignJob job = smallJob(Algorithm::EvoNorm);
  job.settings.generations = 6;
  DesignService service(job);
  std::optional<DesignRun> midway;
  const DesignRun full = service.run([&](const GenerationReport& r) {
    if (r.generation == 2) midway = service.snapshot();
  });
  ASSERT_TRUE(midway.has_value());
  EXPECT_TRUE(midway->stopped); // not finished when it was taken
  ASSERT_TRUE(midway->checkpoint.has_value());
  EXPECT_EQ(midway->history.size(), 3u);
  EXPECT_EQ(midway->settings.parameters.size(), static_cast<std::size_t>(service.space().size()));

  // Saved and read back, the snapshot continues to the same end as the uninterrupted run.
  const DesignRun stored = designRunFromJson(designRunToJson(*midway));
  DesignJob rest = job;
  rest.settings = stored.settings;
  rest.resume = stored.checkpoint;
  DesignService continued(rest);
  const DesignRun after = continued.run();
  ASSERT_EQ(after.history.size(), full.history.size());
  EXPECT_EQ(after.bestFitness, full.bestFitness);
  EXPECT_EQ(after.bestDesign, full.bestDesign);
  EXPECT_EQ(service.snapshot().bestDesign, full.bestDesign); // after the run: its result
}

TEST(DesignService, TheDesignedRobotHasAUniqueNameAndSaysWhereItComesFrom) {
  DesignJob job = smallJob(Algorithm::Cmaes);
  job.settings.generations = 2;
  DesignService service(job);
  const DesignRun run = service.run();
  std::vector<Robot> robots{job.templ};
  Robot first = designedRobot(run, job.templ, robots);
  EXPECT_EQ(first.name, "angular-3dof-designed");
  EXPECT_NE(first.description.find("CMA-ES"), std::string::npos);
  EXPECT_NE(first.description.find("seed 3"), std::string::npos);
  robots.push_back(first);
  EXPECT_EQ(designedRobot(run, job.templ, robots).name, "angular-3dof-designed-2");
  robots.push_back(designedRobot(run, job.templ, robots));
  EXPECT_EQ(designedRobot(run, job.templ, robots).name, "angular-3dof-designed-3");
  EXPECT_TRUE(compareMatrices(job.settings.space(job.templ).vectorOf(first), run.bestDesign, 0.0));
  EXPECT_THROW(designedRobot(DesignRun{}, job.templ, robots), std::invalid_argument);
  // Names and limits stay; meshes that fit the template's lengths do not.
  Robot withMesh = job.templ;
  withMesh.links[1].name = "upper_arm";
  withMesh.links[1].shapes.push_back(Shape{});
  withMesh.joints[0].velocityLimit = 2.0;
  const Robot designed = designedRobot(run, withMesh, robots);
  EXPECT_EQ(designed.links[1].name, "upper_arm");
  EXPECT_TRUE(designed.links[1].shapes.empty());
  EXPECT_EQ(designed.joints[0].velocityLimit, 2.0);
}

TEST(UniqueName, CountsFromTwoWithTheSeparator) {
  std::vector<Robot> robots(2);
  robots[0].name = "arm";
  robots[1].name = "arm-2";
  EXPECT_EQ(uniqueRobotName("arm", robots), "arm-3");
  EXPECT_EQ(uniqueRobotName("leg", robots), "leg");
  EXPECT_EQ(uniqueName("j", [](const std::string& n) { return n == "j"; }, "_"), "j_2");
}

TEST(WorkerPool, EveryItemOnceOnAnyThreadCountAndErrorsComeBack) {
  for (int threads : {1, 2, 5}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.size(), threadCount(threads));
    std::vector<int> hits(100, 0);
    std::vector<int> worker(100, -1);
    const std::function<void(int, int)> task = [&](int w, int i) {
      ++hits[static_cast<std::size_t>(i)];
      worker[static_cast<std::size_t>(i)] = w;
    };
    for (int round = 0; round < 3; ++round) // the same pool serves batch after batch
      EXPECT_TRUE(pool.run(100, task));
    for (int i = 0; i < 100; ++i) {
      EXPECT_EQ(hits[static_cast<std::size_t>(i)], 3);
      EXPECT_GE(worker[static_cast<std::size_t>(i)], 0);
      EXPECT_LT(worker[static_cast<std::size_t>(i)], threads);
    }
    const std::function<void(int, int)> failing = [](int, int i) {
      if (i == 17) throw std::runtime_error("item 17");
    };
    EXPECT_THROW(pool.run(40, failing), std::runtime_error);
    EXPECT_TRUE(pool.run(100, task)); // and the pool still works
  }
}

TEST(WorkerPool, AStopSkipsTheRestOfTheBatch) {
  WorkerPool pool(2);
  StopPause control;
  std::atomic<int> done{0};
  const std::function<void(int, int)> task = [&](int, int i) {
    ++done;
    if (i == 3) control.stop = true;
  };
  EXPECT_FALSE(pool.run(1000, task, &control));
  EXPECT_LT(done.load(), 1000);
  control.stop = false;
  done = 0;
  EXPECT_TRUE(pool.run(10, [&](int, int) { ++done; }, &control));
  EXPECT_EQ(done.load(), 10);
}

TEST(FitnessStatistics, BestIsTheFirstLowestAndNaNIsWorst) {
  const std::vector<double> f{kNaN, 3.0, 1.0, kInf, 1.0};
  const FitnessStatistics s = fitnessStatistics(f);
  EXPECT_EQ(s.best, 2);
  EXPECT_EQ(s.finite, 3);
  EXPECT_DOUBLE_EQ(s.mean, 5.0 / 3.0);
  const double var = (9.0 + 1.0 + 1.0) / 3.0 - s.mean * s.mean;
  EXPECT_DOUBLE_EQ(s.spread, std::sqrt(var));
  const std::vector<double> none{kNaN, kInf};
  const FitnessStatistics n = fitnessStatistics(none);
  EXPECT_EQ(n.best, 1); // +inf beats NaN
  EXPECT_TRUE(std::isnan(n.mean));
  EXPECT_EQ(fitnessStatistics(std::vector<double>{}).best, -1);
}

TEST(BetterThan, OneRuleForTiesUndefinedAndDirections) {
  EXPECT_TRUE(isBetter(Better::Lower, 1.0, 2.0));
  EXPECT_FALSE(isBetter(Better::Higher, 1.0, 2.0));
  // Equal up to 1e-9 relative: a tie, and a tie is not better (either way).
  EXPECT_FALSE(isBetter(Better::Lower, 1.0, 1.0 + 5e-10));
  EXPECT_FALSE(isBetter(Better::Higher, 1.0 + 5e-10, 1.0));
  // Just beyond the tolerance it is better.
  EXPECT_TRUE(isBetter(Better::Lower, 1.0, 1.0 + 2e-9));
  EXPECT_TRUE(tiesWith(kInf, kInf));
  EXPECT_FALSE(tiesWith(kInf, 1e308));
  EXPECT_TRUE(isBetter(Better::Lower, 1e308, kInf));
  EXPECT_FALSE(isBetter(Better::Lower, kNaN, 1.0));
  EXPECT_TRUE(isBetter(Better::Lower, kInf, kNaN)); // anything defined beats NaN
  EXPECT_TRUE(isBetter(Index::KM, 2.0, 1.0));
  EXPECT_TRUE(isBetter(Index::CN, 1.0, 2.0));
  // MetDisc follows the same rule: a tie with the best so far is penalised.
  EXPECT_EQ(metDisc(0.5, Better::Lower, 1.0, 1.0 + 5e-10), 0.5);
  EXPECT_EQ(metDisc(0.5, Better::Lower, 1.0 + 2e-9, 1.0), 0.0);
}

TEST(RpyRates, TheInverseInvertsAndIsRegularisedOnlyWhenAsked) {
  for (double pitch : {-1.2, 0.0, 0.3, 1.5}) {
    const Eigen::Vector3d rpy(0.4, pitch, -0.7);
    EXPECT_TRUE(compareMatrices(rpyRateMatrix(rpy) * rpyRateMatrixInverse(rpy),
                                Eigen::Matrix3d::Identity(), 1e-12));
  }
  const Eigen::Vector3d gimbal(0.0, M_PI / 2, 0.0);
  const Eigen::Matrix3d regularised = rpyRateMatrixInverse(gimbal, 1e-6);
  EXPECT_TRUE(regularised.allFinite());
  EXPECT_NEAR(std::abs(regularised(0, 0)), 1e6, 1.0);
}

TEST(DesignJson, NonFiniteNumbersAreNullAndReadBack) {
  DesignRun run;
  run.settings.templateRobot = "arm";
  run.bestFitness = kInf;
  run.best.qep = kInf;
  run.best.indices = {kInf, 0.5, kNaN, 0.1, kNaN, 0.2};
  GenerationReport r;
  r.bestFitness = kInf;
  r.meanFitness = kNaN;
  r.spread = kNaN;
  r.best = run.best;
  run.history.push_back(r);
  const std::string text = designRunToJson(run);
  EXPECT_EQ(text.find("\"inf\""), std::string::npos);
  EXPECT_EQ(text.find("\"nan\""), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_TRUE(j.at("best_fitness").is_null());
  EXPECT_TRUE(j.at("best").at("indices").at("FM").is_null());
  const DesignRun back = designRunFromJson(text);
  EXPECT_EQ(back.bestFitness, kInf); // a fitness: null is +inf
  EXPECT_EQ(back.best.qep, kInf);
  EXPECT_TRUE(std::isnan(back.best.indices[2])); // an index value: null is undefined
  EXPECT_EQ(back.best.indices[1], 0.5);
  EXPECT_TRUE(std::isnan(back.history.at(0).meanFitness));
  // Older files wrote strings; they still read.
  const DesignRun old = designRunFromJson(
      R"({"best_fitness": "inf", "best": {"qep": "inf", "reached": 0, "indices": )"
      R"(["nan", "nan", "nan", "nan", "nan", "-inf"]}})");
  EXPECT_EQ(old.bestFitness, kInf);
  EXPECT_EQ(old.best.indices[5], -kInf);
}

TEST(DesignJson, TheSectionIsReadStrictlyWithItsPath) {
  auto message = [](const std::string& text) {
    try {
      designRunFromJson(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"populaton": 20})").rfind("design.populaton: unknown key 'populaton'", 0), 0u)
      << message(R"({"populaton": 20})");
  EXPECT_EQ(message(R"({"population": 1})").rfind("design.population:", 0), 0u);
  EXPECT_EQ(message(R"({"population": 2.5})").rfind("design.population:", 0), 0u);
  EXPECT_EQ(message(R"({"seed": -1})").rfind("design.seed:", 0), 0u);
  EXPECT_EQ(message(R"({"indices": [{"index": "KM", "better": "up"}]})")
                .rfind("design.indices[0].better:", 0),
            0u);
  EXPECT_EQ(message(R"({"indices": [{"index": "KM", "wieght": 2}]})")
                .rfind("design.indices[0].wieght: unknown key", 0),
            0u);
  EXPECT_EQ(message(R"({"parameters": [{"name": "b2", "lower": 0, "upper": 1}]})")
                .rfind("design.parameters[0]: 'b2' is not a design quantity", 0),
            0u);
  EXPECT_EQ(message(R"({"algorithm": "nsga2", "checkpoint": {}})")
                .rfind("design.checkpoint: only EvoNorm runs have a checkpoint", 0),
            0u);
  EXPECT_EQ(message(R"({"template": "arm"})"), "no error");
}

TEST(DesignJson, AProjectWithABadDesignSectionIsRefusedWithTheFileAndPath) {
  std::string text = readText(resource("examples/thesis-plate.json"));
  const auto close = text.rfind('}');
  text = text.substr(0, close) + R"(, "design": {"template": "angular-3dof", "generations": 0}})";
  try {
    parseProject(text, "plate.json");
    FAIL() << "the bad design section was accepted";
  } catch (const ProjectError& e) {
    EXPECT_EQ(e.where(), "plate.json");
    EXPECT_EQ(e.path(), "design.generations");
  }
  // A good one is typed in the project and written back.
  text = readText(resource("examples/thesis-plate.json"));
  text = text.substr(0, text.rfind('}')) + R"(, "design": {"template": "angular-3dof"}})";
  const Project p = parseProject(text, "plate.json");
  ASSERT_FALSE(p.designs.empty());
  EXPECT_EQ(p.designs.back().settings.templateRobot, "angular-3dof");
  EXPECT_TRUE(p.extra.empty());
  EXPECT_EQ(parseProject(serializeProject(p)).designs.size(), 1u);
}

} // namespace
} // namespace ms::test

namespace ms::test {
namespace {

TEST(WeightedFitness, EveryScalarAlgorithmFindsTheIsotropicPlanar2R) {
  // A planar 2R arm with l2 = 1 m on one waypoint at distance 1 m: reaching it fixes
  // cos q2 = -l1 / 2, and CN = 1 exactly when l1 = sqrt(2) l2 (q2 = 135 deg). The weighted
  // fitness on CN alone leads there; the thesis fitness cannot (every design reaches the
  // waypoint, so its fe is 0 for all). CMA-ES used to run the thesis fitness whatever was asked.
  DesignJob job;
  for (double l : {1.0, 1.0}) {
    Joint j;
    j.a = l;
    job.templ.joints.push_back(j);
    Link link;
    link.mass = 1.0;
    link.com = Eigen::Vector3d(-l / 2, 0, 0);
    link.inertia = Eigen::Vector3d(0, l * l / 12, l * l / 12).asDiagonal();
    job.templ.links.push_back(link);
  }
  job.templ.name = "planar";
  Waypoint w;
  w.position = Eigen::Vector3d(std::sqrt(0.5), std::sqrt(0.5), 0.0);
  w.constrained = ComponentMask();
  w.constrained.set(ComponentMask::X);
  w.constrained.set(ComponentMask::Y);
  job.task.waypoints.push_back(w);
  job.threads = 2;
  job.settings.templateRobot = "planar";
  job.settings.parameters = {{0, DesignQuantity::A, 0.2, 1.9}};
  job.settings.fitness = FitnessForm::Weighted;
  job.settings.useIndex = {true, false, false, false, false, false};
  job.settings.seed = 5;
  for (Algorithm a : {Algorithm::EvoNorm, Algorithm::Cmaes}) {
    SCOPED_TRACE(std::string(algorithmName(a)));
    job.settings.algorithm = a;
    job.settings.population = 16;
    job.settings.generations = 40;
    DesignService service(job);
    const DesignRun run = service.run();
    ASSERT_EQ(run.bestDesign.size(), 1);
    EXPECT_NEAR(run.bestDesign(0), std::sqrt(2.0), 1e-2);
    EXPECT_NEAR(run.best.indices[0], 1.0, 1e-3); // CN of the best design
  }
}

} // namespace
} // namespace ms::test

namespace ms::test {
namespace {

TEST(DesignHistory, KeepsOnlyTheLastParetoFront) {
  DesignJob job = smallJob(Algorithm::Nsga2);
  job.settings.generations = 6;
  DesignService service(job);
  std::size_t frontsSeen = 0;
  const DesignRun run = service.run([&](const GenerationReport& r) {
    frontsSeen += r.pareto.empty() ? 0 : 1; // every report still carries its front
  });
  EXPECT_EQ(frontsSeen, 6u);
  ASSERT_EQ(run.history.size(), 6u);
  for (std::size_t g = 0; g + 1 < run.history.size(); ++g)
    EXPECT_TRUE(run.history[g].pareto.empty()) << g;
  EXPECT_FALSE(run.history.back().pareto.empty());
  EXPECT_EQ(run.pareto.size(), run.history.back().pareto.size());
  for (std::size_t g = 0; g + 1 < service.snapshot().history.size(); ++g)
    EXPECT_TRUE(service.snapshot().history[g].pareto.empty());
}

TEST(DesignHistory, ALongRunKeepsABoundedHistoryAndContinuesExactly) {
  DesignJob job = smallJob(Algorithm::EvoNorm, 1);
  job.settings.population = 2;
  job.settings.generations = static_cast<int>(kMaxHistoryKept) + 100;
  const DesignRun first = DesignService(job).run();
  EXPECT_EQ(generationsRun(first.history), job.settings.generations);
  EXPECT_LE(first.history.size(), kMaxHistoryKept);
  EXPECT_EQ(first.history.front().generation, 0);
  EXPECT_EQ(first.history[1].generation, 2); // every second generation kept
  ASSERT_TRUE(first.checkpoint.has_value());
  EXPECT_LE(first.checkpoint->evonorm.history.size(), kMaxHistoryKept);

  // Through the file and continued, it is the run that went on without a stop: the same
  // generations kept, with the same values.
  DesignJob longer = job;
  longer.settings.generations += 300;
  const DesignRun whole = DesignService(longer).run();
  const DesignRun stored = designRunFromJson(designRunToJson(first));
  longer.resume = stored.checkpoint;
  const DesignRun continued = DesignService(longer).run();
  ASSERT_EQ(continued.history.size(), whole.history.size());
  for (std::size_t i = 0; i < whole.history.size(); ++i) {
    EXPECT_EQ(continued.history[i].generation, whole.history[i].generation) << i;
    EXPECT_EQ(continued.history[i].bestFitness, whole.history[i].bestFitness) << i;
  }
  EXPECT_EQ(continued.bestDesign, whole.bestDesign);
  EXPECT_EQ(continued.checkpoint->evonorm.history.size(), whole.checkpoint->evonorm.history.size());

  // A checkpoint whose reports do not go forward is refused with the report's path.
  DesignJob bad = longer;
  bad.resume->history[5].generation = bad.resume->history[4].generation;
  const std::vector<Problem> problems = validate(bad);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].code, ProblemCode::BadCheckpoint);
  EXPECT_EQ(problems[0].path, "checkpoint.history[5].generation");
}

} // namespace
} // namespace ms::test

namespace ms::test {
namespace {

TEST(DesignJson, AProjectKeepsEveryRunInOrderAndReadsTheOlderSingleSection) {
  const std::string plate = readText(resource("examples/thesis-plate.json"));
  const std::string open = plate.substr(0, plate.rfind('}'));
  const Project p = parseProject(
      open + R"(, "designs": [{"template": "angular-3dof", "seed": 7},
                              {"template": "angular-3dof", "algorithm": "nsga2", "seed": 8}]})",
      "plate.json");
  ASSERT_EQ(p.designs.size(), 2u);
  EXPECT_EQ(p.designs[0].settings.seed, 7u);
  EXPECT_EQ(p.designs[1].settings.algorithm, Algorithm::Nsga2);
  EXPECT_TRUE(p.extra.empty());
  const Project again = parseProject(serializeProject(p));
  ASSERT_EQ(again.designs.size(), 2u);
  EXPECT_EQ(again.designs[0].settings.seed, 7u);
  EXPECT_EQ(again.designs[1].settings.seed, 8u);
  EXPECT_EQ(serializeProject(again).find("\"design\":"), std::string::npos);

  // A bad value is named by its run's index.
  try {
    parseProject(open + R"(, "designs": [{"template": "a"}, {"template": "a", "population": 1}]})",
                 "plate.json");
    FAIL() << "the bad second run was accepted";
  } catch (const ProjectError& e) {
    EXPECT_EQ(e.path(), "designs[1].population");
  }
  // Both forms at once are ambiguous, not merged.
  try {
    parseProject(open + R"(, "design": {"template": "a"}, "designs": []})", "plate.json");
    FAIL() << "design and designs together were accepted";
  } catch (const ProjectError& e) {
    EXPECT_EQ(e.path(), "design");
  }
}

} // namespace
} // namespace ms::test
