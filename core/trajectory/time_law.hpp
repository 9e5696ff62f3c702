#pragma once
/// \file
/// Time laws as a table: each law is one entry (its name, how it fits its duration to speed and
/// acceleration bounds or to a given duration, and its distance, speed and acceleration over
/// time), and MotionProfile, the rest-to-rest motion of one segment, dispatches through it.
/// Adding a law is one enumerator of TimeLawKind (model/task.hpp), one file with its entry (as
/// trapezoid_law.cpp and quintic_law.cpp) and one line of the table in time_law.cpp; the
/// project file's "law" key, the CLI and the planner then know it (docs/development.md).

#include "model/task.hpp"

#include <array>
#include <optional>
#include <string_view>

namespace ms {

struct MotionProfile;

struct TimeLawInfo {
  TimeLawKind kind;
  std::string_view name;  ///< "trapezoid": the project file's "law"
  std::string_view title; ///< "trapezoidal": in text for people
  /// Fills duration, peak speed and the law's own numbers of `p` (distance > 0 set) so that
  /// speed stays within v and acceleration within a (both positive and finite).
  void (*fitBounds)(MotionProfile& p, double v, double a);
  /// Fills the peaks of `p` for its given distance and duration (both > 0).
  void (*fitDuration)(MotionProfile& p);
  /// Distance travelled, speed and acceleration at 0 < t < p.duration.
  double (*position)(const MotionProfile& p, double t);
  double (*speed)(const MotionProfile& p, double t);
  double (*acceleration)(const MotionProfile& p, double t);
};

inline constexpr std::size_t kTimeLawCount = 2;
/// The table, in TimeLawKind order.
const std::array<const TimeLawInfo*, kTimeLawCount>& timeLaws();
const TimeLawInfo& timeLaw(TimeLawKind kind);
std::optional<TimeLawKind> timeLawFromName(std::string_view name);

/// A rest-to-rest motion over `distance` (trajectory/trajectory.hpp's file comment).
struct MotionProfile {
  double distance = 0.0;
  double duration = 0.0;
  double peakSpeed = 0.0;
  double acceleration = 0.0; ///< the peak acceleration (trapezoid: of its ramps)
  double rampTime = 0.0;     ///< trapezoid: the duration of each ramp
  TimeLawKind law = TimeLawKind::Trapezoid;

  /// The law's profile over `distance` within the bounds speed and acceleration.
  /// \throws std::invalid_argument for a bound that is not positive and finite (distance > 0).
  static MotionProfile bounded(TimeLawKind law, double distance, double speed, double acceleration);
  static MotionProfile trapezoid(double distance, double speed, double acceleration);
  static MotionProfile quinticProfile(double distance, double speed, double acceleration);
  /// The profile of the law over `distance` (its duration, or its bounds).
  static MotionProfile of(const TimeLaw& law, double distance);
  /// Travelled distance, speed and acceleration at time t (clamped to [0, duration]).
  double position(double t) const;
  double speed(double t) const;
  double accelerationAt(double t) const;
};

namespace time_laws {
/// The entries, each defined in its own file.
extern const TimeLawInfo kTrapezoid; // trapezoid_law.cpp
extern const TimeLawInfo kQuintic;   // quintic_law.cpp
} // namespace time_laws

} // namespace ms
