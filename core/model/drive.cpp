#include "model/drive.hpp"
#include "model/robot.hpp"

#include <cmath>

namespace ms {

double Motor::envelopeTorque(double speed) const {
  speed = std::abs(speed);
  if (speed > maxSpeed) return 0.0;
  if (envelope.empty()) return peakTorque;
  if (speed <= envelope.front().first) return envelope.front().second;
  for (std::size_t k = 1; k < envelope.size(); ++k) {
    const auto& [s0, t0] = envelope[k - 1];
    const auto& [s1, t1] = envelope[k];
    if (speed <= s1) return s1 > s0 ? t0 + (t1 - t0) * (speed - s0) / (s1 - s0) : t1;
  }
  return envelope.back().second;
}

DrivePlacement drivePlacement(const Robot& robot, int joint) {
  const Drive* drive = robot.drive(joint);
  if (drive && drive->placed) return {drive->frame, drive->offset};
  DrivePlacement at{joint, Eigen::Vector3d::Zero()};
  if (robot.convention == DhConvention::Modified) {
    // Joint i turns about z of {S_i+1}, whose origin in {S_i} is Rx(alpha) Tx(a) Tz(d) applied
    // to 0 (Rz(theta) leaves the z axis where it is); d at q = 0 for a prismatic joint.
    const Joint& j = robot.joints[joint];
    const double d = j.isRevolute() ? j.d : dhVariable(j, 0.0);
    at.offset = Eigen::Vector3d(j.a, -d * std::sin(j.alpha), d * std::cos(j.alpha));
  }
  return at;
}

std::vector<std::pair<std::size_t, std::size_t>> drivePairs(const DriveCatalogue& c,
                                                            bool revolute) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t m = 0; m < c.motors.size(); ++m)
    for (std::size_t g = 0; g < c.gearboxes.size(); ++g)
      if (c.gearboxes[g].linear() != revolute) out.emplace_back(m, g);
  return out;
}

} // namespace ms
