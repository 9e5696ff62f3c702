// The quintic time law: s = D (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T (continuous
// acceleration), which peaks at 1.875 D / T in speed and 10 / sqrt(3) D / T^2 in acceleration;
// within bounds v and a, T is the larger of 1.875 D / v and sqrt(5.7735 D / a).

#include "trajectory/time_law.hpp"

#include <algorithm>
#include <cmath>

namespace ms::time_laws {
namespace {

const double kPeakAcceleration = 10.0 / std::sqrt(3.0); // 5.7735

void fitDuration(MotionProfile& p) {
  p.peakSpeed = 1.875 * p.distance / p.duration;
  p.acceleration = kPeakAcceleration * p.distance / (p.duration * p.duration);
}

void fitBounds(MotionProfile& p, double v, double a) {
  p.duration = std::max(1.875 * p.distance / v, std::sqrt(kPeakAcceleration * p.distance / a));
  fitDuration(p);
}

double position(const MotionProfile& p, double t) {
  const double u = t / p.duration;
  return p.distance * u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
}

double speed(const MotionProfile& p, double t) {
  const double u = t / p.duration;
  return p.distance / p.duration * 30.0 * u * u * (1.0 - u) * (1.0 - u);
}

double acceleration(const MotionProfile& p, double t) {
  const double u = t / p.duration;
  return p.distance / (p.duration * p.duration) * 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
}

} // namespace

const TimeLawInfo kQuintic = {TimeLawKind::Quintic, "quintic", "quintic", fitBounds, fitDuration,
                              position, speed, acceleration};

} // namespace ms::time_laws
