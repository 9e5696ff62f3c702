// manipulator-cli campaign end to end: plan, local workers, a SIGTERM in the middle and the
// resume after it, a failed job among good ones, the Slurm script (run as Slurm would run it),
// merge and verify.

#include "campaign/campaign_merge.hpp"
#include "io/project_file.hpp"

#include "cli_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using ms::test::Result;
using ms::test::run;
using ms::test::shell;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("ms-cli-campaign-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A campaign file in `dir` over the bundled plate project.
fs::path writeCampaign(const fs::path& dir, const std::string& body) {
  const fs::path file = dir / "campaign.json";
  std::ofstream(file) << R"({"campaign": "cli-study", "project": ")" << MS_RESOURCE_DIR
                      << "/examples/thesis-plate.json\", " << body << "}";
  return file;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(CliCampaign, PlanRunStatusMergeAndVerifyTheBundledExample) {
  const fs::path dir = freshDir("example") / "c", sum = dir.parent_path() / "summary";
  const std::string example = std::string(MS_RESOURCE_DIR) + "/examples/campaigns/plate-study.json";
  Result r = run("campaign plan '" + example + "' -o " + q(dir), true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("12 jobs"), std::string::npos) << r.out;
  EXPECT_NE(run("campaign plan '" + example + "' -o " + q(dir)).status, 0); // never over a plan
  r = run("campaign run " + q(dir) + " --jobs 2", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("12 of 12 jobs finished"), std::string::npos) << r.out;
  r = run("campaign run " + q(dir), true);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("12 finished before, 0 to run"), std::string::npos) << r.out;
  r = run("campaign status " + q(dir));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("12 jobs, 12 finished"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("designs per second per core"), std::string::npos) << r.out;

  r = run("campaign merge " + q(dir) + " -o " + q(sum), true);
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"summary.csv", "summary.md", "summary.tex", "summary.txt", "summary.json",
                        "pareto.csv", "best-designs.json"})
    EXPECT_TRUE(fs::exists(sum / f)) << f;
  const ms::Project best = ms::loadProject(sum / "best-designs.json");
  ASSERT_EQ(best.robots.size(), 12u);
  EXPECT_EQ(best.robots[0].name, "0000-angular-3dof-evonorm-s1");
  EXPECT_EQ(best.robots[11].name, "0011-scara-4dof-nsga2-s3");
  // One line per run and the header.
  const std::string csv = readAll(sum / "summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13) << csv;
  EXPECT_NE(run("campaign merge " + q(dir) + " -o " + q(sum)).status, 0); // needs --force
  EXPECT_EQ(run("campaign merge " + q(dir) + " -o " + q(sum) + " --force").status, 0);

  r = run("campaign verify " + q(dir) + " --sample 3");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("3 of 3 re-run jobs identical"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0000-angular-3dof-evonorm-s1: identical"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0011-scara-4dof-nsga2-s3: identical"), std::string::npos) << r.out;

  // A result changed by hand is found.
  const fs::path result = dir / "jobs" / "0000-angular-3dof-evonorm-s1" / "result.json";
  ms::Project p = ms::loadProject(result);
  p.designs[0].bestFitness *= 2.0;
  ms::saveProject(p, result);
  r = run("campaign verify " + q(dir) + " --sample 1");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("DIFFERENT"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("best_fitness"), std::string::npos) << r.out;
}

TEST(CliCampaign, ASigtermedCampaignContinuesToTheUninterruptedResult) {
  const fs::path base = freshDir("sigterm");
  const fs::path file = writeCampaign(base, R"("settings": {"population": 6, "generations": 150},
                                            "axes": {"algorithm": ["evonorm", "nsga2"],
                                                     "seed": [1, 2]})");
  const fs::path a = base / "a", b = base / "b";
  ASSERT_EQ(run("campaign plan " + q(file) + " -o " + q(a)).status, 0);
  ASSERT_EQ(run("campaign plan " + q(file) + " -o " + q(b)).status, 0);
  // Stopped once the first checkpoint is written (one after every generation).
  const Result stopped = shell("\"$CLI\" campaign run " + a.string() +
                               " --jobs 2 --checkpoint-every 0 > " + (base / "log").string() +
                               " 2>&1 & pid=$!; while ! ls " + a.string() +
                               "/jobs/*/checkpoint.json >/dev/null 2>&1; do sleep 0.01; done; "
                               "kill -TERM $pid; wait $pid; echo status=$?");
  EXPECT_NE(stopped.out.find("status=75"), std::string::npos) << stopped.out << readAll(base / "log");
  Result r = run("campaign status " + q(a));
  EXPECT_NE(r.out.find("interrupted"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("finished"), std::string::npos) << r.out; // each run takes seconds
  r = run("campaign run " + q(a) + " --jobs 2", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("4 of 4 jobs finished"), std::string::npos) << r.out;
  // An EvoNorm job that the signal stopped mid-run continued from its checkpoint. (A worker
  // signalled before its run began just runs again.)
  std::string logs;
  bool continued = false;
  for (const char* job : {"0000-evonorm-s1", "0001-evonorm-s2"}) {
    const std::string log = readAll(a / "jobs" / job / "log");
    logs += log;
    continued = continued || (log.find("stopped after") != std::string::npos &&
                              log.find("continued from generation") != std::string::npos);
  }
  EXPECT_TRUE(continued) << logs;
  // The same campaign, uninterrupted, merges to the same tables.
  ASSERT_EQ(run("campaign run " + q(b) + " --jobs 2").status, 0);
  ASSERT_EQ(run("campaign merge " + q(a) + " -o " + q(base / "sa")).status, 0);
  ASSERT_EQ(run("campaign merge " + q(b) + " -o " + q(base / "sb")).status, 0);
  for (const char* f : {"summary.csv", "summary.json", "pareto.csv", "best-designs.json"})
    EXPECT_EQ(readAll(base / "sa" / f), readAll(base / "sb" / f)) << f;
}

TEST(CliCampaign, AKilledJobContinuesFromItsLastCheckpoint) {
  // SIGKILL gives no chance to write anything: the job continues from the checkpoint it wrote
  // last, and its lock is free again.
  const fs::path base = freshDir("sigkill");
  const fs::path file = writeCampaign(base, R"("settings": {"population": 6, "generations": 400})");
  const fs::path dir = base / "c";
  ASSERT_EQ(run("campaign plan " + q(file) + " -o " + q(dir)).status, 0);
  const fs::path job = dir / "jobs" / "0000";
  const Result killed = shell("\"$CLI\" campaign job " + dir.string() +
                              " --index 0 --checkpoint-every 0 & pid=$!; while [ ! -s " +
                              (job / "checkpoint.json").string() +
                              " ]; do sleep 0.01; done; sleep 0.2; kill -KILL $pid; wait $pid; "
                              "echo status=$?");
  EXPECT_NE(killed.out.find("status=137"), std::string::npos) << killed.out;
  Result r = run("campaign status " + q(dir));
  EXPECT_NE(r.out.find("interrupted"), std::string::npos) << r.out;
  r = run("campaign job " + q(dir) + " --index 0", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("continued from generation"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(job / "checkpoint.json"));
  r = run("campaign verify " + q(dir) + " --sample 1");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("0000: identical"), std::string::npos) << r.out;
}

TEST(CliCampaign, TwoLocalRunsOnOneCampaignRunEachJobOnce) {
  const fs::path base = freshDir("twice");
  const fs::path file = writeCampaign(base, R"("settings": {"population": 10, "generations": 30},
                                            "axes": {"seed": {"first": 1, "count": 8}})");
  const fs::path dir = base / "c";
  ASSERT_EQ(run("campaign plan " + q(file) + " -o " + q(dir)).status, 0);
  const Result both = shell("\"$CLI\" campaign run " + dir.string() + " --jobs 1 > " +
                            (base / "a.log").string() + " 2>&1 & a=$!; \"$CLI\" campaign run " +
                            dir.string() + " --jobs 1 > " + (base / "b.log").string() +
                            " 2>&1 & b=$!; wait $a; echo a=$?; wait $b; echo b=$?");
  EXPECT_NE(both.out.find("a=0"), std::string::npos) << both.out << readAll(base / "a.log");
  EXPECT_NE(both.out.find("b=0"), std::string::npos) << both.out << readAll(base / "b.log");
  const Result r = run("campaign status " + q(dir));
  EXPECT_NE(r.out.find("8 jobs, 8 finished"), std::string::npos) << r.out;
  for (int i = 0; i < 8; ++i) {
    const std::string name = "000" + std::to_string(i) + "-s" + std::to_string(i + 1);
    const std::string log = readAll(dir / "jobs" / name / "log");
    std::size_t runs = 0;
    for (std::size_t at = log.find(name + ": finished\n"); at != std::string::npos;
         at = log.find(name + ": finished\n", at + 1))
      ++runs;
    EXPECT_EQ(runs, 1u) << name << ":\n" << log;
  }
}

TEST(CliCampaign, AFailedJobIsReportedAndDoesNotStopTheOthers) {
  const fs::path base = freshDir("failed");
  const fs::path file = writeCampaign(base, R"("settings": {"population": 6, "generations": 2},
                                            "axes": {"seed": [1, 2, 3]})");
  const fs::path dir = base / "c";
  ASSERT_EQ(run("campaign plan " + q(file) + " -o " + q(dir)).status, 0);
  std::ofstream(dir / "jobs" / "0001-s2" / "input.json") << "{ not json";
  Result r = run("campaign run " + q(dir), true);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("2 of 3 jobs finished, 1 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0001-s2: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("input.json"), std::string::npos) << r.out;
  r = run("campaign status " + q(dir));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("2 finished, 1 failed"), std::string::npos) << r.out;
  r = run("campaign merge " + q(dir) + " -o " + q(base / "s"), true);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("1 jobs are not finished"), std::string::npos) << r.out;
}

TEST(CliCampaign, TheSlurmScriptHasOneArrayTaskPerUnfinishedJob) {
  const fs::path base = freshDir("sbatch");
  const fs::path file = writeCampaign(base, R"("threads": 2,
                                            "settings": {"population": 6, "generations": 2},
                                            "axes": {"seed": [1, 2, 3, 4, 5]})");
  const fs::path dir = base / "c";
  ASSERT_EQ(run("campaign plan " + q(file) + " -o " + q(dir)).status, 0);
  ASSERT_EQ(run("campaign job " + q(dir) + " --index 1").status, 0);
  ASSERT_EQ(run("campaign job " + q(dir) + " --index 2").status, 0);
  EXPECT_EQ(run("campaign job " + q(dir) + " --index 5").status, 1); // no such job
  Result r = run("campaign slurm " + q(dir) + " --partition short --time 00:10:00 --max-running 2",
                 true);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string script = readAll(dir / "campaign.sbatch");
  for (const char* line : {"#SBATCH --array=0,3-4%2\n", "#SBATCH --cpus-per-task=2\n",
                           "#SBATCH --partition=short\n", "#SBATCH --time=00:10:00\n",
                           "#SBATCH --requeue\n", "--index \"$SLURM_ARRAY_TASK_ID\""})
    EXPECT_NE(script.find(line), std::string::npos) << line << " in\n" << script;
  EXPECT_EQ(shell("bash -n " + (dir / "campaign.sbatch").string() + " && echo ok").out, "ok\n");
  // As Slurm runs an array task: the script with its task id.
  r = shell("SLURM_ARRAY_TASK_ID=3 SLURM_CPUS_PER_TASK=1 bash " +
            (dir / "campaign.sbatch").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "jobs" / "0003-s4" / "result.json")) << r.out;
  r = run("campaign slurm " + q(dir), true);
  EXPECT_NE(readAll(dir / "campaign.sbatch").find("#SBATCH --array=0,4\n"), std::string::npos)
      << readAll(dir / "campaign.sbatch");
}

} // namespace
