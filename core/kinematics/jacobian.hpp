#pragma once
/// \file
/// Geometric and analytic (roll-pitch-yaw) Jacobians of the tool point.

#include "kinematics/forward_kinematics.hpp"

namespace ms {

/// Geometric Jacobian J_W of the tool point, rows [v; omega] in the world frame, one column per
/// joint: revolute [z x (p_WE - p); z], prismatic [z; 0], times the joint's sign.
/// \param[in] data kinematics from forwardKinematics() at the wanted q.
/// \param[out] J 6 x dof; does not allocate.
void geometricJacobian(const Robot& robot, const KinematicsData& data, Jacobian& J);

/// Forward kinematics and geometric Jacobian in one call.
void geometricJacobian(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicsData& data, Jacobian& J);

/// Analytic Jacobian of (x, y, z, roll, pitch, yaw) (thesis Eq. 2.2.4): J_a = diag(I, E^-1) J_W,
/// where omega = E(rpy) d(rpy)/dt for R = Rz(yaw) Ry(pitch) Rx(roll).
/// \param[in] J geometric Jacobian [v; omega].
/// \param[in] rpy the tool's roll, pitch, yaw at the same q.
/// \throws std::domain_error at pitch = +-90 deg, where roll-pitch-yaw rates are undefined.
void analyticJacobianRpy(const Jacobian& J, const Eigen::Vector3d& rpy, Jacobian& Ja);

/// E(rpy): omega = E * (roll, pitch, yaw) rates.
Eigen::Matrix3d rpyRateMatrix(const Eigen::Vector3d& rpy);
/// E(rpy)^-1: roll-pitch-yaw rates = E^-1 omega. |cos(pitch)| is raised to at least
/// `minCosPitch` (the IK's regularisation near pitch = +-90 deg); with the default 0 the caller
/// makes sure it is not zero.
Eigen::Matrix3d rpyRateMatrixInverse(const Eigen::Vector3d& rpy, double minCosPitch = 0.0);

} // namespace ms
