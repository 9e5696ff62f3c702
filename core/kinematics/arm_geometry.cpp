#include "kinematics/arm_geometry.hpp"

namespace ms {

void armGeometry(const Robot& robot, const KinematicsData& kin,
                 const Eigen::Ref<const Eigen::VectorXd>& q, double minLength, ArmGeometry& out) {
  out.segments.clear();
  out.joints.clear();
  const int n = robot.dof();
  const auto& frames = kin.frames;
  auto add = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to, int link, bool travel) {
    if ((to - from).norm() >= minLength) out.segments.push_back({from, to, link, travel});
  };
  const bool standard = robot.convention == DhConvention::Standard;
  for (int i = 0; i < n; ++i) {
    const Joint& joint = robot.joints[i];
    const Eigen::Isometry3d& previous = frames[i];
    const Eigen::Vector3d from = previous.translation();
    const Eigen::Vector3d to = frames[i + 1].translation();
    const bool travel = !joint.isRevolute();
    if (standard) {
      const double d = joint.isRevolute() ? joint.d : dhVariable(joint, q(i));
      const Eigen::Vector3d corner = from + d * previous.linear().col(2);
      add(from, corner, i + 1, travel);
      add(corner, to, i + 1, false);
    } else {
      const Eigen::Vector3d corner = from + joint.a * previous.linear().col(0);
      add(from, corner, i, false);
      add(corner, to, i + 1, travel);
    }
    const Eigen::Matrix3d& carrier = (standard ? previous : frames[i + 1]).linear();
    out.joints.push_back({kin.jointOrigin[i], kin.jointAxis[i], carrier, joint.isRevolute()});
  }
  add(frames[n].translation(), kin.tool.translation(), n, false);
}

} // namespace ms
