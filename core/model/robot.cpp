#include "model/robot.hpp"

#include <algorithm>
#include <cmath>

namespace ms {

double lengthScale(const Robot& robot) {
  double sum = robot.tool.translation().norm();
  for (const Joint& joint : robot.joints) {
    double d = std::abs(joint.d);
    if (!joint.isRevolute()) {
      // A prismatic joint's d is its variable: its largest value within the limits, else the
      // constant part.
      const bool bounded = std::isfinite(joint.lower) && std::isfinite(joint.upper);
      d = bounded ? std::max(std::abs(dhVariable(joint, joint.lower)),
                             std::abs(dhVariable(joint, joint.upper)))
                  : std::abs(joint.offset);
    }
    sum += std::abs(joint.a) + d;
  }
  return sum;
}

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& R) {
  // Pitch from the first column, accurate everywhere (atan2, not asin).
  const double c = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), c);
  // Yaw from the first column; at gimbal lock (cos(pitch) within rounding of 0, as for a pitch
  // of exactly +-pi/2 in double) only roll - yaw or roll + yaw is defined and roll is taken
  // as 0. The roll below absorbs the lock formula's error, a rotation of about 1e-15 rad.
  const double yaw = c < 1e-15 ? std::atan2(-R(0, 1), R(1, 1)) : std::atan2(R(1, 0), R(0, 0));
  // Roll from what is left once yaw and pitch are taken out: Ry(pitch)^T Rz(yaw)^T R = Rx(roll).
  // Near gimbal lock yaw comes from two tiny entries and is inaccurate, but this roll makes up
  // for it, so the three angles reproduce R to rounding (reading roll from R's third row as
  // well would lose accuracy as 1e-16 / cos(pitch)).
  const Eigen::Matrix3d X = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix()
                                .transpose() *
                            R;
  return {std::atan2(X(2, 1) - X(1, 2), X(1, 1) + X(2, 2)), pitch, yaw};
}

Eigen::Isometry3d transformFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotationFromRpy(rpy);
  X.translation() = xyz;
  return X;
}

std::string uniqueName(const std::string& wanted,
                       const std::function<bool(const std::string&)>& taken,
                       const std::string& separator) {
  std::string name = wanted;
  for (int k = 2; taken(name); ++k)
    name = wanted + separator + std::to_string(k);
  return name;
}

std::string uniqueRobotName(const std::string& wanted, const std::vector<Robot>& robots) {
  return uniqueName(wanted, [&](const std::string& n) {
    for (const Robot& r : robots)
      if (r.name == n) return true;
    return false;
  });
}

} // namespace ms
