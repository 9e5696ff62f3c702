#pragma once
/// \file
/// A design run as JSON, the project's "design" section: its settings (algorithm, template
/// robot, design space, index set and directions), its result (best design, history, Pareto
/// front) and, for EvoNorm, the checkpoint from which a stopped or finished run continues
/// exactly after reopening the project. The layout is in docs/project-file.md.
///
/// A section may hold only settings (as a user or the GUI writes it before a run); every key is
/// optional except where a present key is malformed. Reading is strict, as for the rest of the
/// project: an unknown key or a bad value is an error naming its JSON path
/// ("design.indices[2].better: must be lower or higher, not 'up'"). Non-finite numbers are
/// written as null; null reads as NaN for index values and +inf for fitness values, and the
/// strings "inf", "-inf" and "nan" of older files are still read.

#include "design/design_service.hpp"

#include <string>

namespace ms {

/// The run as the JSON text of the project's "design" section.
std::string designRunToJson(const DesignRun& run);
/// Reads designRunToJson()'s text (or settings only); throws std::invalid_argument whose
/// message starts with the JSON path of what is wrong ("design.population: ...").
DesignRun designRunFromJson(const std::string& text);

/// One generation's report as a line of JSON (as the history entries of a run are written).
std::string reportToJson(const GenerationReport& report);

/// The checkpoint as JSON text. Doubles are written with full precision, so a continued run
/// repeats exactly.
std::string checkpointToJson(const DesignCheckpoint& checkpoint);
/// Reads checkpointToJson()'s text; throws std::invalid_argument saying what is wrong.
DesignCheckpoint checkpointFromJson(const std::string& text);

} // namespace ms
