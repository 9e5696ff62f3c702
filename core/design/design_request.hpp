#pragma once
/// \file
/// What every front end (the CLI's `design`, the Optimisation dock, campaigns) does the same
/// way when it turns a user's request into a design job, in one place: the twist list and joint
/// range of structure-free design, the generic arm's default reach, the drive choices as
/// genes, and the designed robot of any design vector of a run.

#include "design/design_service.hpp"

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ms {

/// A twist list item that is neither a number of degrees nor "free".
struct BadTwist : std::invalid_argument {
  explicit BadTwist(std::string item);
  std::string item; ///< the offending item, trimmed
};

/// "0, 90, -90, free" (degrees, comma separated; "free" in any case: any value the design space
/// allows) as radians, NaN for free. Empty items are skipped.
/// \throws BadTwist naming the first item that is neither; std::invalid_argument for a twist
/// given twice (each is one option of the choice).
std::vector<double> parseTwistList(std::string_view text);

/// "3..6" (or "4": exactly four) as {3, 6}, within 1 <= MIN <= MAX <= kMaxJoints.
/// \throws std::invalid_argument saying what is wrong.
std::pair<int, int> parseJointRange(std::string_view text);

/// The reach of a generic arm for `task`: 1.25 times the farthest waypoint from the base, at
/// least 0.1 m.
double defaultReach(const Task& task);

/// Replaces the drive choices of `s` by one per joint of `templ` over the run's catalogue
/// (driveChoices()): drive pairs as genes. Needs `s.drives.catalogue`.
/// \throws std::invalid_argument without a catalogue.
void setDriveChoices(DesignSettings& s, const Robot& templ);

/// The robot at design vector `design` of a run with `settings` (its best design, or a Pareto
/// point) on `templ`: the space's robot with `drives` when they fit its joints, the template's meshes
/// dropped (they fit its own link lengths, not the designed ones), a name unique among
/// `existing` and a description of where it comes from.
/// \throws std::invalid_argument when `design` is not a vector of the run's design space.
Robot designedRobotAt(const DesignSettings& settings, const Eigen::VectorXd& design, const Robot& templ,
                      const std::vector<Robot>& existing,
                      const std::vector<std::optional<Drive>>& drives = {});

} // namespace ms
