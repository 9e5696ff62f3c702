#include "kinematics/pose_error.hpp"

#include <algorithm>
#include <cmath>

namespace ms {

PoseError poseResidual(const Eigen::Isometry3d& tool, const Waypoint& target,
                       PoseResidualVector& e) {
  using C = ComponentMask::Component;
  const ComponentMask mask = target.constrained;
  int angles = 0;
  if (target.rpy)
    for (int c = 3; c < 6; ++c)
      angles += mask.has(static_cast<C>(c)) ? 1 : 0;
  e.resize(6);

  PoseError out;
  int m = 0;
  const Eigen::Vector3d dp = target.position - tool.translation();
  double p2 = 0.0;
  for (int c = 0; c < 3; ++c)
    if (mask.has(static_cast<C>(c))) {
      e(m++) = dp(c);
      p2 += dp(c) * dp(c);
    }
  out.position = std::sqrt(p2);
  const double w = target.tolerance / target.orientationTolerance;
  double a2 = 0.0;
  if (angles == 3) {
    const Eigen::AngleAxisd aa(rotationFromRpy(*target.rpy) * tool.linear().transpose());
    const Eigen::Vector3d v = aa.angle() * aa.axis();
    for (int k = 0; k < 3; ++k)
      e(m++) = w * v(k);
    out.orientation = std::abs(aa.angle());
    a2 = aa.angle() * aa.angle();
  } else if (angles > 0) {
    const Eigen::Vector3d rpy = rpyFromRotation(tool.linear());
    for (int c = 3; c < 6; ++c)
      if (mask.has(static_cast<C>(c))) {
        const double d = std::remainder((*target.rpy)(c - 3) - rpy(c - 3), 2.0 * M_PI);
        e(m++) = w * d;
        out.orientation = std::max(out.orientation, std::abs(d));
        a2 += d * d;
      }
  }
  e.conservativeResize(m);
  out.weightedSquared = p2 + w * w * a2;
  return out;
}

PoseError poseError(const Eigen::Isometry3d& tool, const Waypoint& target) {
  PoseResidualVector e;
  return poseResidual(tool, target, e);
}

} // namespace ms
