// The trapezoidal time law: accelerate at a for v / a, cruise at v, decelerate; a segment too
// short to reach v (D < v^2 / a) takes T = 2 sqrt(D / a). Over a given duration T, each ramp
// takes T / 3 (peak speed 1.5 D / T).

#include "trajectory/time_law.hpp"

#include <cmath>

namespace ms::time_laws {
namespace {

void fitBounds(MotionProfile& p, double v, double a) {
  p.acceleration = a;
  if (p.distance >= v * v / a) {
    p.rampTime = v / a;
    p.peakSpeed = v;
    p.duration = p.distance / v + v / a;
  } else {
    p.rampTime = std::sqrt(p.distance / a);
    p.peakSpeed = a * p.rampTime;
    p.duration = 2.0 * p.rampTime;
  }
}

void fitDuration(MotionProfile& p) {
  p.rampTime = p.duration / 3.0;
  p.peakSpeed = 1.5 * p.distance / p.duration;
  p.acceleration = p.peakSpeed / p.rampTime;
}

double position(const MotionProfile& p, double t) {
  if (t < p.rampTime) return 0.5 * p.acceleration * t * t;
  if (t <= p.duration - p.rampTime)
    return 0.5 * p.acceleration * p.rampTime * p.rampTime + p.peakSpeed * (t - p.rampTime);
  const double r = p.duration - t;
  return p.distance - 0.5 * p.acceleration * r * r;
}

double speed(const MotionProfile& p, double t) {
  if (t < p.rampTime) return p.acceleration * t;
  if (t <= p.duration - p.rampTime) return p.peakSpeed;
  return p.acceleration * (p.duration - t);
}

double acceleration(const MotionProfile& p, double t) {
  if (t < p.rampTime) return p.acceleration;
  if (t <= p.duration - p.rampTime) return 0.0;
  return -p.acceleration;
}

} // namespace

const TimeLawInfo kTrapezoid = {TimeLawKind::Trapezoid, "trapezoid", "trapezoidal", fitBounds,
                                fitDuration, position, speed, acceleration};

} // namespace ms::time_laws
