#pragma once
/// \file
/// A design run as JSON, stored in the project's "design" section: its settings (algorithm,
/// template robot, design space, index set and directions), its result (best design, history,
/// Pareto front) and, for EvoNorm, the checkpoint from which a stopped or finished run continues
/// exactly after reopening the project.
///
/// A "design" section may hold only settings (as a user or the GUI writes it before a run);
/// every key is optional on reading except where a key that is present is malformed.

#include "design/design_optimizer.hpp"

#include <optional>
#include <string>

namespace ms {

/// The settings of a run: what the user chose. Threads are not part of it (the result does not
/// depend on them).
struct DesignSettings {
  std::string algorithm = "evonorm"; ///< "evonorm", "nsga2" or "cmaes"
  std::string templateRobot;         ///< name of the robot the design starts from
  FitnessForm fitness = FitnessForm::Thesis;
  int population = 100;
  int generations = 100;
  std::uint64_t seed = 1;
  bool seeded = false;                     ///< template robot in the first generation
  std::vector<DesignParameter> parameters; ///< empty: DesignSpace::thesisDefault(template)
  std::array<bool, 6> useIndex = DesignOptions{}.useIndex;
  std::array<double, 6> weights = DesignOptions{}.weights;
  std::array<Better, 6> directions = DesignOptions{}.directions;

  /// The design space over `templateRobot` (which the caller looks up).
  DesignSpace space(const Robot& templateRobot) const;
  /// DesignOptions with these settings (threads and the characteristic length left default).
  DesignOptions options() const;
};

/// "evonorm", "nsga2", "cmaes": throws std::invalid_argument for anything else.
void requireAlgorithmName(const std::string& algorithm);

/// Parses a parameter name of DesignParameter::name(), e.g. "a2", "mass3", "com_x1"; throws
/// std::invalid_argument saying what is wrong.
DesignParameter parseDesignParameter(const std::string& name, double lower, double upper);

struct DesignRun {
  DesignSettings settings;
  std::string resultRobot; ///< name of the designed robot in the project ("" before a run)
  bool stopped = false;
  double bestFitness = 0.0;
  DesignEvaluation best;
  Eigen::VectorXd bestDesign;
  std::vector<GenerationReport> history;
  std::vector<ParetoPoint> pareto;
  std::optional<DesignCheckpoint> checkpoint; ///< EvoNorm only
};

/// The run as the JSON text of the project's "design" section.
std::string designRunToJson(const DesignRun& run);
/// Reads designRunToJson()'s text (or settings only); throws std::invalid_argument naming the
/// key that is wrong.
DesignRun designRunFromJson(const std::string& text);

/// One generation's report as a line of JSON (as the history entries of a run are written).
std::string reportToJson(const GenerationReport& report);

/// The checkpoint as JSON text. Doubles are written with full precision, so a continued run
/// repeats exactly.
std::string checkpointToJson(const DesignCheckpoint& checkpoint);
/// Reads checkpointToJson()'s text; throws std::invalid_argument saying what is wrong.
DesignCheckpoint checkpointFromJson(const std::string& text);

} // namespace ms
