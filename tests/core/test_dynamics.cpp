// Dynamics against second algorithms and defining properties: M from CRBA against M from n RNEA
// calls, RNEA = M qdd + C qd + G, dM/dt - 2C skew-symmetric, tip wrench = J^T w, and a pendulum.

#include "dynamics/dynamics.hpp"
#include "kinematics/jacobian.hpp"
#include "test_support.hpp"

namespace ms::test {
namespace {

TEST(Dynamics, MassMatrixFromCrbaEqualsColumnsFromRnea) {
  std::mt19937_64 rng(21);
  for (int k = 0; k < 200; ++k) {
    Robot r = randomRobot(rng);
    const int n = r.dof();
    const Eigen::VectorXd q = randomVector(rng, n, M_PI);
    DynamicsData data;
    const JointMatrix M = massMatrix(r, data, q);
    r.gravity.setZero();
    Eigen::MatrixXd fromRnea(n, n);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i)
      fromRnea.col(i) = rnea(r, data, q, zero, Eigen::VectorXd::Unit(n, i));
    EXPECT_TRUE(compareMatrices(M, fromRnea, 1e-12)) << "robot " << k;
    EXPECT_TRUE(compareMatrices(M, M.transpose(), 0.0));
  }
}

TEST(Dynamics, RneaEqualsMqddPlusCqdPlusG) {
  std::mt19937_64 rng(22);
  for (int k = 0; k < 200; ++k) {
    const Robot r = randomRobot(rng);
    const int n = r.dof();
    const Eigen::VectorXd q = randomVector(rng, n, M_PI), qd = randomVector(rng, n, 2),
                          qdd = randomVector(rng, n, 3);
    DynamicsData data;
    const JointVector tau = rnea(r, data, q, qd, qdd);
    const JointMatrix M = massMatrix(r, data, q);
    const JointMatrix C = coriolisMatrix(r, data, q, qd);
    const JointVector G = gravityTorques(r, data, q);
    const JointVector sum = M * qdd + C * qd + G;
    EXPECT_TRUE(compareMatrices(sum, tau, 1e-11)) << "robot " << k;
  }
}

TEST(Dynamics, MdotMinusTwoCIsSkewSymmetric) {
  std::mt19937_64 rng(23);
  for (int k = 0; k < 200; ++k) {
    const Robot r = randomRobot(rng);
    const int n = r.dof();
    const Eigen::VectorXd q = randomVector(rng, n, M_PI), qd = randomVector(rng, n, 2);
    DynamicsData data;
    const double h = 1e-6;
    const Eigen::MatrixXd Mp = massMatrix(r, data, q + h * qd);
    const Eigen::MatrixXd Mm = massMatrix(r, data, q - h * qd);
    const Eigen::MatrixXd Mdot = (Mp - Mm) / (2 * h);
    const Eigen::MatrixXd C = coriolisMatrix(r, data, q, qd);
    const Eigen::MatrixXd N = Mdot - 2 * C;
    EXPECT_TRUE(compareMatrices(N, -N.transpose(), 1e-6)) << "robot " << k;
    // And C is not trivially skew itself: dM/dt = C + C^T.
    EXPECT_TRUE(compareMatrices(Mdot, C + C.transpose(), 1e-6)) << "robot " << k;
  }
}

/// The Christoffel-symbol matrix from central differences of M:
/// C_kj = sum_i 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) qd_i.
Eigen::MatrixXd christoffelByDifferences(const Robot& r, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& qd) {
  const int n = r.dof();
  DynamicsData data;
  const double h = 1e-6;
  std::vector<Eigen::MatrixXd> dM(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i) * h;
    const Eigen::MatrixXd plus = massMatrix(r, data, q + e);
    const Eigen::MatrixXd minus = massMatrix(r, data, q - e);
    dM[static_cast<std::size_t>(i)] = (plus - minus) / (2 * h);
  }
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto I = static_cast<std::size_t>(i), J = static_cast<std::size_t>(j),
                   K = static_cast<std::size_t>(k);
        C(k, j) += 0.5 * (dM[I](k, j) + dM[J](k, i) - dM[K](i, j)) * qd(i);
      }
  return C;
}

TEST(Dynamics, CoriolisMatrixIsTheChristoffelOne) {
  // C is not unique (any C with C qd right and dM/dt - 2C skew would pass the tests above);
  // the one reported is the Christoffel-symbol matrix, checked entry by entry.
  std::mt19937_64 rng(25);
  for (int k = 0; k < 100; ++k) {
    const Robot r = randomRobot(rng);
    const Eigen::VectorXd q = randomVector(rng, r.dof(), M_PI), qd = randomVector(rng, r.dof(), 2);
    DynamicsData data;
    const Eigen::MatrixXd C = coriolisMatrix(r, data, q, qd);
    EXPECT_TRUE(compareMatrices(C, christoffelByDifferences(r, q, qd), 1e-6)) << "robot " << k;
  }
  // The Puma 560 at qn = (0, pi/4, pi, 0, pi/4, 0) with qd = (1, 2, 3, 1, 2, 3): the first row
  // a peer reported from the Christoffel form (its non-Christoffel row was -0.155, -3.464, ...).
  const Robot puma = loadPreset("puma560.json");
  Eigen::VectorXd qn(6), qd(6);
  qn << 0, M_PI / 4, M_PI, 0, M_PI / 4, 0;
  qd << 1, 2, 3, 1, 2, 3;
  DynamicsData data;
  const Eigen::MatrixXd C = coriolisMatrix(puma, data, qn, qd);
  EXPECT_TRUE(compareMatrices(C, christoffelByDifferences(puma, qn, qd), 1e-6));
  const double row[6] = {-0.155, -2.046, -0.114, -0.0002, -0.0045, 0.0001};
  for (int j = 0; j < 6; ++j)
    EXPECT_NEAR(C(0, j), row[j], 1e-3) << "C(0, " << j << ")";
}

TEST(Dynamics, TipWrenchAddsJacobianTransposeTimesWrench) {
  std::mt19937_64 rng(24);
  for (int k = 0; k < 100; ++k) {
    const Robot r = randomRobot(rng);
    const int n = r.dof();
    const Eigen::VectorXd q = randomVector(rng, n, M_PI), qd = randomVector(rng, n, 2),
                          qdd = randomVector(rng, n, 3);
    Vector6d w;
    w << randomVector(rng, 6, 10.0);
    DynamicsData data;
    const JointVector free = rnea(r, data, q, qd, qdd);
    const JointVector loaded = rnea(r, data, q, qd, qdd, &w);
    Jacobian J;
    geometricJacobian(r, data.kin, J);
    const JointVector expected = free + J.transpose() * w;
    EXPECT_TRUE(compareMatrices(loaded, expected, 1e-11)) << "robot " << k;
  }
}

TEST(Dynamics, PendulumClosedForm) {
  // One revolute joint about the world z axis turned horizontal by the base: a pendulum of
  // point mass m at distance l, plus a rod-like inertia about its COM.
  Robot r;
  Joint j;
  j.a = 0.0;
  r.joints = {j};
  Link l;
  l.mass = 2.0;
  l.com = Eigen::Vector3d(0.5, 0, 0);
  l.inertia = Eigen::Vector3d(0.0, 0.01, 0.01).asDiagonal();
  r.links = {l};
  r.base.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double g = 9.81, m = 2.0, len = 0.5, Izz = 0.01;
  for (double t : {-1.0, 0.0, 0.7}) {
    Eigen::VectorXd q(1), qd(1), qdd(1);
    q << t;
    qd << 1.3;
    qdd << -0.4;
    DynamicsData data;
    // Base x stays horizontal, base y points up: the COM height is len sin(t).
    const double expected = (Izz + m * len * len) * qdd(0) + m * g * len * std::cos(t);
    EXPECT_NEAR(rnea(r, data, q, qd, qdd)(0), expected, 1e-12);
    EXPECT_NEAR(massMatrix(r, data, q)(0, 0), Izz + m * len * len, 1e-14);
    EXPECT_NEAR(gravityTorques(r, data, q)(0), m * g * len * std::cos(t), 1e-12);
  }
}

TEST(Dynamics, WrongSizesAreRefused) {
  std::mt19937_64 rng(25);
  const Robot r = randomRobot(rng, {.minDof = 3, .maxDof = 3});
  DynamicsData data;
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3), two = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(rnea(r, data, three, two, three), std::invalid_argument);
  EXPECT_THROW(rnea(r, data, three, three, two), std::invalid_argument);
  EXPECT_THROW(massMatrix(r, data, two), std::invalid_argument);
  EXPECT_THROW(coriolisMatrix(r, data, three, two), std::invalid_argument);
}

} // namespace
} // namespace ms::test
