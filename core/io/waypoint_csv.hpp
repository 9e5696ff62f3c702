#pragma once
/// \file
/// Waypoints as CSV, one waypoint a line, in metres and radians:
///
///     x,y,z[,roll,pitch,yaw[,constrain,tolerance,orientation_tolerance]]
///
/// `constrain` lists the constrained components separated by spaces ("x y z yaw"); empty, it is
/// position or full pose by whether the orientation is given. Empty tolerances take the
/// defaults. A first line starting with `x` (the header) and lines starting with `#` are
/// skipped; a line whose roll cell is empty has no orientation. Numbers are read and written in
/// the C locale (a dot as the decimal separator), whatever the user's locale. The export writes
/// all nine columns, so a task comes back exactly as it was.

#include "model/task.hpp"
#include "model/validation.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ms {

/// The task's waypoints with a header line; 17 significant digits, so they read back exactly.
std::string waypointsToCsv(const Task& task);

/// The waypoints of `text` into `out`; on failure the first problem: path "line 3" or
/// "line 3, column 2", code CsvCells (values: line), NotANumber (values: line, column),
/// NoComponent (an unknown component name) or NoWaypoints, or a waypoint rule of validate().
std::optional<Problem> waypointsFromCsv(const std::string& text, std::vector<Waypoint>& out);

} // namespace ms
