#pragma once
/// \file
/// Rigid-body dynamics of the serial chain: tau = M(q) qdd + C(q, qd) qd + G(q) - J^T w_ext.
///
/// The algorithms work in world coordinates with spatial vectors about the world origin, which
/// treats both DH conventions and both joint types alike. Gravity comes from Robot::gravity.
/// G(q) is the torque the motors must supply to hold the arm still.
///
/// Drives (model/drive.hpp), when the robot has them: their masses join the links they are
/// mounted on, their armature G^2 (J_m + J_g) joins M's diagonal, and rnea() adds their friction
/// B qd + F sign(qd). C and G see only the masses (the armature is constant, friction is not a
/// function of q alone).

#include "dynamics/spatial.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace ms {

/// Workspace and results of the dynamics algorithms, preallocated for up to kMaxJoints joints.
struct DynamicsData {
  KinematicsData kin;
  std::array<spatial::Vector6d, kMaxJoints> S;       ///< joint motion axes [z; p x z] (times sign)
  std::array<spatial::Inertia, kMaxJoints> inertia;  ///< link spatial inertias about O
  std::array<spatial::Vector6d, kMaxJoints> v, a, f; ///< link velocity, acceleration, force
  std::array<spatial::Inertia, kMaxJoints> composite;
  JointVector tau;
  JointMatrix M;
  JointMatrix C;
  JointVector G;
};

/// Recursive Newton-Euler inverse dynamics (thesis section 2.3.1).
/// \param[in] q, qd, qdd joint positions, velocities, accelerations (dim robot.dof()).
/// \param[in] tipWrench optional wrench [f; n] that the tool exerts on its environment, in the
///            world frame, moment about the tool point (the thesis' f_{n+1}, n_{n+1}); the
///            joints supply J^T tipWrench on top.
/// \return the joint torques/forces, stored in data.tau.
const JointVector& rnea(const Robot& robot, DynamicsData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd,
                        const Eigen::Ref<const Eigen::VectorXd>& qdd,
                        const Vector6d* tipWrench = nullptr);

/// Joint-space mass matrix M(q) by the composite rigid body algorithm; stored in data.M.
const JointMatrix& massMatrix(const Robot& robot, DynamicsData& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q);

/// Coriolis and centrifugal matrix C(q, qd) in the Christoffel form that textbooks (Craig,
/// Spong) and the Robotics Toolbox use: C_kj = sum_i 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k)
/// qd_i. C qd is the velocity-product torques and dM/dt - 2 C is skew-symmetric (as for every
/// factorisation; C is not unique, the Christoffel one is). Computed exactly in O(n^2) spatial
/// algebra, without differentiating M numerically; stored in data.C.
const JointMatrix& coriolisMatrix(const Robot& robot, DynamicsData& data,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Gravity torques G(q); stored in data.G.
const JointVector& gravityTorques(const Robot& robot, DynamicsData& data,
                                  const Eigen::Ref<const Eigen::VectorXd>& q);

/// Kinematics, joint axes and link inertias at q (the first pass of every algorithm above).
void updateDynamicsGeometry(const Robot& robot, DynamicsData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q);

} // namespace ms
