#pragma once
/// \file
/// Waypoints as CSV: `x,y,z[,roll,pitch,yaw]` in metres and radians, one waypoint a line; a
/// first line starting with `x` (the header) and lines starting with `#` are skipped. A line
/// with six cells whose fourth is empty has no orientation. Numbers are read and written in the
/// C locale (a dot as the decimal separator), whatever the user's locale.

#include "model/task.hpp"
#include "model/validation.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ms {

/// The task's waypoints with a header line; 17 significant digits, so they read back exactly.
std::string waypointsToCsv(const Task& task);

/// The waypoints of `text` into `out` (position-only, or full pose with rpy); on failure the
/// first problem: path "line 3" or "line 3, column 2", code CsvCells (values: line),
/// NotANumber (values: line, column) or NoWaypoints.
std::optional<Problem> waypointsFromCsv(const std::string& text, std::vector<Waypoint>& out);

} // namespace ms
