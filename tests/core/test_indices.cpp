// The six indices against closed forms and invariances.

#include "indices/indices.hpp"
#include "kinematics/jacobian.hpp"
#include "test_support.hpp"

#include <Eigen/SVD>

namespace ms::test {
namespace {

Robot planarArm(std::initializer_list<double> lengths, double mass = 1.0) {
  Robot r;
  r.name = "planar";
  for (double l : lengths) {
    Joint j;
    j.a = l;
    r.joints.push_back(j);
    Link link;
    link.mass = mass;
    link.com = Eigen::Vector3d(-l / 2, 0, 0);
    link.inertia = Eigen::Vector3d(0, mass * l * l / 12, mass * l * l / 12).asDiagonal();
    r.links.push_back(link);
  }
  return r;
}

ComponentMask planarRows() {
  ComponentMask m;
  m.set(ComponentMask::X);
  m.set(ComponentMask::Y);
  return m;
}

TEST(Indices, Planar2RManipulabilityIsL1L2SinTheta2) {
  const double l1 = 0.8, l2 = 0.5;
  const Robot r = planarArm({l1, l2});
  IndexData data;
  for (double t2 : {-2.5, -0.7, 0.3, 1.2, 2.9}) {
    Eigen::VectorXd q(2);
    q << 0.4, t2;
    const IndexValues v = evaluateIndices(r, data, q, {planarRows(), 1.0});
    EXPECT_NEAR(v.km, l1 * l2 * std::abs(std::sin(t2)), 1e-14);
    EXPECT_NEAR(v.fm, 1.0 / (l1 * l2 * std::abs(std::sin(t2))), 1e-9);
    EXPECT_EQ(v.rows, 2);
    EXPECT_EQ(v.rank, 2);
  }
}

TEST(Indices, Planar2RIsIsotropicWhenL1IsSqrt2L2At135Degrees) {
  const double l2 = 0.5;
  const Robot r = planarArm({std::sqrt(2.0) * l2, l2});
  IndexData data;
  Eigen::VectorXd q(2);
  q << 0.3, 3 * M_PI / 4;
  const IndexValues v = evaluateIndices(r, data, q, {planarRows(), 1.0});
  EXPECT_NEAR(v.cn, 1.0, 1e-12);
  EXPECT_NEAR(v.cnFrobenius, 1.0, 1e-12);
  // Isotropic: both singular values equal l2 (J J^T = l2^2 I).
  EXPECT_NEAR(v.msv, l2, 1e-12);
  q(1) = M_PI / 2;
  EXPECT_GT(evaluateIndices(r, data, q, {planarRows(), 1.0}).cn, 1.5);
}

TEST(Indices, SingularConfigurationIsFlaggedNotNaN) {
  const Robot r = planarArm({1.0, 1.0});
  IndexData data;
  Eigen::VectorXd q(2);
  q << 0.2, 0.0; // stretched
  const IndexValues v = evaluateIndices(r, data, q, {planarRows(), 1.0});
  EXPECT_TRUE(v.flags.jacobianSingular);
  EXPECT_TRUE(std::isinf(v.cn));
  EXPECT_EQ(v.km, 0.0);
  EXPECT_EQ(v.msv, 0.0);
  EXPECT_TRUE(std::isinf(v.fm));
  EXPECT_FALSE(std::isnan(v.dm));
  EXPECT_FALSE(std::isnan(v.di));
}

TEST(Indices, FewerThanSixJointsKeepNonZeroManipulability) {
  // A 3-DOF arm on a full-pose task: det(J J^T) of the 6 x 3 Jacobian is 0, but the product
  // of the three singular values is not.
  std::mt19937_64 rng(31);
  const Robot r = randomRobot(rng, {.minDof = 3, .maxDof = 3, .prismaticProbability = 0.0});
  IndexData data;
  const Eigen::VectorXd q = randomVector(rng, 3, M_PI);
  const IndexValues v = evaluateIndices(r, data, q, {ComponentMask::fullPose(), 0.7});
  EXPECT_EQ(v.rows, 6);
  EXPECT_EQ(v.rank, 3);
  Jacobian J;
  geometricJacobian(r, q, data.dyn.kin, J);
  TaskJacobian Jt;
  taskJacobian(J, ComponentMask::fullPose(), 0.7, Jt);
  EXPECT_NEAR((Jt * Jt.transpose()).determinant(), 0.0, 1e-12);
  const double expected = std::sqrt((Jt.transpose() * Jt).determinant());
  EXPECT_GT(v.km, 1e-3);
  EXPECT_NEAR(v.km, expected, 1e-10 * expected);
}

TEST(Indices, DefinitionsAgainstDeterminantForms) {
  // KM = sqrt(det(J J^T)) and DM = sqrt(det(J (M^T M)^-1 J^T)) when rows <= n.
  std::mt19937_64 rng(32);
  for (int k = 0; k < 100; ++k) {
    // Revolute joints only: with fewer than three, a full-pose Jacobian is rank deficient and
    // the determinant forms are rounding noise.
    const Robot r = randomRobot(rng, {.minDof = 6, .maxDof = 7, .prismaticProbability = 0.0});
    const Eigen::VectorXd q = randomVector(rng, r.dof(), M_PI);
    for (ComponentMask rows : {ComponentMask::position(), ComponentMask::fullPose()}) {
      IndexData data;
      const IndexValues v = evaluateIndices(r, data, q, {rows, 0.6});
      ASSERT_FALSE(v.flags.jacobianSingular);
      Jacobian J;
      geometricJacobian(r, q, data.dyn.kin, J);
      TaskJacobian Jt;
      taskJacobian(J, rows, 0.6, Jt);
      const Eigen::MatrixXd Jd = Jt;
      const Eigen::MatrixXd M = massMatrix(r, data.dyn, q);
      EXPECT_NEAR(v.km, std::sqrt((Jd * Jd.transpose()).determinant()), 1e-9 * v.km);
      const Eigen::MatrixXd MtMinv = (M.transpose() * M).inverse();
      const double dm = std::sqrt((Jd * MtMinv * Jd.transpose()).determinant());
      EXPECT_NEAR(v.dm, dm, 1e-7 * dm);
      EXPECT_DOUBLE_EQ(v.fm, 1.0 / v.km);
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jd);
      const auto s = svd.singularValues();
      EXPECT_NEAR(v.cn, s(0) / s(s.size() - 1), 1e-9 * v.cn);
      EXPECT_NEAR(v.msv, s(s.size() - 1), 1e-12);
      const Eigen::MatrixXd A = Jd * Jd.transpose();
      const double cnf = std::sqrt(A.trace() * A.inverse().trace()) / static_cast<double>(A.rows());
      EXPECT_NEAR(v.cnFrobenius, cnf, 1e-8 * cnf);
    }
  }
}

TEST(Indices, ConditionNumberInvariantUnderUniformScaleWithScaledLength) {
  std::mt19937_64 rng(33);
  for (int k = 0; k < 50; ++k) {
    const Robot r = randomRobot(rng, {.minDof = 6, .maxDof = 6, .prismaticProbability = 0.0});
    Robot big = r;
    const double s = 3.7;
    for (Joint& j : big.joints) {
      j.a *= s;
      j.d *= s;
    }
    for (Link& l : big.links)
      l.com *= s;
    big.base.translation() *= s;
    big.tool.translation() *= s;
    const Eigen::VectorXd q = randomVector(rng, 6, M_PI);
    IndexData data;
    const double L = 0.8;
    const IndexValues a = evaluateIndices(r, data, q, {ComponentMask::fullPose(), L});
    const IndexValues b = evaluateIndices(big, data, q, {ComponentMask::fullPose(), s * L});
    EXPECT_NEAR(a.cn, b.cn, 1e-9 * a.cn);
    EXPECT_NEAR(a.cnFrobenius, b.cnFrobenius, 1e-9 * a.cn);
    // Without scaling L the condition number changes: the invariance is not trivial.
    const IndexValues c = evaluateIndices(big, data, q, {ComponentMask::fullPose(), L});
    EXPECT_GT(std::abs(c.cn - a.cn), 1e-6 * a.cn);
  }
}

TEST(Indices, DynamicIsotropyIsZeroForIsotropicMassMatrix) {
  // A Cartesian PPP gantry whose only mass rides on the last joint: M = m I.
  Robot r;
  const double alphas[3] = {-M_PI / 2, -M_PI / 2, 0.0};
  const double thetas[3] = {0.0, -M_PI / 2, 0.0};
  for (int i = 0; i < 3; ++i) {
    Joint j;
    j.type = JointType::Prismatic;
    j.alpha = alphas[i];
    j.theta = thetas[i];
    r.joints.push_back(j);
    r.links.push_back(Link{});
  }
  r.links[2].mass = 4.0;
  IndexData data;
  const Eigen::VectorXd q = Eigen::Vector3d(0.1, 0.2, 0.3);
  const IndexValues v = evaluateIndices(r, data, q, {ComponentMask::position(), 1.0});
  EXPECT_TRUE(compareMatrices(data.dyn.M, 4.0 * Eigen::Matrix3d::Identity(), 1e-14));
  EXPECT_NEAR(v.di, 0.0, 1e-15);
  EXPECT_NEAR(v.cn, 1.0, 1e-14);
  EXPECT_NEAR(v.dm, 1.0 / 64.0, 1e-15); // J is a rotation, M^-1 = I/4

  // Unequal masses: M = diag(a, b, c) with a = m1+m2+m3, b = m2+m3, c = m3.
  r.links[0].mass = 1.0;
  r.links[1].mass = 2.0;
  const IndexValues w = evaluateIndices(r, data, q, {ComponentMask::position(), 1.0});
  const double a = 7, b = 6, c = 4, s = (a * a + b * b + c * c) / (a + b + c);
  const double di = 0.5 * ((a - s) * (a - s) + (b - s) * (b - s) + (c - s) * (c - s)) / (s * s);
  EXPECT_NEAR(w.di, di, 1e-14);
}

TEST(Indices, DynamicIsotropyFollowsItsDefinitionOnFullMassMatrices) {
  // A second check of DI, on coupled (non-diagonal) M of random robots: s = tr(M^2) / tr(M),
  // E = (M - s I) / s, DI = 1/2 of the sum of E_ij^2 over the upper triangle with the diagonal.
  std::mt19937_64 rng(77);
  IndexData data;
  for (int k = 0; k < 20; ++k) {
    const Robot r = randomRobot(rng);
    const Eigen::VectorXd q = randomVector(rng, r.dof(), M_PI);
    const IndexValues v = evaluateIndices(r, data, q, {ComponentMask::position(), 1.0});
    const Eigen::MatrixXd M = data.dyn.M;
    const double s = (M * M).trace() / M.trace();
    const Eigen::MatrixXd E = (M - s * Eigen::MatrixXd::Identity(M.rows(), M.cols())) / s;
    double di = 0.0;
    for (Eigen::Index i = 0; i < E.rows(); ++i)
      for (Eigen::Index j = i; j < E.cols(); ++j)
        di += E(i, j) * E(i, j);
    EXPECT_NEAR(v.di, 0.5 * di, 1e-12 * std::max(1.0, di)) << "robot " << k;
  }
}

TEST(Indices, TheCharacteristicLengthScalesOnlyTheTranslationalRows) {
  // CN of a full-pose task against an SVD of the geometric Jacobian with its v rows divided by L.
  std::mt19937_64 rng(78);
  IndexData data;
  KinematicsData kin;
  Jacobian J;
  for (int k = 0; k < 20; ++k) {
    const Robot r = randomRobot(rng, {.minDof = 6, .maxDof = 6});
    const Eigen::VectorXd q = randomVector(rng, r.dof(), M_PI);
    const double L = uniform(rng, 0.1, 3.0);
    const IndexValues v = evaluateIndices(r, data, q, {ComponentMask::fullPose(), L});
    geometricJacobian(r, q, kin, J);
    Eigen::MatrixXd scaled = J;
    scaled.topRows(3) /= L;
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(scaled).singularValues();
    if (sigma(sigma.size() - 1) < 1e-8 * sigma(0)) continue; // singular: CN is infinite
    EXPECT_NEAR(v.cn, sigma(0) / sigma(sigma.size() - 1), 1e-8 * v.cn) << "robot " << k;
  }
}

TEST(Indices, SingularMassMatrixMakesDmUndefinedAndSaysSo) {
  // The only mass sits on the second joint's axis: M(1, 1) = 0.
  Robot r = planarArm({1.0, 1.0});
  for (Link& l : r.links) {
    l.inertia.setZero();
    l.com.setZero();
  }
  r.links[0].mass = 0.0;
  IndexData data;
  Eigen::VectorXd q(2);
  q << 0.0, 1.0;
  r.links[1].com = Eigen::Vector3d(-1.0, 0, 0); // the second mass sits at the first joint
  const IndexValues v = evaluateIndices(r, data, q, {planarRows(), 1.0});
  EXPECT_TRUE(v.flags.massMatrixSingular);
  EXPECT_TRUE(std::isnan(v.dm));
  EXPECT_FALSE(std::isnan(v.di));
}

TEST(Indices, MasslessRobotFlagsDi) {
  Robot r = planarArm({1.0, 1.0}, 0.0);
  IndexData data;
  Eigen::VectorXd q(2);
  q << 0.0, 1.0;
  const IndexValues v = evaluateIndices(r, data, q, {planarRows(), 1.0});
  EXPECT_TRUE(v.flags.massless);
  EXPECT_TRUE(v.flags.massMatrixSingular);
  EXPECT_TRUE(std::isnan(v.di));
  EXPECT_NEAR(v.km, std::sin(1.0), 1e-14);
}

TEST(Indices, CharacteristicLengthMinimisesMeanConditionNumber) {
  std::mt19937_64 rng(34);
  const Robot r = randomRobot(rng, {.minDof = 6, .maxDof = 6, .prismaticProbability = 0.0});
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 4; ++k)
    qs.push_back(randomVector(rng, 6, M_PI));
  IndexData data;
  const double L = optimalCharacteristicLength(r, data, qs, ComponentMask::fullPose());
  auto mean = [&](double len) {
    double s = 0;
    for (const auto& q : qs)
      s += evaluateIndices(r, data, q, {ComponentMask::fullPose(), len}).cn;
    return s / static_cast<double>(qs.size());
  };
  const double best = mean(L);
  for (double f : {0.5, 0.9, 0.99, 1.01, 1.1, 2.0})
    EXPECT_LE(best, mean(f * L) + 1e-9) << f;
  // Position-only rows need no characteristic length.
  EXPECT_EQ(optimalCharacteristicLength(r, data, qs, ComponentMask::position()), 1.0);
}

TEST(Indices, BadOptionsAreRefused) {
  const Robot r = planarArm({1.0, 1.0});
  IndexData data;
  Eigen::VectorXd q(2);
  q << 0.0, 1.0;
  EXPECT_THROW(evaluateIndices(r, data, q, {ComponentMask(), 1.0}), std::invalid_argument);
  EXPECT_THROW(evaluateIndices(r, data, q, {ComponentMask::fullPose(), 0.0}),
               std::invalid_argument);
  Eigen::VectorXd wrong(3);
  wrong.setZero();
  EXPECT_THROW(evaluateIndices(r, data, wrong, {planarRows(), 1.0}), std::invalid_argument);
}

} // namespace
} // namespace ms::test
