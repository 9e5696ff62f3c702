// manipulator-cli's campaign verbs: many design runs planned from one campaign file, run on this
// machine's cores or as a Slurm job array, then merged and verified (core/campaign).

#include "cli_common.hpp"

#include "campaign/campaign_merge.hpp"
#include "design/design_service.hpp"
#include "io/design_json.hpp"
#include "io/read_file.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace ms::cli {
namespace fs = std::filesystem;
namespace {

// The exit statuses of `campaign job`, which `campaign run` reads from its workers.
constexpr int kJobFailed = 1;
constexpr int kJobBusy = 73;        // another process runs the job
constexpr int kJobInterrupted = 75; // stopped by a signal; its checkpoint is kept (EX_TEMPFAIL)

struct CampaignOptions {
  std::string file, dir, out, partition, time, cli, log;
  std::size_t index = 0;
  int jobs = 0, threads = 0, sample = 3, maxRunning = 0;
  double checkpointSeconds = 10.0;
  bool submit = false, force = false, quietIfBusy = false;
};

std::atomic<bool> g_stop{false};
std::atomic<DesignService*> g_service{nullptr};

extern "C" void onJobSignal(int) {
  g_stop = true;
  if (DesignService* s = g_service.load()) s->stop(); // atomic stores only
}

/// This program's own path, for the workers and the Slurm script.
std::string selfPath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("manipulator-cli") : p.string();
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int runPlan(const CampaignOptions& o) {
  CampaignPlan plan = readCampaign(o.file);
  std::string text = readFileLimited(o.file);
  writePlan(plan, o.out, text);
  std::cerr << "planned campaign '" << plan.name << "': " << plan.jobs.size() << " job"
            << (plan.jobs.size() == 1 ? "" : "s") << " of " << plan.threads << " thread"
            << (plan.threads == 1 ? "" : "s") << " in " << o.out << "\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(plan.jobs.size(), 5); ++i)
    std::cerr << "  " << plan.jobs[i].name << "\n";
  if (plan.jobs.size() > 5) std::cerr << "  ... " << plan.jobs.back().name << "\n";
  return 0;
}

int runJobVerb(const CampaignOptions& o) {
  // SIGTERM (Slurm's time limit, preemption, scancel), SIGINT and SIGHUP stop the run, which
  // keeps its checkpoint; the job continues from it when it runs again. Caught from the start,
  // so that a signal while the job loads stops it the same way.
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    std::signal(sig, onJobSignal);
  CampaignPlan plan = loadManifest(o.dir); // this job's input only: many jobs start at once
  if (o.index >= plan.jobs.size())
    throw std::invalid_argument("--index " + std::to_string(o.index) + ": the campaign has " +
                                std::to_string(plan.jobs.size()) + " jobs (0 to " +
                                std::to_string(plan.jobs.size() - 1) + ")");
  loadJobInput(o.dir, plan.jobs[o.index]);
  JobOptions options;
  options.threads = o.threads;
  options.checkpointSeconds = o.checkpointSeconds;
  options.onService = [](DesignService* s) {
    g_service = s;
    if (s && g_stop) s->stop();
  };
  // The job's log is written only by the process that holds the job's lock.
  options.onLocked = [&o] {
    if (o.log.empty()) return;
    const int fd = ::open(o.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) return; // the output stays where it was
    std::fflush(stdout);
    std::cerr.flush();
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
  };
  const std::string name = plan.jobs[o.index].name;
  options.onFinish = [&name](JobOutcome, const std::string& text) {
    std::cerr << name << ": " << text << std::endl; // into the log, while the lock is held
  };
  std::string message;
  const JobOutcome outcome = runJob(o.dir, plan, o.index, options, &message);
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    std::signal(sig, SIG_DFL);
  if (outcome == JobOutcome::Busy && !o.quietIfBusy) std::cerr << name << ": " << message << "\n";
  switch (outcome) {
  case JobOutcome::Finished:
  case JobOutcome::AlreadyFinished: return 0;
  case JobOutcome::Busy: return kJobBusy;
  case JobOutcome::Interrupted: return kJobInterrupted;
  case JobOutcome::Failed: return kJobFailed;
  }
  return kJobFailed;
}

/// Runs the unfinished jobs on this machine: `jobs` worker processes at a time, each a
/// `campaign job` of its own (so one job's crash is that job's failure only), its output in the
/// job's log. SIGINT/SIGTERM stop the workers, which keep their checkpoints.
int runLocal(const CampaignOptions& o) {
  const CampaignPlan plan = loadPlan(o.dir);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = o.jobs > 0 ? o.jobs : std::max(1, cores / std::max(1, plan.threads));
  const int threads = o.threads > 0 ? o.threads : plan.threads;
  std::vector<std::size_t> todo;
  std::size_t finishedBefore = 0;
  for (const CampaignJob& job : plan.jobs) {
    const JobStatus s = jobStatus(o.dir, job);
    if (s.state == JobState::Finished)
      ++finishedBefore;
    else
      todo.push_back(job.index);
  }
  std::cerr << "campaign '" << plan.name << "': " << plan.jobs.size() << " jobs, "
            << finishedBefore << " finished before, " << todo.size() << " to run on " << workers
            << " worker" << (workers == 1 ? "" : "s") << " of " << threads << " thread"
            << (threads == 1 ? "" : "s") << "\n";
  g_stop = false;
  // Without SA_RESTART, so that a signal ends the wait for a worker and is forwarded at once.
  struct sigaction action {};
  action.sa_handler = onJobSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    ::sigaction(sig, &action, nullptr);

  const std::string self = selfPath();
  std::map<pid_t, std::size_t> running;
  std::map<int, std::size_t> outcomes;
  std::vector<std::string> failures;
  std::size_t next = 0, done = 0;
  const auto start = std::chrono::steady_clock::now();
  bool forwarded = false;
  while (next < todo.size() || !running.empty()) {
    while (!g_stop && next < todo.size() && static_cast<int>(running.size()) < workers) {
      const CampaignJob& job = plan.jobs[todo[next++]];
      const std::string log = (jobFolder(o.dir, job) / "log").string();
      const std::vector<std::string> args{self,
                                          "campaign",
                                          "job",
                                          o.dir,
                                          "--index",
                                          std::to_string(job.index),
                                          "--threads",
                                          std::to_string(threads),
                                          "--checkpoint-every",
                                          std::to_string(o.checkpointSeconds),
                                          "--log",
                                          log,
                                          "--quiet-if-busy"};
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error("cannot start a worker: fork failed");
      if (pid == 0) {
        std::vector<char*> argv;
        for (const std::string& a : args)
          argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(self.c_str(), argv.data());
        std::_Exit(127);
      }
      running[pid] = job.index;
    }
    if (g_stop && !forwarded) {
      for (const auto& [pid, index] : running)
        ::kill(pid, SIGTERM);
      forwarded = true;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const CampaignJob& job = plan.jobs[it->second];
    running.erase(it);
    ++done;
    int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    // A worker the forwarded signal ended before it caught signals was stopped, not failed.
    if (forwarded && WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) code = kJobInterrupted;
    ++outcomes[code];
    const JobStatus s = jobStatus(o.dir, job);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string what = std::string(jobStateName(s.state));
    if (code == kJobBusy) what = "skipped: another process runs it";
    if (s.state == JobState::Failed || (code != 0 && code != kJobBusy && code != kJobInterrupted)) {
      const std::string message =
          s.message.empty() ? "exit status " + std::to_string(code) + " (see its log)" : s.message;
      what = "failed: " + message;
      failures.push_back(job.name + ": " + message);
    }
    std::cerr << "[" << done << "/" << todo.size() << " " << std::fixed;
    std::cerr.precision(1);
    std::cerr << elapsed << " s] " << job.name << " " << what << "\n";
    std::cerr.unsetf(std::ios::floatfield);
  }
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    std::signal(sig, SIG_DFL);

  std::size_t finished = 0, interrupted = 0, elsewhere = 0;
  long evaluated = 0; // by the jobs this run finished
  for (const CampaignJob& job : plan.jobs) {
    const JobStatus s = jobStatus(o.dir, job);
    finished += s.state == JobState::Finished;
    interrupted += s.state == JobState::Interrupted;
    elsewhere += s.state == JobState::Running; // another process holds its lock
    if (s.state == JobState::Finished &&
        std::find(todo.begin(), todo.end(), job.index) != todo.end())
      evaluated += s.evaluations;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int used = std::min(cores, workers * threads);
  if (evaluated > 0 && wall > 0.0)
    std::cerr << evaluated << " designs in " << formatNumber(wall, 3) << " s on " << used
              << " core" << (used == 1 ? "" : "s") << ": "
              << formatNumber(static_cast<double>(evaluated) / wall / used, 4)
              << " designs per second per core, with each job's start\n";
  std::cerr << finished << " of " << plan.jobs.size() << " jobs finished";
  if (elsewhere) std::cerr << ", " << elsewhere << " running in another process";
  if (interrupted) std::cerr << ", " << interrupted << " interrupted (run again to continue)";
  if (!failures.empty()) {
    std::cerr << ", " << failures.size() << " failed:\n";
    for (const std::string& f : failures)
      std::cerr << "  " << f << "\n";
  } else {
    std::cerr << "\n";
  }
  if (g_stop) return kJobInterrupted;
  return failures.empty() && finished + elsewhere == plan.jobs.size() ? 0 : 1;
}

/// "0-3,5,7-9": Slurm's --array list of the indices.
std::string arrayList(const std::vector<std::size_t>& indices) {
  std::string out;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1)
      ++j;
    out += (out.empty() ? "" : ",") + std::to_string(indices[i]) +
           (j > i ? "-" + std::to_string(indices[j]) : "");
    i = j + 1;
  }
  return out;
}

/// A check that the whole value matches `pattern` (ECMAScript), saying what it must be.
CLI::Validator matching(const char* pattern, const std::string& what) {
  return CLI::Validator(
      [re = std::regex(pattern), what](std::string& value) -> std::string {
        if (std::regex_match(value, re)) return {};
        std::string shown;
        for (const char c : value) // a control character shown, not obeyed
          shown += std::iscntrl(static_cast<unsigned char>(c)) ? std::string("\\x") +
                                                                     "0123456789abcdef"[(c >> 4) & 15] +
                                                                     "0123456789abcdef"[c & 15]
                                                               : std::string(1, c);
        return "must be " + what + ", not '" + shown + "'";
      },
      "");
}

int runSlurm(const CampaignOptions& o) {
  const CampaignPlan plan = loadPlan(o.dir);
  std::vector<std::size_t> todo;
  for (const CampaignJob& job : plan.jobs)
    if (jobStatus(o.dir, job).state != JobState::Finished) todo.push_back(job.index);
  if (todo.empty()) {
    std::cerr << "every job of campaign '" << plan.name << "' is finished; nothing to submit\n";
    return 0;
  }
  const fs::path dir = fs::absolute(o.dir).lexically_normal();
  const std::string cli = o.cli.empty() ? selfPath() : o.cli;
  // #SBATCH lines cannot quote: a path with white space would be cut there.
  if (dir.string().find_first_of(" \t\n") != std::string::npos)
    throw std::invalid_argument(dir.string() + ": Slurm's #SBATCH lines cannot hold a path with "
                                               "spaces; move the campaign folder");
  fs::create_directories(dir / "slurm");
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Campaign '" << plan.name << "': " << todo.size() << " of its " << plan.jobs.size()
    << " jobs as one Slurm job array, one array task per job.\n"
    << "# Written by 'manipulator-cli campaign slurm'; submit with: sbatch " << quoted((dir / "campaign.sbatch").string()) << "\n"
    << "# A task that is preempted or requeued continues from its checkpoint; a finished one exits at once.\n"
    << "#SBATCH --job-name=" << plan.name << "\n"
    << "#SBATCH --array=" << arrayList(todo) << (o.maxRunning > 0 ? "%" + std::to_string(o.maxRunning) : "") << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << plan.threads << "\n"
    << "#SBATCH --output=" << (dir / "slurm" / "%A_%a.out").string() << "\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --requeue\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time.empty()) s << "#SBATCH --time=" << o.time << "\n";
  s << "exec " << quoted(cli) << " campaign job " << quoted(dir.string())
    << " --index \"$SLURM_ARRAY_TASK_ID\" --threads \"${SLURM_CPUS_PER_TASK:-" << plan.threads
    << "}\"\n";
  const fs::path script = dir / "campaign.sbatch";
  writeFileAtomically(script, s.str());
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  std::cerr << "wrote " << script.string() << ": array " << arrayList(todo) << " ("
            << todo.size() << " jobs)\n";
  if (!o.submit) return 0;
  const std::string command = "sbatch --parsable " + quoted(script.string());
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run sbatch");
  std::string output;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe))
    output += buffer;
  const int status = ::pclose(pipe);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r'))
    output.pop_back();
  if (status != 0)
    throw std::runtime_error("sbatch failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             "): " + output);
  std::cout << output << "\n";
  std::cerr << "submitted Slurm job " << output << "\n";
  return 0;
}

int runStatus(const CampaignOptions& o) {
  const CampaignPlan plan = loadPlan(o.dir);
  const CampaignSummary s = summarizeCampaign(o.dir, plan);
  std::vector<std::vector<std::string>> rows;
  for (const CampaignRow& r : s.rows) {
    std::string detail = r.message;
    if (r.state == JobState::Finished)
      detail = std::to_string(r.reached) + "/" + std::to_string(r.waypoints) + " reached, fitness " +
               formatNumber(r.fitness, 4);
    rows.push_back({r.job, std::string(jobStateName(r.state)),
                    std::to_string(r.generationsDone) + "/" + std::to_string(r.generations),
                    formatNumber(r.seconds, 3), detail});
  }
  std::cout << plainTable({"job", "state", "generations", "seconds", "detail"}, rows,
                          TableFormat::Text, 2);
  std::cout << "campaign '" << plan.name << "': " << plan.jobs.size() << " jobs";
  for (JobState st : {JobState::Finished, JobState::Running, JobState::Interrupted,
                      JobState::Failed, JobState::Pending})
    if (s.count(st)) std::cout << ", " << s.count(st) << " " << jobStateName(st);
  std::cout << "\n";
  long evaluations = 0;
  double seconds = 0.0;
  for (const CampaignRow& r : s.rows)
    if (r.state == JobState::Finished) {
      evaluations += r.evaluations;
      seconds += r.seconds * plan.threads;
    }
  if (seconds > 0.0)
    std::cout << "throughput of the finished jobs: " << formatNumber(static_cast<double>(evaluations) / seconds, 4)
              << " designs per second per core (" << evaluations << " designs in "
              << formatNumber(seconds, 4) << " core-seconds)\n";
  return s.count(JobState::Failed) ? 1 : 0;
}

int runMerge(const CampaignOptions& o) {
  const CampaignPlan plan = loadPlan(o.dir);
  const CampaignSummary s = summarizeCampaign(o.dir, plan);
  writeSummary(s, o.out, outputMode(o.force));
  const std::size_t finished = s.count(JobState::Finished);
  std::cerr << "merged " << finished << " of " << plan.jobs.size() << " jobs of campaign '"
            << plan.name << "' into " << o.out
            << " (summary.csv, .md, .tex, .txt, .json, best-designs.json"
            << (fs::exists(fs::path(o.out) / "pareto.csv") ? ", pareto.csv" : "") << ")\n";
  if (finished < plan.jobs.size())
    std::cerr << "note: " << plan.jobs.size() - finished
              << " jobs are not finished and are not in the tables\n";
  std::cout << summaryTable(s, TableFormat::Text);
  return 0;
}

int runVerify(const CampaignOptions& o) {
  const CampaignPlan plan = loadPlan(o.dir);
  std::vector<std::size_t> finished;
  for (const CampaignJob& job : plan.jobs)
    if (jobStatus(o.dir, job).state == JobState::Finished) finished.push_back(job.index);
  if (finished.empty()) throw std::invalid_argument(o.dir + ": no job is finished yet");
  // Evenly spread over the finished jobs, the first and the last among them.
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, o.sample)),
                                              finished.size());
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < k; ++i)
    chosen.push_back(finished[k == 1 ? 0 : i * (finished.size() - 1) / (k - 1)]);
  std::size_t differ = 0;
  for (std::size_t index : chosen) {
    const CampaignJob& job = plan.jobs[index];
    const JobStatus stored = jobStatus(o.dir, job);
    const auto start = std::chrono::steady_clock::now();
    // Compared as stored: through the JSON the result file holds.
    const DesignRun again =
        designRunFromJson(designRunToJson(runJobInput(job.input, o.threads > 0 ? o.threads : plan.threads)));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::vector<std::string> d = resultDifferences(*stored.result, again);
    std::cout << job.name << ": " << (d.empty() ? "identical" : "DIFFERENT") << " ("
              << formatNumber(seconds, 3) << " s)\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(d.size(), 10); ++i)
      std::cout << "  " << d[i] << "\n";
    if (d.size() > 10) std::cout << "  ... " << d.size() - 10 << " more\n";
    differ += !d.empty();
  }
  std::cout << chosen.size() - differ << " of " << chosen.size() << " re-run jobs identical\n";
  return differ ? 1 : 0;
}

} // namespace

void addCampaignCommands(CLI::App& app) {
  static CampaignOptions o;
  CLI::App* campaign = app.add_subcommand(
      "campaign", "many design runs from one campaign file: plan, run here or on Slurm, merge");
  campaign->require_subcommand(1);

  CLI::App* plan = campaign->add_subcommand("plan", "expand a campaign file into job inputs");
  plan->add_option("campaign", o.file, "campaign file (JSON)")->required();
  plan->add_option("-o,--out", o.out, "the campaign folder to create")->required();
  plan->callback(verb([] { return runPlan(o); }));

  CLI::App* run = campaign->add_subcommand("run", "run the unfinished jobs on this machine");
  run->add_option("dir", o.dir, "campaign folder")->required();
  run->add_option("--jobs", o.jobs, "jobs at a time (default: cores / the plan's threads)")
      ->check(CLI::Range(1, 4096));
  run->add_option("--threads", o.threads, "threads of each job (default: the plan's)")
      ->check(CLI::Range(1, 1024));
  run->add_option("--checkpoint-every", o.checkpointSeconds,
                  "seconds between a job's checkpoints (default 10)")
      ->check(kNonNegative);
  run->callback(verb([] { return runLocal(o); }));

  CLI::App* job = campaign->add_subcommand(
      "job", "run one job (what a worker or a Slurm array task calls)");
  job->add_option("dir", o.dir, "campaign folder")->required();
  job->add_option("--index", o.index, "the job's index (0-based)")->required();
  job->add_option("--threads", o.threads, "threads (default: the plan's)")
      ->check(CLI::Range(1, 1024));
  job->add_option("--checkpoint-every", o.checkpointSeconds,
                  "seconds between checkpoints (default 10)")
      ->check(kNonNegative);
  job->add_option("--log", o.log,
                  "append the job's output to this file once the job is this process's");
  job->add_flag("--quiet-if-busy", o.quietIfBusy,
                "say nothing when another process runs the job (the caller reports it)");
  job->callback(verb([] { return runJobVerb(o); }));

  CLI::App* slurm = campaign->add_subcommand(
      "slurm", "write the sbatch job-array script of the unfinished jobs (and submit it)");
  slurm->add_option("dir", o.dir, "campaign folder (on a filesystem every node shares)")
      ->required();
  // Both are written into #SBATCH lines of a shell script: only what Slurm itself accepts.
  slurm->add_option("--partition", o.partition, "Slurm partition (or a comma-separated list)")
      ->check(matching(R"([A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*)",
                       "a partition name of letters, digits, '_', '-' and '.' (a list comma "
                       "separated)"));
  slurm->add_option("--time", o.time, "time limit of each array task, e.g. 01:00:00")
      ->check(matching(R"([0-9]+(-[0-9]+)?(:[0-9]+){0,2}|UNLIMITED|INFINITE|unlimited|infinite)",
                       "a Slurm time: MINUTES, MINUTES:SECONDS, HOURS:MINUTES:SECONDS, "
                       "DAYS-HOURS, DAYS-HOURS:MINUTES, DAYS-HOURS:MINUTES:SECONDS or UNLIMITED"));
  slurm->add_option("--max-running", o.maxRunning, "at most this many array tasks at once")
      ->check(CLI::Range(1, 1 << 20));
  slurm->add_option("--cli", o.cli, "manipulator-cli on the nodes (default: this one's path)");
  slurm->add_flag("--submit", o.submit, "submit the script with sbatch");
  slurm->callback(verb([] { return runSlurm(o); }));

  CLI::App* status = campaign->add_subcommand("status", "every job's state");
  status->add_option("dir", o.dir, "campaign folder")->required();
  status->callback(verb([] { return runStatus(o); }));

  CLI::App* merge = campaign->add_subcommand(
      "merge", "one comparison table, the union of Pareto fronts and a project of best designs");
  merge->add_option("dir", o.dir, "campaign folder")->required();
  merge->add_option("-o,--out", o.out, "summary folder")->required();
  merge->add_flag("--force", o.force, "replace an earlier summary in that folder");
  merge->callback(verb([] { return runMerge(o); }));

  CLI::App* verify = campaign->add_subcommand(
      "verify", "re-run some finished jobs and check their results are identical");
  verify->add_option("dir", o.dir, "campaign folder")->required();
  verify->add_option("--sample", o.sample, "how many finished jobs to re-run (default 3)")
      ->check(CLI::Range(1, 1 << 20));
  verify->add_option("--threads", o.threads, "threads of each re-run (default: the plan's)")
      ->check(CLI::Range(1, 1024));
  verify->callback(verb([] { return runVerify(o); }));
}

} // namespace ms::cli
