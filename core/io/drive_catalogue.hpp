#pragma once
/// \file
/// Drive catalogues (model/drive.hpp) as JSON files:
///
///     { "format": "manipulator-studio-drives", "version": 1,
///       "motors": [ { "name", "manufacturer", "kind", "rotor_inertia" [kg m^2],
///                     "continuous_torque" [N m], "peak_torque" [N m], "max_speed" [rad/s],
///                     "envelope": [[speed rad/s, torque N m], ...], "mass" [kg],
///                     "torque_constant" [N m/A], "price", "datasheet" } ],
///       "gearboxes": [ { "name", "manufacturer", "kind", "ratio", "efficiency",
///                        "inertia" [kg m^2, input side], "rated_torque", "peak_torque"
///                        [N m; N for a screw], "max_input_speed" [rad/s], "mass" [kg],
///                        "price", "datasheet" } ] }
///
/// SI units only. Required: a motor's name, continuous and peak torque and maximum speed; a
/// gearbox's name, ratio, rated and peak torque. The rest defaults to 0 (inertias, masses),
/// 1 (efficiency), no limit (input speed) or not given (price, torque constant). Each value is
/// validated (model/validation.hpp) and a bad one is refused with its JSON path
/// ("gearboxes[3].ratio: must be positive, not 0"); names must be unique within motors and
/// within gearboxes; unknown keys are refused.

#include "design/fitness.hpp"
#include "io/project_file.hpp"
#include "model/drive.hpp"

#include <filesystem>
#include <string>

namespace ms {

inline constexpr const char* kDriveCatalogueFormat = "manipulator-studio-drives";
inline constexpr int kDriveCatalogueVersion = 1;

/// Parses and validates a catalogue. \throws ProjectError with `sourceName` and the JSON path.
DriveCatalogue parseDriveCatalogue(const std::string& text,
                                   const std::string& sourceName = "<catalogue>");
/// Reads a catalogue file (at most kMaxFileBytes). \throws ProjectError.
DriveCatalogue loadDriveCatalogue(const std::filesystem::path& file);
std::string serializeDriveCatalogue(const DriveCatalogue& catalogue);

/// The catalogue that comes with the program (resources/drives/catalogue.json, compiled in).
const DriveCatalogue& bundledDriveCatalogue();
/// Every motor and gearbox of `b` added to `a`; an entry whose name `a` already has replaces
/// it (a user's catalogue overrides the bundled one).
DriveCatalogue mergeCatalogues(DriveCatalogue a, const DriveCatalogue& b);

/// The catalogue a run that sizes drives uses: the bundled one (shared, read once), with the
/// run's own file (drives.catalogueFile) on top. Sets drives.catalogue when the run uses drives
/// and has none yet. \throws ProjectError when that file cannot be read.
void loadRunCatalogue(DriveTerm& drives);

} // namespace ms
