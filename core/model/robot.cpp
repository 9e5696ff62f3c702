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
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::hypot(R(0, 0), R(1, 0)) < 1e-12) {
    // Gimbal lock: only roll - yaw (pitch = +90 deg) or roll + yaw (-90 deg) is defined.
    const double yaw = std::atan2(-R(0, 1), R(1, 1));
    return {0.0, pitch, yaw};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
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
