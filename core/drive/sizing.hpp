#pragma once
/// \file
/// Drive sizing: for every joint, the motor-gearbox pair of a catalogue that passes every check
/// of drive/drive_check.hpp with the safety margin and is best by the criterion (the lightest
/// by default).
///
/// The drives' masses couple the joints: a drive on the body before joint j is carried by the
/// joints 0 ... j-1. The sizing therefore iterates: it computes every joint's load with the
/// current drives (none at first; a joint's own armature never counts in its gearbox's load),
/// chooses every joint's pair on its load, and repeats until the choice no longer changes. For
/// the usual placement (each drive on the body before its joint) a pass changes the choices
/// from the tip inwards, so the choice settles in at most n + 1 passes; it is then the lightest
/// set that passes whenever a heavier drive never lightens the load of a joint below it (no
/// drive mass placed as a counterweight). A choice that comes back to an earlier one oscillates:
/// the sizing stops and says so, as it does after `maxIterations`.
///
/// Candidates: every motor with every gearbox of the joint's kind (rotary for revolute joints,
/// screws for prismatic ones). A drive built from a pair keeps the joint's present friction and
/// placement. Ties go to the lighter pair, then the catalogue's order.

#include "drive/drive_check.hpp"
#include "trajectory/trajectory.hpp"

#include <string>
#include <vector>

namespace ms {

enum class SizingCriterion {
  Mass,   ///< the lightest motor plus gearbox
  Price,  ///< the cheapest (pairs without a price are not candidates)
  Rating, ///< the smallest: the least continuous output torque, min(motor * G * eta, rated)
};
std::string_view sizingCriterionName(SizingCriterion c); ///< "mass", "price", "rating"
std::optional<SizingCriterion> sizingCriterionFromName(std::string_view name);

struct SizingOptions {
  double margin = 0.2; ///< every utilisation times (1 + margin) at most 1
  double dwell = 0.0;  ///< [s] of holding the last pose, added to the cycle (RMS checks)
  SizingCriterion criterion = SizingCriterion::Mass;
  int maxIterations = 20;
  /// Joints (0-based) whose present drive is kept as it is, not sized.
  std::vector<bool> keep;
};

struct JointSizing {
  bool sized = false;  ///< chosen by the sizing (else kept, or no drive)
  bool found = false;  ///< a pair passes every check
  int motor = -1;      ///< index into the catalogue's motors
  int gearbox = -1;    ///< and gearboxes (when nothing passes: the closest pair)
  DriveUtilisation utilisation;
  int candidates = 0;  ///< pairs of the joint's kind
};

struct SizingResult {
  Robot robot; ///< with the chosen drives
  std::vector<JointSizing> joints;
  DriveReport report; ///< of `robot`, with the margin
  int iterations = 0;
  bool converged = false;
  bool feasible = false; ///< converged and every joint found a passing pair
  /// Empty when feasible; else what went wrong: the joints without a passing pair and the check
  /// that fails nearest, or the oscillation, or the iteration cap.
  std::string message;
};

/// Sizes the drives of `robot` for a planned path (its samples' q, qd, qdd).
/// \throws std::invalid_argument for a catalogue without a pair for some joint's kind, or a
/// negative margin or dwell.
SizingResult sizeDrives(const Robot& robot, const Payload& payload,
                        const std::vector<TrajectorySample>& samples,
                        const DriveCatalogue& catalogue, const SizingOptions& options = {});

} // namespace ms
