#include "drive/sizing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace ms {

std::string_view sizingCriterionName(SizingCriterion c) {
  switch (c) {
  case SizingCriterion::Mass: return "mass";
  case SizingCriterion::Price: return "price";
  case SizingCriterion::Rating: return "rating";
  }
  return "";
}

std::optional<SizingCriterion> sizingCriterionFromName(std::string_view name) {
  for (SizingCriterion c : {SizingCriterion::Mass, SizingCriterion::Price, SizingCriterion::Rating})
    if (name == sizingCriterionName(c)) return c;
  return std::nullopt;
}

namespace {

struct Candidate {
  int motor = -1, gearbox = -1;
  double key = 0.0, mass = 0.0;
};

using Choice = std::vector<std::pair<int, int>>; // (motor, gearbox) per joint; -1: none

std::string jointLabel(const Robot& robot, int j) {
  const std::string& name = robot.joints[static_cast<std::size_t>(j)].name;
  return "joint " + std::to_string(j + 1) + (name.empty() ? "" : " (" + name + ")");
}

std::vector<Candidate> candidatesFor(const Robot& robot, int j, const DriveCatalogue& catalogue,
                                     SizingCriterion criterion) {
  const bool prismatic = !robot.joints[static_cast<std::size_t>(j)].isRevolute();
  std::vector<Candidate> out;
  for (int g = 0; g < static_cast<int>(catalogue.gearboxes.size()); ++g) {
    const Gearbox& gear = catalogue.gearboxes[static_cast<std::size_t>(g)];
    if (gear.linear() != prismatic) continue;
    for (int m = 0; m < static_cast<int>(catalogue.motors.size()); ++m) {
      const Motor& motor = catalogue.motors[static_cast<std::size_t>(m)];
      Candidate c{m, g, 0.0, motor.mass + gear.mass};
      switch (criterion) {
      case SizingCriterion::Mass: c.key = c.mass; break;
      case SizingCriterion::Price:
        if (std::isnan(motor.price) || std::isnan(gear.price)) continue;
        c.key = motor.price + gear.price;
        break;
      case SizingCriterion::Rating:
        c.key = std::min(motor.continuousTorque * gear.ratio * gear.efficiency, gear.ratedTorque);
        break;
      }
      out.push_back(c);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.key, a.mass) < std::tie(b.key, b.mass);
  });
  return out;
}

Drive makeDrive(const Drive& base, const DriveCatalogue& catalogue, int motor, int gearbox) {
  Drive d = base;
  d.motor = catalogue.motors[static_cast<std::size_t>(motor)];
  d.gearbox = catalogue.gearboxes[static_cast<std::size_t>(gearbox)];
  return d;
}

} // namespace

SizingResult sizeDrives(const Robot& robot, const Payload& payload,
                        const std::vector<TrajectorySample>& samples,
                        const DriveCatalogue& catalogue, const SizingOptions& options) {
  if (!(options.margin >= 0.0) || !std::isfinite(options.margin))
    throw std::invalid_argument("the safety margin must be a finite number >= 0");
  if (!(options.dwell >= 0.0) || !std::isfinite(options.dwell))
    throw std::invalid_argument("the dwell time must be a finite number >= 0");
  if (options.maxIterations < 1) throw std::invalid_argument("at least one iteration is needed");
  const int n = robot.dof();
  SizingResult result;
  result.robot = robot;
  result.robot.drives.resize(static_cast<std::size_t>(n));
  result.joints.resize(static_cast<std::size_t>(n));

  std::vector<bool> sized(static_cast<std::size_t>(n));
  std::vector<Drive> base(static_cast<std::size_t>(n)); // friction and placement to keep
  std::vector<std::vector<Candidate>> candidates(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const auto J = static_cast<std::size_t>(j);
    const bool keep = J < options.keep.size() && options.keep[J] && robot.drive(j);
    sized[J] = !keep;
    if (!sized[J]) continue;
    if (const Drive* d = robot.drive(j)) base[J] = *d;
    candidates[J] = candidatesFor(robot, j, catalogue, options.criterion);
    result.joints[J].sized = true;
    result.joints[J].candidates = static_cast<int>(candidates[J].size());
    if (candidates[J].empty())
      throw std::invalid_argument(
          "the catalogue has no " +
          std::string(robot.joints[J].isRevolute() ? "motor with a rotary gearbox"
                                                   : "motor with a screw") +
          (options.criterion == SizingCriterion::Price ? " that has a price" : "") + " for " +
          jointLabel(robot, j));
    result.robot.drives[J].reset(); // the first pass sizes on the bare links
  }

  Choice state(static_cast<std::size_t>(n), {-1, -1});
  std::vector<Choice> history;
  std::string stopReason;
  std::vector<JointLoad> loads; // of result.robot as it is at the start of each pass
  for (int it = 1; it <= options.maxIterations; ++it) {
    result.iterations = it;
    loads = jointLoads(result.robot, payload, samples);
    Choice next = state;
    for (int j = 0; j < n; ++j) {
      const auto J = static_cast<std::size_t>(j);
      if (!sized[J]) continue;
      // A drive placed on its own joint's link (or beyond) is carried by that joint: its load
      // then depends on the candidate. (Unplaced, it sits on the body before the joint.)
      const bool selfLoaded = base[J].placed && base[J].frame > j;
      std::optional<Robot> trial;
      if (selfLoaded) trial = result.robot;
      JointSizing& js = result.joints[J];
      js.found = false;
      double closest = std::numeric_limits<double>::infinity();
      for (const Candidate& c : candidates[J]) {
        const Drive drive = makeDrive(base[J], catalogue, c.motor, c.gearbox);
        DriveUtilisation u;
        if (selfLoaded) {
          trial->drives[J] = drive;
          u = checkDrive(drive, jointLoads(*trial, payload, samples)[J], options.dwell);
        } else {
          u = checkDrive(drive, loads[J], options.dwell);
        }
        if (u.passes(options.margin)) {
          js.found = true;
          js.motor = c.motor;
          js.gearbox = c.gearbox;
          js.utilisation = u;
          break;
        }
        if (js.motor < 0 || u.worstUtilisation() < closest) {
          closest = u.worstUtilisation();
          js.motor = c.motor;
          js.gearbox = c.gearbox;
          js.utilisation = u;
        }
      }
      next[J] = {js.motor, js.gearbox};
    }
    if (next == state) {
      result.converged = true;
      break;
    }
    if (std::find(history.begin(), history.end(), next) != history.end()) {
      stopReason = "the choice oscillates (a drive's mass changes the load of its own joint or of "
                   "a joint that carries it back and forth); stopped after " +
                   std::to_string(it) + " passes";
      break;
    }
    history.push_back(state);
    state = next;
    for (int j = 0; j < n; ++j) {
      const auto J = static_cast<std::size_t>(j);
      if (sized[J]) result.robot.drives[J] = makeDrive(base[J], catalogue, state[J].first,
                                                       state[J].second);
    }
  }
  if (!result.converged && stopReason.empty())
    stopReason = "the choice still changed after " + std::to_string(options.maxIterations) +
                 " passes";

  // Converged: the last pass's loads are those of the robot's final drives.
  result.report = result.converged
                      ? checkDrives(result.robot, loads, options.margin, options.dwell)
                      : checkDrives(result.robot, payload, samples, options.margin, options.dwell);
  // The joints as the robot holds them: the applied choice and its checks on the final loads
  // (after an oscillation or at the cap, the last pass's choice was not applied).
  for (int j = 0; j < n; ++j) {
    JointSizing& js = result.joints[static_cast<std::size_t>(j)];
    if (!js.sized) continue;
    js.motor = state[static_cast<std::size_t>(j)].first;
    js.gearbox = state[static_cast<std::size_t>(j)].second;
    js.utilisation = *result.report.joints[static_cast<std::size_t>(j)];
    js.found = js.utilisation.passes(options.margin);
  }
  std::string failures;
  for (int j = 0; j < n; ++j) {
    const JointSizing& js = result.joints[static_cast<std::size_t>(j)];
    if (!js.sized || js.found) continue;
    const int c = static_cast<int>(js.utilisation.worst);
    failures += (failures.empty() ? "" : "; ") + jointLabel(robot, j) +
                (result.converged ? ": no motor-gearbox pair passes with margin "
                                  : ": the pair chosen last does not pass with margin ") +
                utilisationText(options.margin) + (result.converged ? "; the closest, " : ", ") +
                catalogue.motors[static_cast<std::size_t>(js.motor)].name +
                " + " + catalogue.gearboxes[static_cast<std::size_t>(js.gearbox)].name +
                ", fails the " + std::string(driveCheckTitle(js.utilisation.worst)) + " at " +
                utilisationText(js.utilisation.utilisation[c]);
  }
  if (result.report.jointLimit) { // no drive choice passes a path beyond a joint's own limit
    const JointLimitExcess& e = *result.report.jointLimit;
    char at[32];
    std::snprintf(at, sizeof at, "%.4g", e.time);
    failures += (failures.empty() ? "" : "; ") + jointLabel(robot, e.joint) +
                (e.effort ? " needs more than its effort limit" : " moves faster than its velocity limit") +
                " on the path with the chosen drives (" + utilisationText(e.value / e.limit) +
                " of it at t = " + at + " s)";
  }
  result.feasible = result.converged && failures.empty();
  result.message = failures;
  if (!stopReason.empty()) result.message += (result.message.empty() ? "" : "; ") + stopReason;
  return result;
}

} // namespace ms
