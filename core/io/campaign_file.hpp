#pragma once
/// \file
/// A design campaign: many design runs of one study (tasks, algorithms, structures, seeds ...)
/// described in one JSON file, either as a list of runs or as the product of axes, and expanded
/// into jobs, each a small project of its own (the template robot, the task and the run's
/// settings). The layout is in docs/campaigns.md.
///
///     CampaignPlan plan = readCampaign("study.json");  // throws ProjectError / ValidationError
///
/// Reading is as strict as the project file's: an unknown key or a bad value is an error naming
/// its JSON path ("axes.seed[2]: expected a non-negative integer, got -1"), and every job is
/// validated as a design run (DesignJob), its problems named by the job ("jobs[3] 0003-scara-s2:
/// population: ...").

#include "io/project_file.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ms {

/// The axes a campaign may vary, in the order of the product (the last varies fastest, so the
/// seeds of one configuration are neighbours).
inline constexpr const char* kCampaignAxes[] = {"robot",      "task",        "variant",
                                                "algorithm",  "fitness",     "population",
                                                "generations", "seed"};

/// One design run of a campaign.
struct CampaignJob {
  std::size_t index = 0;
  /// For people and files: the index and the values of the axes that vary, e.g.
  /// "0007-scara-4dof-nsga2-s3"; letters, digits, '.', '_' and '-' only, unique in the plan.
  std::string name;
  /// (axis, value) for every axis of kCampaignAxes, in that order.
  std::vector<std::pair<std::string, std::string>> labels;
  /// The template robot, the task and the run's settings (designs[0], settings only).
  Project input;
  /// Why the job's input file cannot be read (loadPlan()); the job then fails alone.
  std::string inputError;
};

struct CampaignPlan {
  std::string name;  ///< the campaign's name (letters, digits, '.', '_', '-')
  int threads = 1;   ///< threads of each job (a Slurm array task's CPUs)
  std::vector<CampaignJob> jobs;
};

/// At most this many jobs in one campaign (a Slurm array's usual MaxArraySize is 1001; larger
/// studies are several campaigns).
inline constexpr std::size_t kMaxCampaignJobs = 10000;

/// Reads and expands a campaign file; relative paths in it are relative to its folder.
CampaignPlan readCampaign(const std::filesystem::path& file);
/// The same from text; `folder` resolves the file's relative paths.
CampaignPlan parseCampaign(const std::string& text, const std::filesystem::path& folder,
                           const std::string& sourceName = "<campaign>");

/// The plan's manifest (name, threads, jobs with their names and labels; not their inputs) as
/// JSON text, and back (the inputs are then empty: the caller reads each job's input file).
std::string manifestToJson(const CampaignPlan& plan);
CampaignPlan manifestFromJson(const std::string& text, const std::string& sourceName);

} // namespace ms
