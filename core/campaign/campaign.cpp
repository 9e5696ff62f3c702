#include "campaign/campaign.hpp"

#include "design/design_service.hpp"
#include "io/atomic_file.hpp"
#include "io/design_json.hpp"
#include "io/drive_catalogue.hpp"
#include "io/read_file.hpp"
#include "io/table_export.hpp"
#include "search/history.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace ms {
namespace fs = std::filesystem;

namespace {

constexpr const char* kInput = "input.json";
constexpr const char* kResult = "result.json";
constexpr const char* kCheckpoint = "checkpoint.json";
constexpr const char* kError = "error.json";
constexpr const char* kLock = "lock";

/// A job folder's lock, held while the object lives (flock: released by the kernel when the
/// process ends however it ends, so a killed job never leaves a stale lock).
class JobLock {
public:
  explicit JobLock(const fs::path& file) {
    m_fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (m_fd < 0)
      throw std::runtime_error(file.string() + ": cannot open the job's lock: " +
                               std::strerror(errno));
    if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(m_fd);
      m_fd = -1;
    }
  }
  ~JobLock() {
    if (m_fd >= 0) ::close(m_fd);
  }
  JobLock(const JobLock&) = delete;
  JobLock& operator=(const JobLock&) = delete;
  bool held() const { return m_fd >= 0; }

private:
  int m_fd = -1;
};

/// Whether some process holds the lock file (without creating it).
bool lockHeld(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

std::string errorMessage(const fs::path& file) {
  try {
    const auto doc = nlohmann::json::parse(readCampaignFile(file));
    return doc.at("message").get<std::string>();
  } catch (const std::exception& e) {
    return "the job failed; its error.json cannot be read (" + std::string(e.what()) + ")";
  }
}

/// A job's checkpoint file; an unreadable one names itself and the way out.
DesignRun readCheckpointFile(const fs::path& file) {
  try {
    return designRunFromJson(readCampaignFile(file));
  } catch (const ProjectError&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what() +
                             " (remove the file to start the job over)");
  }
}

void writeError(const fs::path& folder, const std::string& message) {
  const nlohmann::json doc{{"message", message}};
  writeFileAtomically(folder / kError, doc.dump(2) + "\n");
}

/// The job's DesignJob from its input project (the drive catalogue attached).
DesignJob designJob(const Project& input, int threads) {
  if (input.robots.empty() || input.designs.empty())
    throw std::invalid_argument("the job's input has no template robot or no design run");
  DesignJob job;
  job.settings = input.designs.front().settings;
  job.templ = input.robots.front();
  job.task = input.task;
  job.threads = threads;
  loadRunCatalogue(job.settings.drives);
  return job;
}

void compareNumber(std::vector<std::string>& out, const std::string& what, double a, double b) {
  if (!(a == b || (std::isnan(a) && std::isnan(b)))) out.push_back(what + ": " + formatNumber(a, 17) + " != " + formatNumber(b, 17));
}

void compareEvaluation(std::vector<std::string>& out, const std::string& what,
                       const DesignEvaluation& a, const DesignEvaluation& b) {
  compareNumber(out, what + ".qep", a.qep, b.qep);
  compareNumber(out, what + ".reached", a.reached, b.reached);
  for (std::size_t k = 0; k < kIndexCount; ++k)
    compareNumber(out, what + ".indices." + std::string(indexName(kAllIndices[k])), a.indices[k],
                  b.indices[k]);
  // Not computed reads as NaN (or -1 for counts), on both sides alike.
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  compareNumber(out, what + ".gci", a.gci.value_or(kNone), b.gci.value_or(kNone));
  compareNumber(out, what + ".path_events", a.pathEvents.value_or(-1), b.pathEvents.value_or(-1));
  compareNumber(out, what + ".drive_mass", a.drives ? a.drives->mass : kNone,
                b.drives ? b.drives->mass : kNone);
  compareNumber(out, what + ".drive_failures", a.drives ? a.drives->failures : -1,
                b.drives ? b.drives->failures : -1);
}

void compareVector(std::vector<std::string>& out, const std::string& what,
                   const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) {
    out.push_back(what + ": " + std::to_string(a.size()) + " values != " +
                  std::to_string(b.size()));
    return;
  }
  for (Eigen::Index i = 0; i < a.size(); ++i)
    compareNumber(out, what + "[" + std::to_string(i) + "]", a(i), b(i));
}

} // namespace

fs::path jobFolder(const fs::path& dir, const CampaignJob& job) { return dir / "jobs" / job.name; }

std::string readCampaignFile(const fs::path& file) {
  try {
    return readFileLimited(file);
  } catch (const std::runtime_error& e) {
    throw ProjectError(file.string(), "", e.what());
  }
}

void writePlan(const CampaignPlan& plan, const fs::path& dir, const std::string& campaignText) {
  if (fs::exists(dir / "manifest.json"))
    throw std::runtime_error(dir.string() +
                             ": already holds a campaign plan (manifest.json); its jobs may have "
                             "results, so plan into another folder");
  if (fs::exists(dir) && !fs::is_empty(dir))
    throw std::runtime_error(dir.string() + ": exists and is not empty; plan into a new or "
                                            "empty folder");
  // The whole plan is written beside the folder, then renamed to it: a plan is there complete
  // or not at all, and of two processes planning into one folder, one wins and one fails.
  const fs::path absolute = fs::absolute(dir).lexically_normal();
  const fs::path parent = absolute.parent_path();
  fs::create_directories(parent);
  const fs::path partial =
      parent / (absolute.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(partial);
  try {
    fs::create_directories(partial / "jobs");
    for (const CampaignJob& job : plan.jobs) {
      const fs::path folder = jobFolder(partial, job);
      fs::create_directories(folder);
      saveProject(job.input, folder / kInput, WriteMode::NoReplace);
    }
    writeFileAtomically(partial / "campaign.json", campaignText, WriteMode::NoReplace);
    writeFileAtomically(partial / "manifest.json", manifestToJson(plan), WriteMode::NoReplace);
    std::error_code ec;
    fs::rename(partial, absolute, ec); // replaces an empty folder, never a full one
    if (ec)
      throw std::runtime_error(dir.string() + ": cannot be made the campaign folder (" +
                               ec.message() + "); plan into a new or empty folder");
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(partial, ignored);
    throw;
  }
}

CampaignPlan loadManifest(const fs::path& dir) {
  const fs::path manifest = dir / "manifest.json";
  if (!fs::exists(manifest))
    throw ProjectError(dir.string(), "",
                       "not a campaign folder: it has no manifest.json (make one with "
                       "'manipulator-cli campaign plan CAMPAIGN.json -o DIR')");
  return manifestFromJson(readCampaignFile(manifest), manifest.string());
}

void loadJobInput(const fs::path& dir, CampaignJob& job) {
  // A job whose input cannot be read fails on its own; the others still run.
  try {
    job.input = loadProject(jobFolder(dir, job) / kInput);
    if (job.input.robots.empty() || job.input.designs.empty())
      throw ProjectError((jobFolder(dir, job) / kInput).string(), "",
                         "a job's input needs its template robot and its design run");
    job.inputError.clear();
  } catch (const std::exception& e) {
    job.input = Project{};
    job.inputError = e.what();
  }
}

CampaignPlan loadPlan(const fs::path& dir) {
  CampaignPlan plan = loadManifest(dir);
  for (CampaignJob& job : plan.jobs)
    loadJobInput(dir, job);
  return plan;
}

std::string_view jobStateName(JobState state) {
  switch (state) {
  case JobState::Pending: return "pending";
  case JobState::Running: return "running";
  case JobState::Interrupted: return "interrupted";
  case JobState::Finished: return "finished";
  case JobState::Failed: return "failed";
  }
  return "pending";
}

JobStatus jobStatus(const fs::path& dir, const CampaignJob& job) {
  const fs::path folder = jobFolder(dir, job);
  JobStatus s;
  if (!job.input.designs.empty()) s.generations = job.input.designs.front().settings.generations;
  const auto progress = [&](const DesignRun& run) {
    s.generationsDone = generationsRun(run.history);
    if (!run.history.empty()) {
      s.seconds = run.history.back().seconds;
      s.evaluations = run.history.back().evaluations;
    }
  };
  try {
    if (fs::exists(folder / kResult)) {
      Project p = loadProject(folder / kResult);
      if (p.designs.empty()) throw std::runtime_error("the result has no design run");
      s.state = JobState::Finished;
      progress(p.designs.back());
      s.result = p.designs.back();
      s.resultProject = std::move(p);
      return s;
    }
    const bool running = lockHeld(folder / kLock);
    if (!job.inputError.empty() && !running) {
      s.state = JobState::Failed;
      s.message = job.inputError;
      return s;
    }
    if (fs::exists(folder / kCheckpoint)) {
      progress(readCheckpointFile(folder / kCheckpoint));
      s.state = running ? JobState::Running : JobState::Interrupted;
      s.message = std::to_string(s.generationsDone) + " of " + std::to_string(s.generations) +
                  " generations";
      return s;
    }
    if (running) {
      s.state = JobState::Running;
      return s;
    }
    if (fs::exists(folder / kError)) {
      s.state = JobState::Failed;
      s.message = errorMessage(folder / kError);
    }
  } catch (const std::exception& e) {
    s.state = JobState::Failed;
    s.message = e.what();
  }
  return s;
}

Project jobResultProject(const Project& input, DesignRun run) {
  Project out = input;
  if (run.bestDesign.size() > 0) {
    const Robot designed = designedRobot(run, input.robots.front(), out.robots);
    out.robots.push_back(designed);
    run.resultRobot = designed.name;
  }
  out.designs = {std::move(run)};
  return out;
}

DesignRun runJobInput(const Project& input, int threads) {
  DesignService service(designJob(input, threads));
  return service.run();
}

JobOutcome runJob(const fs::path& dir, const CampaignPlan& plan, std::size_t index,
                  const JobOptions& options, std::string* message) {
  if (index >= plan.jobs.size())
    throw std::out_of_range("the campaign has " + std::to_string(plan.jobs.size()) +
                            " jobs (indices 0 to " + std::to_string(plan.jobs.size() - 1) +
                            "), not " + std::to_string(index));
  const CampaignJob& entry = plan.jobs[index];
  const fs::path folder = jobFolder(dir, entry);
  std::string said;
  const auto say = [&](std::string text) {
    said = text;
    if (message) *message = std::move(text);
  };
  // Each outcome once the lock is held is reported while it is still held.
  const auto done = [&](JobOutcome outcome) {
    if (options.onFinish) options.onFinish(outcome, said);
    return outcome;
  };
  JobLock lock(folder / kLock);
  if (!lock.held()) {
    say("another process is running this job");
    return JobOutcome::Busy;
  }
  if (options.onLocked) options.onLocked();
  if (fs::exists(folder / kResult)) {
    say("finished before");
    return done(JobOutcome::AlreadyFinished);
  }
  try {
    if (!entry.inputError.empty()) throw std::runtime_error(entry.inputError);
    DesignJob job = designJob(entry.input, options.threads > 0 ? options.threads : plan.threads);
    std::string resumed;
    if (fs::exists(folder / kCheckpoint)) {
      const DesignRun saved = readCheckpointFile(folder / kCheckpoint);
      if (saved.checkpoint && canContinue(job.settings.algorithm)) {
        job.resume = saved.checkpoint;
        resumed = " (continued from generation " + std::to_string(generationsRun(saved.history)) +
                  ")";
      }
    }
    DesignService service(std::move(job));
    if (options.onService) options.onService(&service);
    auto last = std::chrono::steady_clock::now();
    const auto saveCheckpoint = [&](const DesignRun& run) {
      writeFileAtomically(folder / kCheckpoint, designRunToJson(run));
      last = std::chrono::steady_clock::now();
    };
    DesignRun run = service.run([&](const GenerationReport& r) {
      // The last generation's state is the result, written below.
      if (r.generation + 1 >= r.generations) return;
      const double since =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count();
      if (since >= options.checkpointSeconds) saveCheckpoint(service.snapshot());
    });
    if (options.onService) options.onService(nullptr);
    if (run.stopped) {
      saveCheckpoint(run);
      say("stopped after " + std::to_string(generationsRun(run.history)) + " of " +
          std::to_string(run.settings.generations) + " generations; its checkpoint is kept");
      return done(JobOutcome::Interrupted);
    }
    saveProject(jobResultProject(entry.input, std::move(run)), folder / kResult,
                WriteMode::NoReplace);
    fs::remove(folder / kCheckpoint);
    fs::remove(folder / kError);
    say("finished" + resumed);
    return done(JobOutcome::Finished);
  } catch (const std::exception& e) {
    if (options.onService) options.onService(nullptr);
    say(e.what());
    try {
      writeError(folder, e.what());
    } catch (const std::exception&) { // the message still reaches the caller
    }
    return done(JobOutcome::Failed);
  }
}

std::vector<std::string> resultDifferences(const DesignRun& a, const DesignRun& b) {
  std::vector<std::string> out;
  compareNumber(out, "stopped", a.stopped, b.stopped);
  compareNumber(out, "best_fitness", a.bestFitness, b.bestFitness);
  compareVector(out, "best_design", a.bestDesign, b.bestDesign);
  compareEvaluation(out, "best", a.best, b.best);
  if (a.history.size() != b.history.size()) {
    out.push_back("history: " + std::to_string(a.history.size()) + " reports != " +
                  std::to_string(b.history.size()));
  } else {
    for (std::size_t g = 0; g < a.history.size(); ++g) {
      const std::string at = "history[" + std::to_string(g) + "]";
      compareNumber(out, at + ".generation", a.history[g].generation, b.history[g].generation);
      compareNumber(out, at + ".best_fitness", a.history[g].bestFitness, b.history[g].bestFitness);
      compareNumber(out, at + ".mean_fitness", a.history[g].meanFitness, b.history[g].meanFitness);
      compareNumber(out, at + ".evaluations", static_cast<double>(a.history[g].evaluations),
                    static_cast<double>(b.history[g].evaluations));
    }
  }
  if (a.pareto.size() != b.pareto.size()) {
    out.push_back("pareto_front: " + std::to_string(a.pareto.size()) + " designs != " +
                  std::to_string(b.pareto.size()));
  } else {
    for (std::size_t i = 0; i < a.pareto.size(); ++i)
      compareVector(out, "pareto_front[" + std::to_string(i) + "]", a.pareto[i].design,
                    b.pareto[i].design);
  }
  if (a.structures.size() != b.structures.size()) {
    out.push_back("structures: " + std::to_string(a.structures.size()) + " != " +
                  std::to_string(b.structures.size()));
  } else {
    for (std::size_t i = 0; i < a.structures.size(); ++i) {
      const std::string at = "structures[" + std::to_string(i) + "]";
      if (a.structures[i].key != b.structures[i].key)
        out.push_back(at + ".key: " + a.structures[i].key + " != " + b.structures[i].key);
      compareNumber(out, at + ".fitness", a.structures[i].fitness, b.structures[i].fitness);
      compareVector(out, at + ".design", a.structures[i].design, b.structures[i].design);
    }
  }
  return out;
}

} // namespace ms
