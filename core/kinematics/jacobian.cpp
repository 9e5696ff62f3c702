#include "kinematics/jacobian.hpp"

#include <cmath>
#include <stdexcept>

namespace ms {

void geometricJacobian(const Robot& robot, const KinematicsData& data, Jacobian& J) {
  const int n = data.dof;
  J.resize(6, n);
  const Eigen::Vector3d p_WE = data.tool.translation();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& z = data.jointAxis[i];
    const double s = robot.joints[i].sign;
    if (robot.joints[i].isRevolute()) {
      J.col(i).head<3>() = s * z.cross(p_WE - data.jointOrigin[i]);
      J.col(i).tail<3>() = s * z;
    } else {
      J.col(i).head<3>() = s * z;
      J.col(i).tail<3>().setZero();
    }
  }
}

void geometricJacobian(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicsData& data, Jacobian& J) {
  forwardKinematics(robot, q, data);
  geometricJacobian(robot, data, J);
}

Eigen::Matrix3d rpyRateMatrix(const Eigen::Vector3d& rpy) {
  const double cb = std::cos(rpy.y()), sb = std::sin(rpy.y());
  const double cg = std::cos(rpy.z()), sg = std::sin(rpy.z());
  // omega = yaw_dot z + pitch_dot Rz(yaw) y + roll_dot Rz(yaw) Ry(pitch) x
  Eigen::Matrix3d E;
  E << cg * cb, -sg, 0.0, //
      sg * cb, cg, 0.0,   //
      -sb, 0.0, 1.0;
  return E;
}

Eigen::Matrix3d rpyRateMatrixInverse(const Eigen::Vector3d& rpy, double minCosPitch) {
  double cb = std::cos(rpy.y());
  if (std::abs(cb) < minCosPitch) cb = std::copysign(minCosPitch, cb);
  const double sb = std::sin(rpy.y());
  const double cg = std::cos(rpy.z()), sg = std::sin(rpy.z());
  Eigen::Matrix3d Einv;
  Einv << cg / cb, sg / cb, 0.0, //
      -sg, cg, 0.0,              //
      cg * sb / cb, sg * sb / cb, 1.0;
  return Einv;
}

void analyticJacobianRpy(const Jacobian& J, const Eigen::Vector3d& rpy, Jacobian& Ja) {
  const double cb = std::cos(rpy.y());
  if (std::abs(cb) < 1e-9)
    throw std::domain_error("roll-pitch-yaw rates are undefined at pitch = +-90 deg "
                            "(representation singularity); use the geometric Jacobian");
  const Eigen::Matrix3d Einv = rpyRateMatrixInverse(rpy);
  Ja.resize(6, J.cols());
  Ja.topRows<3>() = J.topRows<3>();
  Ja.bottomRows<3>() = Einv * J.bottomRows<3>();
}

} // namespace ms
