#include "dynamics/dynamics.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ms {
namespace {

using spatial::crossForce;
using spatial::crossMotion;

void requireSize(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what) {
  if (v.size() != robot.dof())
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(v.size()) +
                                " values; robot '" + robot.name + "' has " +
                                std::to_string(robot.dof()) + " joints");
}

} // namespace

void updateDynamicsGeometry(const Robot& robot, DynamicsData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(robot, q, data.kin);
  const int n = robot.dof();
  for (int i = 0; i < n; ++i) {
    const Joint& joint = robot.joints[i];
    const Eigen::Vector3d& z = data.kin.jointAxis[i];
    if (joint.isRevolute()) {
      data.S[i].head<3>() = joint.sign * z;
      data.S[i].tail<3>() = joint.sign * data.kin.jointOrigin[i].cross(z);
    } else {
      data.S[i].head<3>().setZero();
      data.S[i].tail<3>() = joint.sign * z;
    }
    const Link& link = robot.links[i];
    const Eigen::Isometry3d& X = data.kin.frames[i + 1];
    const Eigen::Matrix3d& R = X.linear();
    data.inertia[i] =
        spatial::Inertia::fromBody(link.mass, X * link.com, R * link.inertia * R.transpose());
  }
  if (robot.drives.empty()) return;
  // Each drive's mass, a point on the body it is mounted on (none on the base, frame 0).
  for (int i = 0; i < n; ++i) {
    const Drive* drive = robot.drive(i);
    if (!drive || drive->mass() == 0.0) continue;
    const DrivePlacement at = drivePlacement(robot, i);
    if (at.frame <= 0 || at.frame > n) continue;
    data.inertia[at.frame - 1] += spatial::Inertia::fromBody(
        drive->mass(), data.kin.frames[at.frame] * at.offset, Eigen::Matrix3d::Zero());
  }
}

namespace {

/// The drives' armature torques and friction, added to tau (nothing without drives).
void addDriveTorques(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& qd,
                     const Eigen::Ref<const Eigen::VectorXd>& qdd, JointVector& tau) {
  for (int i = 0, n = std::min(robot.dof(), static_cast<int>(robot.drives.size())); i < n; ++i)
    if (const Drive* drive = robot.drive(i)) {
      const double sign = qd(i) > 0.0 ? 1.0 : qd(i) < 0.0 ? -1.0 : 0.0;
      tau(i) += drive->armature() * qdd(i) + drive->viscous * qd(i) + drive->coulomb * sign;
    }
}

} // namespace

const JointVector& rnea(const Robot& robot, DynamicsData& data,
                        const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd,
                        const Eigen::Ref<const Eigen::VectorXd>& qdd, const Vector6d* tipWrench) {
  requireSize(robot, qd, "qd");
  requireSize(robot, qdd, "qdd");
  updateDynamicsGeometry(robot, data, q);
  const int n = robot.dof();

  // Gravity as an upward acceleration of the base.
  spatial::Vector6d vPrev = spatial::Vector6d::Zero();
  spatial::Vector6d aPrev;
  aPrev << 0.0, 0.0, 0.0, -robot.gravity;
  for (int i = 0; i < n; ++i) {
    data.v[i] = vPrev + data.S[i] * qd(i);
    data.a[i] = aPrev + data.S[i] * qdd(i) + crossMotion(data.v[i], data.S[i]) * qd(i);
    const spatial::Vector6d h = data.inertia[i] * data.v[i];
    data.f[i] = data.inertia[i] * data.a[i] + crossForce(data.v[i], h);
    vPrev = data.v[i];
    aPrev = data.a[i];
  }
  if (tipWrench) {
    const Eigen::Vector3d p = data.kin.tool.translation();
    const Eigen::Vector3d force = tipWrench->head<3>();
    data.f[n - 1].head<3>() += tipWrench->tail<3>() + p.cross(force);
    data.f[n - 1].tail<3>() += force;
  }
  data.tau.resize(n);
  for (int i = n - 1; i >= 0; --i) {
    data.tau(i) = data.S[i].dot(data.f[i]);
    if (i > 0) data.f[i - 1] += data.f[i];
  }
  addDriveTorques(robot, qd, qdd, data.tau);
  return data.tau;
}

const JointMatrix& massMatrix(const Robot& robot, DynamicsData& data,
                              const Eigen::Ref<const Eigen::VectorXd>& q) {
  updateDynamicsGeometry(robot, data, q);
  const int n = robot.dof();
  data.M.resize(n, n);
  spatial::Inertia composite;
  for (int j = n - 1; j >= 0; --j) {
    composite += data.inertia[j];
    const spatial::Vector6d F = composite * data.S[j];
    for (int i = 0; i <= j; ++i) {
      const double mij = data.S[i].dot(F);
      data.M(i, j) = mij;
      data.M(j, i) = mij;
    }
  }
  for (int i = 0, m = std::min(n, static_cast<int>(robot.drives.size())); i < m; ++i)
    if (const Drive* drive = robot.drive(i)) data.M(i, i) += drive->armature();
  return data.M;
}

const JointMatrix& coriolisMatrix(const Robot& robot, DynamicsData& data,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd) {
  requireSize(robot, qd, "qd");
  updateDynamicsGeometry(robot, data, q);
  const int n = robot.dof();
  // World-frame spatial quantities: body velocities v_b, axis rates dS_i/dt = v_i x S_i,
  // momenta h_b = I_b v_b, composite inertias Ic_j = sum_{b >= j} I_b and momenta
  // Hc_j = sum_{b >= j} h_b.
  std::array<spatial::Vector6d, kMaxJoints> Sdot, h, Hc;
  spatial::Vector6d vPrev = spatial::Vector6d::Zero();
  for (int i = 0; i < n; ++i) {
    data.v[i] = vPrev + data.S[i] * qd(i);
    Sdot[i] = crossMotion(data.v[i], data.S[i]);
    h[i] = data.inertia[i] * data.v[i];
    vPrev = data.v[i];
  }
  spatial::Inertia composite;
  spatial::Vector6d momentum = spatial::Vector6d::Zero();
  for (int j = n - 1; j >= 0; --j) {
    composite += data.inertia[j];
    momentum += h[j];
    data.composite[j] = composite;
    Hc[j] = momentum;
  }
  // The Christoffel form C = 1/2 dM/dt + 1/2 (D - D^T), where D = d(M qd)/dq at fixed qd, built
  // from M_kj = S_k . Ic_max(k,j) S_j and (M qd)_k = S_k . Hc_k:
  // - dM_kj/dt (k <= j) = dS_k . Ic_j S_j + S_k . W_j + S_k . Ic_j dS_j, with
  //   W_j = sum_{b >= j} (v_b x* I_b S_j - I_b (v_b x S_j)) (the rate of change of Ic_j on S_j);
  // - moving q_j turns every body b >= j about S_j: dh_b/dq_j = S_j x* h_b - I_b (S_j x v_j),
  //   so D_kj = -S_k . Ic_k (S_j x v_j) for j <= k (the axis terms cancel) and
  //   D_kj = S_k . (S_j x* Hc_j - Ic_j (S_j x v_j)) for j > k.
  std::array<spatial::Vector6d, kMaxJoints> W, turn;
  for (int j = 0; j < n; ++j) {
    W[j].setZero();
    for (int b = j; b < n; ++b) {
      const spatial::Inertia& Ib = data.inertia[b];
      W[j] += crossForce(data.v[b], Ib * data.S[j]) - Ib * crossMotion(data.v[b], data.S[j]);
    }
    turn[j] = crossMotion(data.S[j], data.v[j]); // S_j x v_j
  }
  JointMatrix& C = data.C;
  C.setZero(n, n);
  for (int k = 0; k < n; ++k)
    for (int j = k; j < n; ++j) {
      const spatial::Vector6d F = data.composite[j] * data.S[j];
      const double mdot = Sdot[k].dot(F) + data.S[k].dot(W[j]) +
                          data.S[k].dot(data.composite[j] * Sdot[j]);
      C(k, j) += 0.5 * mdot;
      if (j != k) C(j, k) += 0.5 * mdot;
    }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      const double Dkj =
          j <= k ? -data.S[k].dot(data.composite[k] * turn[j])
                 : data.S[k].dot(crossForce(data.S[j], Hc[j]) - data.composite[j] * turn[j]);
      C(k, j) += 0.5 * Dkj;
      C(j, k) -= 0.5 * Dkj;
    }
  return C;
}

const JointVector& gravityTorques(const Robot& robot, DynamicsData& data,
                                  const Eigen::Ref<const Eigen::VectorXd>& q) {
  const int n = robot.dof();
  JointVector zero = JointVector::Zero(n);
  rnea(robot, data, q, zero, zero);
  data.G = data.tau;
  return data.G;
}

} // namespace ms
