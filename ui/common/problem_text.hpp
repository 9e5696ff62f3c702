#pragma once
// Core's validation problems in the user's language.

#include "model/validation.hpp"

#include <QString>

#include <string>

namespace ms {
namespace ui {

/// "link 2, mass: is negative (-1 kg)" in the current language, for the problem at
/// "links[1].mass" (problemPath()).
QString problemText(const Problem& problem);

/// A problem's path as the tables show it: list items counted from 1 and named ("links[1].mass"
/// is "link 2, mass", "task.waypoints[0].position" is "task, waypoint 1, position").
QString problemPath(const std::string& path);

/// Every problem of a list, one per line (an empty string for none): the user sees all that
/// keeps an edit or a run from going through, not only the first.
QString problemsText(const std::vector<Problem>& problems);

} // namespace ui
} // namespace ms
