// Design campaigns: the campaign file's expansion and its errors, the campaign folder's jobs
// (skip, lock, resume, isolated failure), and the merge (best values, the union of Pareto
// fronts), each against what can be worked out by hand.

#include "campaign/campaign_merge.hpp"
#include "design/design_service.hpp"
#include "io/design_json.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <sys/file.h>
#include <thread>
#include <unistd.h>

namespace ms {
namespace {
namespace fs = std::filesystem;

/// A fresh folder for one test.
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("ms-campaign-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// A campaign file over the bundled plate project (robots angular-3dof, scara-4dof,
/// angular-6dof), with `body` after its name and project.
std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string campaignText(const std::string& body) {
  return R"({"campaign": "study", "project": ")" + test::resource("examples/thesis-plate.json") +
         "\", " + body + "}";
}

CampaignPlan parse(const std::string& body) { return parseCampaign(campaignText(body), "."); }

std::string errorOf(const std::string& body) {
  try {
    parse(body);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

std::string label(const CampaignJob& job, const std::string& axis) {
  for (const auto& [a, v] : job.labels)
    if (a == axis) return v;
  return "";
}

TEST(CampaignFile, TheAxesExpandAsTheirProductWithTheSeedsVaryingFastest) {
  const CampaignPlan plan =
      parse(R"("threads": 2, "settings": {"population": 8, "generations": 2},
               "axes": {"seed": {"first": 4, "count": 3}, "algorithm": ["evonorm", "nsga2"],
                        "robot": ["angular-3dof", "scara-4dof"]})");
  EXPECT_EQ(plan.name, "study");
  EXPECT_EQ(plan.threads, 2);
  ASSERT_EQ(plan.jobs.size(), 12u); // 2 robots x 2 algorithms x 3 seeds
  EXPECT_EQ(plan.jobs[0].name, "0000-angular-3dof-evonorm-s4");
  EXPECT_EQ(plan.jobs[1].name, "0001-angular-3dof-evonorm-s5");
  EXPECT_EQ(plan.jobs[3].name, "0003-angular-3dof-nsga2-s4");
  EXPECT_EQ(plan.jobs[11].name, "0011-scara-4dof-nsga2-s6");
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
    const CampaignJob& job = plan.jobs[i];
    EXPECT_EQ(job.index, i);
    ASSERT_EQ(job.input.robots.size(), 1u);
    ASSERT_EQ(job.input.designs.size(), 1u);
    const DesignSettings& s = job.input.designs[0].settings;
    EXPECT_EQ(job.input.robots[0].name, label(job, "robot"));
    EXPECT_EQ(s.templateRobot, label(job, "robot"));
    EXPECT_EQ(std::string(algorithmName(s.algorithm)), label(job, "algorithm"));
    EXPECT_EQ(s.seed, 4 + i % 3);
    EXPECT_EQ(s.population, 8);
    EXPECT_EQ(s.generations, 2);
    EXPECT_EQ(label(job, "task"), "project");
    EXPECT_EQ(job.input.task.waypoints.size(), 5u);
  }
}

TEST(CampaignFile, ListedRunsVariantsAndTasks) {
  const fs::path dir = freshDir("tasks");
  // A second task: the plate's first two waypoints only.
  Project p = loadProject(test::resource("examples/thesis-plate.json"));
  p.task.waypoints.resize(2);
  saveProject(p, dir / "two.json");
  const CampaignPlan plan = parseCampaign(
      campaignText(R"("tasks": {"two": "two.json"},
        "settings": {"population": 6, "generations": 2, "template": "scara-4dof"},
        "variants": {"short": {"generations": 1,
                               "parameters": [{"name": "a2", "lower": 0.1, "upper": 0.5}]}},
        "runs": [{"seed": 3}, {"task": "two", "variant": "short", "fitness": "weighted"}])"),
      dir);
  ASSERT_EQ(plan.jobs.size(), 2u);
  EXPECT_EQ(plan.jobs[0].name, "0000-project-base-thesis-g2-s3"); // what varies
  EXPECT_EQ(plan.jobs[1].name, "0001-two-short-weighted-g1-s1");
  const DesignSettings& a = plan.jobs[0].input.designs[0].settings;
  const DesignSettings& b = plan.jobs[1].input.designs[0].settings;
  EXPECT_EQ(a.templateRobot, "scara-4dof");
  EXPECT_EQ(a.seed, 3u);
  EXPECT_EQ(a.generations, 2);
  EXPECT_TRUE(a.parameters.empty()); // the template's default space
  EXPECT_EQ(plan.jobs[0].input.task.waypoints.size(), 5u);
  EXPECT_EQ(b.generations, 1);
  EXPECT_EQ(b.population, 6);
  ASSERT_EQ(b.parameters.size(), 1u);
  EXPECT_EQ(b.parameters[0].upper, 0.5);
  EXPECT_EQ(b.fitness, FitnessForm::Weighted);
  EXPECT_EQ(plan.jobs[1].input.task.waypoints.size(), 2u);
}

TEST(CampaignFile, ErrorsNameWhereTheyAre) {
  EXPECT_NE(errorOf(R"("axes": {"seed": [1, -2]})").find("axes.seed[1]"), std::string::npos)
      << errorOf(R"("axes": {"seed": [1, -2]})");
  EXPECT_NE(errorOf(R"("axes": {"robot": ["nope"]})").find("no robot \"nope\""), std::string::npos);
  EXPECT_NE(errorOf(R"("axes": {"colour": ["red"]})").find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"("axes": {"seed": [1, 1]})").find("twice"), std::string::npos);
  EXPECT_NE(errorOf(R"("axes": {"seed": []})").find("at least one value"), std::string::npos);
  // Seeds from "first" on: the last must be a seed too (2^64 - 1 and a count of 2 wrapped to 0).
  EXPECT_NE(errorOf(R"("axes": {"seed": {"first": 18446744073709551615, "count": 2}})")
                .find("go beyond the largest seed"),
            std::string::npos)
      << errorOf(R"("axes": {"seed": {"first": 18446744073709551615, "count": 2}})");
  EXPECT_EQ(errorOf(R"("axes": {"seed": {"first": 18446744073709551614, "count": 2}})")
                .find("go beyond"),
            std::string::npos);
  EXPECT_NE(errorOf(R"("axes": {"variant": ["x"]})").find("no variant \"x\""), std::string::npos);
  EXPECT_NE(errorOf(R"("variants": {"v": {"population": 1}})").find("variants.v.population"),
            std::string::npos)
      << errorOf(R"("variants": {"v": {"population": 1}})");
  EXPECT_NE(errorOf(R"("settings": {"algorithm": "simplex"})").find("settings.algorithm"),
            std::string::npos);
  EXPECT_NE(errorOf(R"("runs": [{"seed": 1, "colour": 2}])").find("runs[0].colour"),
            std::string::npos);
  EXPECT_NE(errorOf(R"("axes": {"seed": {"count": 200000}})").find("200000"), std::string::npos);
  // At most 10000 jobs: 2 x 5001 is one product too many; 2 x 5000 is planned.
  EXPECT_NE(errorOf(R"("axes": {"algorithm": ["evonorm", "nsga2"], "seed": {"count": 5001}})")
                .find("more than 10000 runs"),
            std::string::npos);
  EXPECT_EQ(parse(R"("axes": {"algorithm": ["evonorm", "nsga2"], "seed": {"count": 5000}})")
                .jobs.size(),
            kMaxCampaignJobs);
  // A problem of the design run itself names the job it is in: CMA-ES cannot take choices.
  const std::string job = errorOf(
      R"("settings": {"structure": {"choices": [{"name": "type2", "values": ["revolute", "prismatic"]}]}},
         "axes": {"algorithm": ["evonorm", "cmaes"]})");
  EXPECT_NE(job.find("jobs[1] 0001-cmaes"), std::string::npos) << job;
  EXPECT_EQ(job.find("jobs[0]"), std::string::npos) << job;
  EXPECT_NE(errorOf(R"("campaign": "again")").find("appears twice"), std::string::npos);
  try {
    parseCampaign(R"({"campaign": "a b", "project": "x.json"})", ".");
    ADD_FAILURE() << "a name with a space is refused";
  } catch (const ProjectError& e) {
    EXPECT_EQ(e.path(), "campaign");
  }
  EXPECT_NE(errorOf(R"("threads": 0)").find("threads"), std::string::npos);
}

TEST(CampaignFile, TheManifestRoundTrips) {
  const CampaignPlan plan = parse(R"("axes": {"seed": [1, 2, 3]})");
  const CampaignPlan back = manifestFromJson(manifestToJson(plan), "manifest.json");
  EXPECT_EQ(back.name, plan.name);
  EXPECT_EQ(back.threads, plan.threads);
  ASSERT_EQ(back.jobs.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.jobs[i].name, plan.jobs[i].name);
    EXPECT_EQ(back.jobs[i].labels, plan.jobs[i].labels);
  }
}

/// A planned campaign of `body` in a fresh folder.
std::pair<fs::path, CampaignPlan> planned(const std::string& name, const std::string& body) {
  const fs::path dir = freshDir(name) / "c";
  const std::string text = campaignText(body);
  writePlan(parseCampaign(text, "."), dir, text);
  return {dir, loadPlan(dir)};
}

TEST(CampaignFolder, AJobRunsOnceAndIsSkippedWhenFinished) {
  auto [dir, plan] = planned("once", R"("settings": {"population": 8, "generations": 3},
                                         "axes": {"seed": [1, 2]})");
  EXPECT_THROW(writePlan(plan, dir, "{}"), std::runtime_error); // never over a plan
  // Nor into a folder that holds something else; an empty one is fine.
  const fs::path other = dir.parent_path() / "other";
  fs::create_directories(other);
  std::ofstream(other / "notes.txt") << "mine";
  EXPECT_THROW(writePlan(plan, other, "{}"), std::runtime_error);
  EXPECT_EQ(std::distance(fs::directory_iterator(other), fs::directory_iterator()), 1);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.parent_path()), fs::directory_iterator()), 2)
      << "no partial plan is left beside them";
  const fs::path empty = dir.parent_path() / "empty";
  fs::create_directories(empty);
  EXPECT_NO_THROW(writePlan(plan, empty, "{}"));
  EXPECT_TRUE(fs::exists(empty / "manifest.json"));
  EXPECT_EQ(jobStatus(dir, plan.jobs[0]).state, JobState::Pending);
  std::string message;
  EXPECT_EQ(runJob(dir, plan, 0, {}, &message), JobOutcome::Finished) << message;
  const JobStatus s = jobStatus(dir, plan.jobs[0]);
  EXPECT_EQ(s.state, JobState::Finished);
  EXPECT_EQ(s.generationsDone, 3);
  EXPECT_EQ(s.evaluations, 24);
  ASSERT_TRUE(s.result && s.resultProject);
  EXPECT_NO_THROW(s.resultProject->robot(s.result->resultRobot));
  const auto written = fs::last_write_time(jobFolder(dir, plan.jobs[0]) / "result.json");
  EXPECT_EQ(runJob(dir, plan, 0), JobOutcome::AlreadyFinished);
  EXPECT_EQ(fs::last_write_time(jobFolder(dir, plan.jobs[0]) / "result.json"), written);
  EXPECT_EQ(jobStatus(dir, plan.jobs[1]).state, JobState::Pending);
  EXPECT_THROW(runJob(dir, plan, 2), std::out_of_range);
}

TEST(CampaignFolder, AJobAnotherProcessHoldsIsBusy) {
  auto [dir, plan] = planned("busy", R"("settings": {"population": 8, "generations": 2})");
  const fs::path lock = jobFolder(dir, plan.jobs[0]) / "lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  EXPECT_EQ(jobStatus(dir, plan.jobs[0]).state, JobState::Running);
  EXPECT_EQ(runJob(dir, plan, 0), JobOutcome::Busy);
  EXPECT_FALSE(fs::exists(jobFolder(dir, plan.jobs[0]) / "result.json"));
  ::close(fd); // as when the other process ends, however it ends
  EXPECT_EQ(jobStatus(dir, plan.jobs[0]).state, JobState::Pending);
  EXPECT_EQ(runJob(dir, plan, 0), JobOutcome::Finished);
}

TEST(CampaignFolder, TwoWorkersOnOneJobRunItOnce) {
  auto [dir, plan] = planned("race", R"("settings": {"population": 10, "generations": 40})");
  std::atomic<int> finished{0}, other{0}, failed{0};
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&, d = dir, p = plan] {
      const JobOutcome o = runJob(d, p, 0, {});
      (o == JobOutcome::Finished                                    ? finished
       : o == JobOutcome::Busy || o == JobOutcome::AlreadyFinished ? other
                                                                   : failed)++;
    });
  for (std::thread& t : workers)
    t.join();
  EXPECT_EQ(finished.load(), 1);
  EXPECT_EQ(other.load(), 3); // Busy while it ran, AlreadyFinished after
  EXPECT_EQ(failed.load(), 0);
  EXPECT_FALSE(fs::exists(jobFolder(dir, plan.jobs[0]) / "error.json"));
}

TEST(CampaignFolder, AStoppedJobContinuesFromItsCheckpointToTheSameResult) {
  auto [dir, plan] = planned("resume", R"("settings": {"population": 6, "generations": 600},
                                           "axes": {"algorithm": ["evonorm", "nsga2"]})");
  for (std::size_t index : {0u, 1u}) {
    SCOPED_TRACE(plan.jobs[index].name);
    const fs::path checkpoint = jobFolder(dir, plan.jobs[index]) / "checkpoint.json";
    // Stop the job once its first checkpoint is written (a checkpoint after every generation).
    std::atomic<DesignService*> service{nullptr};
    std::atomic<bool> over{false};
    std::thread stopper([&] {
      while (!over && !fs::exists(checkpoint))
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (DesignService* s = service.load()) s->stop();
    });
    JobOptions options;
    options.checkpointSeconds = 0.0;
    options.onService = [&](DesignService* s) {
      if (s) service = s;
    };
    const JobOutcome first = runJob(dir, plan, index, options);
    over = true;
    stopper.join();
    ASSERT_EQ(first, JobOutcome::Interrupted);
    const JobStatus stopped = jobStatus(dir, plan.jobs[index]);
    EXPECT_EQ(stopped.state, JobState::Interrupted);
    EXPECT_GT(stopped.generationsDone, 0);
    EXPECT_LT(stopped.generationsDone, 600);
    std::string message;
    ASSERT_EQ(runJob(dir, plan, index, {}, &message), JobOutcome::Finished);
    // EvoNorm continues; NSGA-II, which keeps no checkpoint, starts over: both repeat exactly.
    EXPECT_EQ(message.find("continued") != std::string::npos, index == 0) << message;
    EXPECT_FALSE(fs::exists(checkpoint));
    const JobStatus done = jobStatus(dir, plan.jobs[index]);
    ASSERT_TRUE(done.result);
    EXPECT_EQ(done.generationsDone, 600);
    const DesignRun again =
        designRunFromJson(designRunToJson(runJobInput(plan.jobs[index].input, 1)));
    const std::vector<std::string> d = resultDifferences(*done.result, again);
    EXPECT_TRUE(d.empty()) << d.front();
  }
}

TEST(CampaignFolder, AFailedJobIsReportedAndTheOthersRun) {
  auto [dir, plan0] = planned("fail", R"("settings": {"population": 8, "generations": 2},
                                          "axes": {"seed": [1, 2, 3]})");
  // Job 1's input is damaged after planning.
  std::ofstream(jobFolder(dir, plan0.jobs[1]) / "input.json") << "{\"robots\": [";
  const CampaignPlan plan = loadPlan(dir);
  std::vector<JobOutcome> outcomes;
  std::string message;
  for (std::size_t i = 0; i < 3; ++i)
    outcomes.push_back(runJob(dir, plan, i, {}, i == 1 ? &message : nullptr));
  EXPECT_EQ(outcomes[0], JobOutcome::Finished);
  EXPECT_EQ(outcomes[1], JobOutcome::Failed);
  EXPECT_EQ(outcomes[2], JobOutcome::Finished);
  EXPECT_NE(message.find("input.json"), std::string::npos) << message;
  const JobStatus s = jobStatus(dir, plan.jobs[1]);
  EXPECT_EQ(s.state, JobState::Failed);
  EXPECT_NE(s.message.find("input.json"), std::string::npos) << s.message;
  EXPECT_TRUE(fs::exists(jobFolder(dir, plan.jobs[1]) / "error.json"));
  const CampaignSummary summary = summarizeCampaign(dir, plan);
  EXPECT_EQ(summary.count(JobState::Finished), 2u);
  EXPECT_EQ(summary.count(JobState::Failed), 1u);
}

TEST(CampaignFolder, ADamagedCheckpointSaysWhichFileAndWhatToDo) {
  auto [dir, plan] = planned("badcheckpoint", R"("settings": {"population": 8, "generations": 3})");
  const fs::path checkpoint = jobFolder(dir, plan.jobs[0]) / "checkpoint.json";
  std::ofstream(checkpoint) << "{\"algorithm\": \"simplex\"}";
  std::string message;
  EXPECT_EQ(runJob(dir, plan, 0, {}, &message), JobOutcome::Failed);
  EXPECT_NE(message.find("checkpoint.json"), std::string::npos) << message;
  EXPECT_NE(message.find("remove the file to start the job over"), std::string::npos) << message;
  const JobStatus s = jobStatus(dir, plan.jobs[0]);
  EXPECT_EQ(s.state, JobState::Failed);
  EXPECT_NE(s.message.find("checkpoint.json"), std::string::npos) << s.message;
  fs::remove(checkpoint);
  EXPECT_EQ(runJob(dir, plan, 0), JobOutcome::Finished);
}

TEST(CampaignFolder, ADifferenceInAResultIsFound) {
  auto [dir, plan] = planned("differ", R"("settings": {"population": 8, "generations": 3})");
  const DesignRun a = runJobInput(plan.jobs[0].input, 1);
  EXPECT_TRUE(resultDifferences(a, runJobInput(plan.jobs[0].input, 2)).empty());
  DesignRun b = a;
  b.bestDesign(1) = std::nextafter(b.bestDesign(1), 1e9);
  const std::vector<std::string> d = resultDifferences(a, b);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].rfind("best_design[1]: ", 0), 0u) << d[0];
  b = a;
  b.history.back().bestFitness += 1.0;
  EXPECT_EQ(resultDifferences(a, b).size(), 1u);
  b = a;
  b.history.back().seconds += 1.0; // wall time is not the result
  EXPECT_TRUE(resultDifferences(a, b).empty());
}

/// A finished row for the merge tests.
CampaignRow row(const std::string& job, const std::string& fitnessForm, int reached, double qep,
                double fitness, PerIndex<double> indices) {
  CampaignRow r;
  r.job = job;
  r.labels = {{"fitness", fitnessForm}};
  r.state = JobState::Finished;
  r.reached = reached;
  r.waypoints = 3;
  r.qep = qep;
  r.fitness = fitness;
  r.indices = indices;
  return r;
}

TEST(CampaignMerge, TheBestOfEachColumnIsMarked) {
  CampaignSummary s;
  s.varying = {"fitness"};
  // CN, DI and CN_F lower is better; KM, FM, MSV, DM and 1/CN higher.
  s.rows.push_back(row("a", "thesis", 3, 0.5, 9.0, {2, 1, 1, 1, 1, 1, 1.5, 0.5}));
  s.rows.push_back(row("b", "thesis", 2, 0.1, 7.0, {1, 2, 1, 1, 1, 0.5, 1.2, 0.3}));
  s.rows.push_back(row("c", "weighted", 3, 0.2, 8.0, {3, 1, 3, 2, 2, 1, 2.0, 0.9}));
  CampaignRow pending;
  pending.job = "d";
  pending.labels = {{"fitness", "thesis"}};
  s.rows.push_back(pending);
  const std::string csv = summaryTable(s, TableFormat::Csv);
  std::istringstream lines(csv);
  std::string header, a, b, c, extra;
  std::getline(lines, header);
  std::getline(lines, a);
  std::getline(lines, b);
  std::getline(lines, c);
  EXPECT_FALSE(std::getline(lines, extra)) << "an unfinished job is not a row: " << extra;
  EXPECT_EQ(header, "job,fitness,reached,QEP,fitness,CN,KM,FM,MSV,DM,DI,CN_F,1/CN,best");
  // Most reached: a and c; least QEP: b; least fitness per form: b (thesis), c (weighted); the
  // indices only among a and c, which reach every waypoint (b reaches 2 of 3: its means are
  // over fewer waypoints), ties all marked.
  EXPECT_EQ(a.substr(a.rfind(',') + 1), "reached;CN;KM;DI;CN_F") << a;
  EXPECT_EQ(b.substr(b.rfind(',') + 1), "QEP;fitness") << b;
  EXPECT_EQ(c.substr(c.rfind(',') + 1), "reached;fitness;KM;FM;MSV;DM;DI;1/CN") << c;
  // Markdown: bold.
  EXPECT_NE(summaryTable(s, TableFormat::Markdown).find("| **0.1** |"), std::string::npos);
}

// Fitness values are compared only where they mean the same: NSGA-II's scalar is not EvoNorm's
// weighted score, nor is a weighted score with other weights; the designed parameters are
// columns; runs that differ only in their seed get means.
TEST(CampaignMerge, FitnessComparesLikeWithLikeAndSeedsHaveMeans) {
  const auto withRun = [](CampaignRow r, Algorithm algorithm, FitnessForm form, double weight,
                          const std::string& seed, std::vector<double> design) {
    DesignRun run;
    run.settings.algorithm = algorithm;
    run.settings.fitness = form;
    run.settings.weights.fill(weight);
    DesignParameter a2;
    a2.joint = 1;
    a2.quantity = DesignQuantity::A;
    DesignParameter mass3;
    mass3.joint = 2;
    mass3.quantity = DesignQuantity::Mass;
    run.settings.parameters = {a2, mass3};
    run.bestDesign = Eigen::Map<Eigen::VectorXd>(design.data(), static_cast<Eigen::Index>(design.size()));
    r.run = run;
    // As summarizeCampaign() fills them from the run.
    r.fitnessKind = fitnessKind(run.settings);
    r.designedValues = {{"a2", design[0]}, {"mass3", design[1]}};
    r.labels = {{"algorithm", std::string(algorithmName(algorithm))}, {"seed", seed}};
    return r;
  };
  CampaignSummary s;
  s.varying = {"algorithm", "seed"};
  const PerIndex<double> same{1, 1, 1, 1, 1, 1, 1, 1};
  s.rows.push_back(withRun(row("e1", "", 3, 0.1, -5.0, same), Algorithm::EvoNorm,
                           FitnessForm::Weighted, 1.0, "1", {0.5, 2.0}));
  s.rows.push_back(withRun(row("e2", "", 3, 0.3, -4.0, same), Algorithm::EvoNorm,
                           FitnessForm::Weighted, 1.0, "2", {0.7, 3.0}));
  s.rows.push_back(withRun(row("n1", "", 3, 0.2, 0.001, same), Algorithm::Nsga2,
                           FitnessForm::Weighted, 1.0, "1", {0.6, 2.5}));
  s.rows.push_back(withRun(row("w1", "", 3, 0.2, -9.0, same), Algorithm::EvoNorm,
                           FitnessForm::Weighted, 2.0, "1", {0.4, 1.0}));
  const std::vector<RowBests> bests = rowBests(s);
  EXPECT_TRUE(bests[0].fitness);  // the least of EvoNorm's weight-1 runs
  EXPECT_FALSE(bests[1].fitness);
  EXPECT_TRUE(bests[2].fitness);  // NSGA-II's own kind: not beaten by -5
  EXPECT_TRUE(bests[3].fitness);  // weight 2: its own meaning, not better than -5
  // The designed parameters are columns, in order.
  const std::string csv = summaryTable(s, TableFormat::Csv);
  std::istringstream lines(csv);
  std::string header, e1;
  std::getline(lines, header);
  std::getline(lines, e1);
  EXPECT_EQ(header.substr(0, header.find(",CN,")), "job,algorithm,seed,reached,QEP,fitness");
  EXPECT_NE(header.find(",1/CN,a2,mass3,best"), std::string::npos) << header;
  EXPECT_NE(e1.find(",0.5,2,"), std::string::npos) << e1;
  // Means over the seeds: EvoNorm's two runs (and its weight-2 run, one more: "mixed"
  // fitness), NSGA-II's one.
  ASSERT_TRUE(hasSeedMeans(s));
  const std::string means = seedMeansTable(s, TableFormat::Csv);
  std::istringstream m(means);
  std::string mh, evo, nsga;
  std::getline(m, mh);
  std::getline(m, evo);
  std::getline(m, nsga);
  EXPECT_EQ(mh, "algorithm,runs,reached all,QEP,fitness,CN,KM,FM,MSV,DM,DI,CN_F,1/CN");
  EXPECT_EQ(evo, "evonorm,3,3,0.2,mixed,1,1,1,1,1,1,1,1");
  EXPECT_EQ(nsga, "nsga2,1,1,0.2,0.001,1,1,1,1,1,1,1,1");
  s.rows.pop_back(); // without the weight-2 run, EvoNorm's fitness has a mean
  std::istringstream m2(seedMeansTable(s, TableFormat::Csv));
  std::getline(m2, mh);
  std::getline(m2, evo);
  EXPECT_EQ(evo, "evonorm,2,2,0.2,-4.5,1,1,1,1,1,1,1,1");
  // A run that misses a waypoint leaves the index means to those that reach every one.
  s.rows[1].reached = 2;
  s.rows[1].indices[0] = 7.0;
  std::istringstream m3(seedMeansTable(s, TableFormat::Csv));
  std::getline(m3, mh);
  std::getline(m3, evo);
  EXPECT_EQ(evo, "evonorm,2,1,0.2,-4.5,1,1,1,1,1,1,1,1"); // CN 7 of the 2-of-3 run left out
}

TEST(CampaignMerge, TheUnionOfParetoFrontsKeepsTheNonDominated) {
  // Two runs over the same objectives (QEP and CN): a's front (1, 2), (2, 1); b's (1.5, 1.5),
  // (3, 3). (3, 3) is dominated by (1.5, 1.5); the others dominate nothing.
  const auto run = [](std::vector<std::vector<double>> front) {
    DesignRun r;
    r.settings.algorithm = Algorithm::Nsga2;
    r.settings.useIndex = {true, false, false, false, false, false};
    for (auto& f : front) {
      ParetoPoint p;
      p.objectives = f;
      p.evaluation.qep = f[0];
      r.pareto.push_back(p);
    }
    return r;
  };
  CampaignSummary s;
  CampaignRow a = row("a", "thesis", 3, 0, 0, {}), b = row("b", "thesis", 3, 0, 0, {});
  a.run = run({{1, 2}, {2, 1}});
  b.run = run({{1.5, 1.5}, {3, 3}});
  // A run over other objectives is never compared with these.
  CampaignRow c = row("c", "thesis", 3, 0, 0, {});
  c.run = run({{0.1, 0.1}});
  c.run->settings.useIndex = {false, true, false, false, false, false};
  s.rows = {a, b, c};
  std::istringstream csv(paretoUnionCsv(s));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("job,point,objectives,f1,f2,qep", 0), 0u) << line;
  std::vector<std::string> flags;
  while (std::getline(csv, line))
    flags.push_back(line.substr(0, line.find(',')) + line.substr(line.rfind(',')));
  EXPECT_EQ(flags, (std::vector<std::string>{"a,1", "a,1", "b,1", "b,0", "c,1"}));
}

TEST(CampaignMerge, ASummaryIsWrittenAndReadBack) {
  auto [dir, plan] = planned("summary", R"("settings": {"population": 8, "generations": 2},
                                           "axes": {"robot": ["angular-3dof", "scara-4dof"]})");
  ASSERT_EQ(runJob(dir, plan, 1), JobOutcome::Finished);
  const CampaignSummary s = summarizeCampaign(dir, plan);
  EXPECT_EQ(s.varying, std::vector<std::string>{"robot"});
  const fs::path out = dir.parent_path() / "summary";
  writeSummary(s, out);
  for (const char* f : {"summary.csv", "summary.md", "summary.tex", "summary.txt", "summary.json",
                        "best-designs.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "pareto.csv")); // no NSGA-II run
  const Project best = loadProject(out / "best-designs.json");
  ASSERT_EQ(best.robots.size(), 1u);
  EXPECT_EQ(best.robots[0].name, plan.jobs[1].name);
  EXPECT_EQ(best.robots[0].dof(), 4);
  EXPECT_EQ(best.task.waypoints.size(), 5u);
  const CampaignSummary back = readSummary(out);
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[0].state, JobState::Pending);
  EXPECT_EQ(back.rows[1].state, JobState::Finished);
  EXPECT_EQ(back.rows[1].qep, s.rows[1].qep);
  EXPECT_EQ(back.rows[1].indices, s.rows[1].indices);
  ASSERT_TRUE(back.rows[1].designed);
  EXPECT_EQ(back.rows[1].designed->joints.size(), 4u);
  EXPECT_EQ(summaryTable(back, TableFormat::Csv), summaryTable(s, TableFormat::Csv));

  // A live view reads again only the jobs that were not finished.
  CampaignSummary live = s;
  ASSERT_EQ(runJob(dir, plan, 0), JobOutcome::Finished);
  EXPECT_EQ(refreshSummary(live, dir, plan), 1u);
  EXPECT_EQ(live.rows[0].state, JobState::Finished);
  EXPECT_EQ(live.rows[1].qep, s.rows[1].qep);
  EXPECT_EQ(refreshSummary(live, dir, plan), 0u);
}

// Two merges into one new folder: one wins and the other fails, and the folder holds the
// winner's summary whole (once in 12 tries it mixed two campaigns' files). A replacement
// replaces the whole summary: no file of the earlier one is left.
TEST(CampaignMerge, TwoMergesIntoOneFolderNeverMixAndAReplacementIsWhole) {
  auto [dir, plan] = planned("merge-race", R"("settings": {"population": 8, "generations": 2},
                                              "axes": {"robot": ["angular-3dof", "scara-4dof"]})");
  ASSERT_EQ(runJob(dir, plan, 1), JobOutcome::Finished);
  CampaignSummary a = summarizeCampaign(dir, plan);
  CampaignSummary b = a;
  b.campaign = "another";
  ASSERT_NE(summaryToJson(a), summaryToJson(b));
  for (int attempt = 0; attempt < 12; ++attempt) {
    const fs::path out = dir.parent_path() / ("race-" + std::to_string(attempt));
    fs::remove_all(out);
    std::atomic<int> failures{0};
    auto merge = [&](const CampaignSummary& s) {
      try {
        writeSummary(s, out);
      } catch (const std::exception&) {
        ++failures;
      }
    };
    std::thread first(merge, std::cref(a)), second(merge, std::cref(b));
    first.join();
    second.join();
    EXPECT_EQ(failures.load(), 1) << attempt;
    const std::string held = readText(out / "summary.json");
    EXPECT_TRUE(held == summaryToJson(a) || held == summaryToJson(b)) << attempt;
    const std::string csv = readText(out / "summary.csv");
    EXPECT_EQ(csv, summaryTable(held == summaryToJson(a) ? a : b, TableFormat::Csv)) << attempt;
    for (const fs::directory_entry& e : fs::directory_iterator(dir.parent_path()))
      EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
  }
  // Replacing: NoReplace refuses, Replace leaves no file of the earlier summary (a pareto.csv
  // the new one does not have is gone too).
  const fs::path out = dir.parent_path() / "race-0";
  std::ofstream(out / "pareto.csv") << "stale\n";
  EXPECT_THROW(writeSummary(a, out), FileExistsError);
  writeSummary(a, out, WriteMode::Replace);
  EXPECT_FALSE(fs::exists(out / "pareto.csv"));
  EXPECT_EQ(readText(out / "summary.json"), summaryToJson(a));
  // A folder of other files is not a summary to replace.
  const fs::path other = dir.parent_path() / "other";
  fs::create_directories(other);
  std::ofstream(other / "notes.txt") << "mine\n";
  EXPECT_THROW(writeSummary(a, other, WriteMode::Replace), std::runtime_error);
  EXPECT_TRUE(fs::exists(other / "notes.txt"));
  EXPECT_FALSE(fs::exists(other / "summary.json"));
}

} // namespace
} // namespace ms
