#pragma once
/// \file
/// A campaign's results in one place: every job's state and best design, the comparison table
/// of the finished runs (best values marked), the union of their Pareto fronts, and a project
/// holding each run's designed robot, so a study of hundreds of runs is read like one run.
///
///     CampaignSummary s = summarizeCampaign(dir, loadPlan(dir));
///     writeSummary(s, "summary/");   // summary.{csv,md,tex,txt}, pareto.csv, best-designs.json

#include "campaign/campaign.hpp"
#include "io/table_export.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ms {

/// One job as the summary shows it.
struct CampaignRow {
  std::size_t index = 0;
  std::string job;
  std::vector<std::pair<std::string, std::string>> labels;
  JobState state = JobState::Pending;
  std::string message;
  int generationsDone = 0, generations = 0;
  double seconds = 0.0;
  long evaluations = 0;
  /// Finished jobs: the run's best.
  int reached = 0, waypoints = 0;
  double qep = 0.0, fitness = 0.0;
  PerIndex<double> indices{};
  /// The best design's free quantities by name ("a2", "mass3"), in the run's order.
  std::vector<std::pair<std::string, double>> designedValues;
  /// What the fitness value means (runs with equal kinds compare; empty: unknown, the row's
  /// "fitness" label stands for it).
  std::string fitnessKind;
  std::optional<Robot> designed; ///< named after the job (unique in bestDesignsProject)
  std::optional<DesignRun> run;  ///< the job's run, when read from the campaign folder
  std::optional<Task> task;      ///< the job's task, when read from the campaign folder
};

struct CampaignSummary {
  std::string campaign;
  std::vector<CampaignRow> rows; ///< every job, in the plan's order
  /// The axes whose value differs between jobs (the table's label columns).
  std::vector<std::string> varying;
  std::size_t count(JobState state) const;
};

/// Every job's status in `dir`, with the finished ones' results.
CampaignSummary summarizeCampaign(const std::filesystem::path& dir, const CampaignPlan& plan);
/// Reads again the jobs of `summary` (made by summarizeCampaign() from `plan`) that were not
/// finished: a finished job's result never changes, so a live view of a large campaign reads
/// only what can have changed. Returns how many jobs it read.
std::size_t refreshSummary(CampaignSummary& summary, const std::filesystem::path& dir,
                           const CampaignPlan& plan);

/// Which of a row's values are the best of the finished runs: the most waypoints reached, the
/// least QEP, the least fitness among runs of one fitness form, each index in its own direction
/// (every tie marked). One per row of `summary`; an unfinished row has none. The tables and the
/// desktop application's campaign view mark these.
struct RowBests {
  bool reached = false, qep = false, fitness = false;
  PerIndex<bool> indices{};
};
std::vector<RowBests> rowBests(const CampaignSummary& summary);

/// The finished runs, one row each: the job, its varying labels, waypoints reached, QEP, the
/// run's fitness, the index means of its best design and its designed parameters (the union of
/// the runs' free quantities, empty where a run has not that one); the best value of each
/// column marked (most reached, least QEP, the least fitness among runs whose fitness means the
/// same: one form, criteria, terms and weights, or one multi-objective kind; each index in its
/// own direction among the runs that reach every waypoint, since a mean over fewer waypoints
/// is not comparable). Nothing in it depends on wall time, so two merges of the same campaign
/// run anywhere are equal.
std::string summaryTable(const CampaignSummary& summary, TableFormat format);

/// What a run's fitness value means, as a key: runs with equal keys have comparable fitness
/// values. A multi-objective run's scalar is of its own kind; a scalar fitness depends on its
/// form, criteria and directions, terms and (weighted form) their weights.
std::string fitnessKind(const DesignSettings& settings);

/// True when the seed varies: the summary then has means over the seeds.
bool hasSeedMeans(const CampaignSummary& summary);
/// One row per group of finished runs that differ only in their seed: the labels that vary
/// (but the seed), the runs, how many reach every waypoint, the mean QEP and fitness (the
/// fitness "mixed" where its values mean different things) and the mean of each index over the
/// runs that reach every waypoint ("undefined" where none does).
std::string seedMeansTable(const CampaignSummary& summary, TableFormat format);

/// The Pareto fronts of the finished NSGA-II runs as CSV, one design a line: job, point, its
/// objectives, QEP, reached, the indices, and whether it is non-dominated in the union of the
/// fronts of runs with the same objectives.
std::string paretoUnionCsv(const CampaignSummary& summary);

/// A project with each finished run's designed robot (named after its job) and the first
/// finished job's task.
Project bestDesignsProject(const CampaignSummary& summary);

/// The summary's rows as JSON (no run, no robot: those are in best-designs.json), and back.
std::string summaryToJson(const CampaignSummary& summary);
CampaignSummary summaryFromJson(const std::string& text, const std::string& sourceName);

/// Writes the folder `out`: summary.csv, summary.md, summary.tex, summary.txt, summary.json,
/// pareto.csv (when a run has a front) and best-designs.json. The files are written into a
/// folder beside it, which is then renamed to `out`: `out` holds one whole summary or none, and
/// of two merges into one folder one wins and the other fails. `out` must be new or empty, or
/// hold a summary (summary.json) that `mode` Replace replaces whole (its files are not mixed
/// with the new ones); otherwise FileExistsError (a summary there, NoReplace) or
/// std::runtime_error (a folder of other files).
void writeSummary(const CampaignSummary& summary, const std::filesystem::path& out,
                  WriteMode mode = WriteMode::NoReplace);

/// Reads a merged summary folder (summary.json and best-designs.json) back: the rows with their
/// designed robots (the desktop application's view of a summary).
CampaignSummary readSummary(const std::filesystem::path& out);

} // namespace ms
