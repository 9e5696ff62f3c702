#pragma once
/// \file
/// A planned campaign on disk, its jobs' states, and running one job with checkpoints, so that
/// many processes (local workers, Slurm array tasks on many nodes of a shared filesystem) can
/// work on one campaign folder without a coordinator:
///
///     DIR/manifest.json          the plan: name, threads, every job's name and labels
///     DIR/campaign.json          the campaign file the plan was made from (for the record)
///     DIR/jobs/NAME/input.json   the job's project: template robot, task, run settings
///     DIR/jobs/NAME/result.json  written once, atomically, when the job finishes
///     DIR/jobs/NAME/checkpoint.json  the run so far (EvoNorm continues from it exactly)
///     DIR/jobs/NAME/error.json   why the job failed
///     DIR/jobs/NAME/lock         held (flock) by the process running the job
///
/// Only the process holding a job's lock writes into the job's folder, so two array tasks, or a
/// local run next to a Slurm one, never write the same file; every file is written atomically
/// (io/atomic_file.hpp), so a kill leaves the previous complete file.

#include "io/campaign_file.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace ms {

class DesignService;

/// Writes `plan` as the folder `dir` (new, or empty): the manifest, each job's input, and
/// `campaignText` as campaign.json, first beside it and then renamed to it, so that the plan is
/// there complete or not at all. Refuses (std::runtime_error) a folder that holds anything, so
/// a plan never replaces one whose jobs may have results.
void writePlan(const CampaignPlan& plan, const std::filesystem::path& dir,
               const std::string& campaignText);
/// The plan in `dir`, with every job's input read (a job whose input cannot be read gets its
/// inputError); throws ProjectError naming the file when the manifest cannot be read.
CampaignPlan loadPlan(const std::filesystem::path& dir);
/// The manifest alone (no input read: what one job needs before loadJobInput() of its own).
CampaignPlan loadManifest(const std::filesystem::path& dir);
/// Reads `job`'s input into it, or sets its inputError.
void loadJobInput(const std::filesystem::path& dir, CampaignJob& job);

std::filesystem::path jobFolder(const std::filesystem::path& dir, const CampaignJob& job);
/// A campaign folder's file as text (at most kMaxFileBytes); throws ProjectError naming it.
std::string readCampaignFile(const std::filesystem::path& file);

enum class JobState { Pending, Running, Interrupted, Finished, Failed };
/// "pending", "running", "interrupted", "finished", "failed".
std::string_view jobStateName(JobState state);

struct JobStatus {
  JobState state = JobState::Pending;
  /// Failed: the error; Interrupted: how far it got; Running: how far its checkpoint is.
  std::string message;
  int generationsDone = 0; ///< of the result, or of the checkpoint
  int generations = 0;
  double seconds = 0.0; ///< the run's time so far (of its last report)
  long evaluations = 0;
  std::optional<DesignRun> result; ///< Finished: the run
  std::optional<Project> resultProject; ///< Finished: the job's result project
};

/// The state of a job from its files, without writing any: Running while a process holds its
/// lock; else Finished with a result, Failed with an error, Interrupted with a checkpoint, and
/// Pending. A result or checkpoint that cannot be read is Failed, with the reason.
JobStatus jobStatus(const std::filesystem::path& dir, const CampaignJob& job);

enum class JobOutcome { Finished, AlreadyFinished, Busy, Interrupted, Failed };

struct JobOptions {
  int threads = 0; ///< 0: the plan's threads
  /// A running job writes its checkpoint after a generation once this many seconds have passed
  /// since the last one (0: after every generation), and always when it is stopped.
  double checkpointSeconds = 10.0;
  /// Called with the job's service once it exists and before it runs (a signal handler's stop
  /// target), and with nullptr when the run is over.
  std::function<void(DesignService*)> onService;
  /// Called once the job's lock is held, before anything is written into its folder (the CLI
  /// sends its output to the job's log there, which only the lock's holder may write).
  std::function<void()> onLocked;
  /// Called with the outcome and its message before the lock is released (every outcome but
  /// Busy).
  std::function<void(JobOutcome, const std::string&)> onFinish;
};

/// Runs job `index` of the plan in `dir`: takes its lock (Busy if another process has it),
/// skips it when it has a result (AlreadyFinished), continues from its checkpoint (EvoNorm;
/// another algorithm starts over), writes the checkpoint as it goes and the result at the end.
/// A stop (DesignService::stop(), e.g. from SIGTERM) writes the checkpoint and gives
/// Interrupted. Any error is written to error.json and gives Failed, with `message` set.
JobOutcome runJob(const std::filesystem::path& dir, const CampaignPlan& plan, std::size_t index,
                  const JobOptions& options = {}, std::string* message = nullptr);

/// A job's run from its input alone, in memory, from the start (campaign verify).
DesignRun runJobInput(const Project& input, int threads);

/// The result project of a finished run: the job's input, the designed robot and the run.
Project jobResultProject(const Project& input, DesignRun run);

/// What differs between two runs' results, one line each ("best_fitness: 0.5 != 0.25"): the
/// best design, fitness and evaluation, every generation's best fitness and evaluation count,
/// the Pareto front and the structures. Wall times are not compared. Empty: identical.
std::vector<std::string> resultDifferences(const DesignRun& a, const DesignRun& b);

} // namespace ms
