#pragma once
/// \file
/// The project file: one JSON document with a schema version, one or more robots and a task;
/// the Project it holds is project/project.hpp's.
///
/// Layout (schema_version 1; SI units, angles in radians):
///
///     { "format": "manipulator-studio", "schema_version": 1,
///       "robots": [ { "name": ..., "description": ..., "convention": "standard" | "modified",
///                     "gravity": [gx, gy, gz], "base": {"xyz": [..], "rpy": [..]}, "tool": {...},
///                     "joints": [ { "name", "type": "revolute" | "prismatic",
///                                   "theta" (prismatic only), "d" (revolute only), "a", "alpha",
///                                   "sign", "offset", "limits": [lower, upper],
///                                   "drive": {"motor", "gearbox", ...} (optional: a joint's
///                                   drive, io/drive_catalogue.hpp) } ],
///                     "links":  [ { "mass", "com": [x, y, z],
///                                   "inertia": {"ixx","iyy","izz","ixy","ixz","iyz"} } ] } ],
///       "task": { "name": ..., "waypoints": [ { "position": [x, y, z], "rpy": [r, p, y],
///                 "constrain": ["x", "y", "z", ...], "tolerance": m,
///                 "orientation_tolerance": rad } ],
///                 "region": {"shape": "box", "min": [..], "max": [..]} |
///                           {"shape": "sphere", "centre": [..], "radius": r} (optional) } }
///
///       "designs": [ { ... } ] }   (the design runs, oldest first: io/design_json.hpp,
///                                   docs/project-file.md; older files hold one run as "design")
///
/// Unknown keys inside robots, joints, links, the task, waypoints and the design section are
/// errors (a typo must not be ignored); unknown top-level keys are kept and written back, so
/// newer sections survive.

#include "io/atomic_file.hpp"
#include "project/project.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ms {

inline constexpr int kProjectSchemaVersion = 1;

/// A project that cannot be read: `where` is the file (and line:column for syntax errors),
/// `path` the JSON path of the bad value ("robots[0].links[2].mass").
class ProjectError : public std::runtime_error {
public:
  ProjectError(std::string where, std::string path, const std::string& message);
  const std::string& where() const { return m_where; }
  const std::string& path() const { return m_path; }

private:
  std::string m_where;
  std::string m_path;
};

/// Parses and validates a project from JSON text; `sourceName` goes into error messages.
Project parseProject(const std::string& text, const std::string& sourceName = "<text>");
/// Reads, parses and validates a project file.
Project loadProject(const std::filesystem::path& file);

/// The project as JSON text (2-space indented, keys in a stable order).
std::string serializeProject(const Project& project);
/// Writes the project atomically (io/atomic_file.hpp): a temporary file in the same folder,
/// flushed to disk, then renamed over `file`. On any failure the previous file is left
/// untouched and ProjectError is thrown; with WriteMode::NoReplace an existing file is never
/// replaced (FileExistsError), even when another process creates it meanwhile.
void saveProject(const Project& project, const std::filesystem::path& file,
                 WriteMode mode = WriteMode::Replace);

} // namespace ms
