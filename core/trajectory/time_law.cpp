#include "trajectory/time_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ms {
namespace {

// The table: one line per law, in TimeLawKind order.
const std::array<const TimeLawInfo*, kTimeLawCount> kTimeLaws = {&time_laws::kTrapezoid,
                                                                 &time_laws::kQuintic};

} // namespace

const std::array<const TimeLawInfo*, kTimeLawCount>& timeLaws() { return kTimeLaws; }

const TimeLawInfo& timeLaw(TimeLawKind kind) {
  for (const TimeLawInfo* law : kTimeLaws)
    if (law->kind == kind) return *law;
  return *kTimeLaws[0];
}

std::optional<TimeLawKind> timeLawFromName(std::string_view name) {
  for (const TimeLawInfo* law : kTimeLaws)
    if (law->name == name) return law->kind;
  return std::nullopt;
}

MotionProfile MotionProfile::bounded(TimeLawKind kind, double D, double v, double a) {
  MotionProfile p;
  p.law = kind;
  p.distance = std::max(D, 0.0);
  if (p.distance == 0.0) return p;
  const TimeLawInfo& law = timeLaw(kind);
  if (!(v > 0.0) || !(a > 0.0) || !std::isfinite(v) || !std::isfinite(a))
    throw std::invalid_argument("a " + std::string(law.title) +
                                " profile needs a positive, finite speed and acceleration");
  law.fitBounds(p, v, a);
  return p;
}

MotionProfile MotionProfile::trapezoid(double D, double v, double a) {
  return bounded(TimeLawKind::Trapezoid, D, v, a);
}

MotionProfile MotionProfile::quinticProfile(double D, double v, double a) {
  return bounded(TimeLawKind::Quintic, D, v, a);
}

MotionProfile MotionProfile::of(const TimeLaw& law, double D) {
  if (!(law.duration > 0.0)) return bounded(law.kind, D, law.speed, law.acceleration);
  MotionProfile p;
  p.law = law.kind;
  p.distance = std::max(D, 0.0);
  p.duration = law.duration;
  timeLaw(law.kind).fitDuration(p);
  return p;
}

double MotionProfile::position(double t) const {
  if (duration <= 0.0) return distance;
  t = std::clamp(t, 0.0, duration);
  return timeLaw(law).position(*this, t);
}

double MotionProfile::speed(double t) const {
  if (duration <= 0.0 || t <= 0.0 || t >= duration) return 0.0;
  return timeLaw(law).speed(*this, t);
}

double MotionProfile::accelerationAt(double t) const {
  if (duration <= 0.0 || t < 0.0 || t > duration) return 0.0;
  return timeLaw(law).acceleration(*this, t);
}

} // namespace ms
