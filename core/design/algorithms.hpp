#pragma once
/// \file
/// The algorithms table: one descriptor per design algorithm, the one place that says which
/// algorithms exist, what they are called in files, on the command line and in the window,
/// what each supports, and the function that runs it. The design service dispatches through
/// it and its validation asks it (a capability, not a name); the CLI's and the campaign file's
/// lists and the GUI's algorithm box are built from it.
///
/// Adding an algorithm is one enumerator of Algorithm, one entry of the table in
/// algorithms.cpp, and the file with its run function (docs/development.md walks through it).

#include "design/design_optimizer.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace ms {

enum class Algorithm { EvoNorm, Nsga2, Cmaes };

/// Called on the run's thread after each generation.
using GenerationCallback = std::function<void(const GenerationReport&)>;

/// The memory a run holds at its peak, about: bytes per individual, per gene of an individual
/// and per pair of individuals (non-dominated sorting). Measured as the growth of the peak RSS
/// from a population of 20,000 to one of 80,000 on the bundled examples (3 and 6 joints, and
/// structure-free design), rounded up: the population, the next generation, the checkpoint and
/// the result file's JSON.
struct MemoryCost {
  double perIndividual;
  double perGene;
  double perPair;
};

struct AlgorithmInfo {
  Algorithm id;
  std::string_view name;  ///< "evonorm": the spelling in files and on the command line
  std::string_view title; ///< "EvoNorm": the spelling in text for people
  std::string_view label; ///< "EvoNorm (the thesis)": the GUI's choice (translated there)
  std::string_view help;  ///< a few words for the CLI's --algorithm help
  /// Optimises paretoObjectives() instead of a scalar fitness: the path, GCI, drive and
  /// structure terms need no weighted fitness, and the result has a Pareto front.
  bool multiObjective;
  bool discrete;  ///< handles discrete design choices (structure-free design, drive genes)
  bool resumable; ///< keeps a checkpoint from which a stopped or finished run continues exactly
  MemoryCost memory;
  /// Runs it; `resume` is null unless `resumable`.
  DesignResult (*run)(const DesignSpace& space, const Task& task, const DesignOptions& options,
                      const GenerationCallback& onGeneration, RunControl* control,
                      const DesignCheckpoint* resume);
};

inline constexpr std::size_t kAlgorithmCount = 3;
inline constexpr std::array<Algorithm, kAlgorithmCount> kAllAlgorithms = {
    Algorithm::EvoNorm, Algorithm::Nsga2, Algorithm::Cmaes};

/// The table, in Algorithm order.
const std::array<AlgorithmInfo, kAlgorithmCount>& algorithms();
const AlgorithmInfo& algorithmInfo(Algorithm algorithm);

/// "evonorm", "nsga2", "cmaes".
std::string_view algorithmName(Algorithm algorithm);
std::optional<Algorithm> algorithmFromName(std::string_view name);
/// "EvoNorm", "NSGA-II", "CMA-ES".
std::string_view algorithmTitle(Algorithm algorithm);
/// Only a resumable algorithm (EvoNorm) keeps a checkpoint to continue from.
bool canContinue(Algorithm algorithm);

/// "evonorm, nsga2 or cmaes": every name, for messages.
std::string algorithmNameList();
/// The titles of the algorithms with a capability, "EvoNorm or NSGA-II", for messages.
std::string algorithmTitlesWhere(bool AlgorithmInfo::*capability);

} // namespace ms
