// Forward kinematics and Jacobians against closed forms and finite differences.

#include "kinematics/jacobian.hpp"
#include "test_support.hpp"

namespace ms::test {
namespace {

TEST(ForwardKinematics, Planar2RClosedForm) {
  const Robot r = planar2R(0.7, 0.4);
  for (double t1 : {-2.0, 0.3, 1.1})
    for (double t2 : {-1.5, 0.0, 2.4}) {
      Eigen::VectorXd q(2);
      q << t1, t2;
      const Eigen::Vector3d p = toolPose(r, q).translation();
      EXPECT_NEAR(p.x(), 0.7 * std::cos(t1) + 0.4 * std::cos(t1 + t2), 1e-14);
      EXPECT_NEAR(p.y(), 0.7 * std::sin(t1) + 0.4 * std::sin(t1 + t2), 1e-14);
      EXPECT_NEAR(p.z(), 0.0, 1e-14);
    }
}

TEST(ForwardKinematics, SignAndOffsetEnterTheJointVariable) {
  Robot r = planar2R(1.0, 1.0);
  r.joints[1].sign = -1.0;
  r.joints[1].offset = 0.25;
  Eigen::VectorXd q(2);
  q << 0.4, 0.9;
  const Eigen::Vector3d p = toolPose(r, q).translation();
  const double t2 = -0.9 + 0.25;
  EXPECT_NEAR(p.x(), std::cos(0.4) + std::cos(0.4 + t2), 1e-14);
  EXPECT_NEAR(p.y(), std::sin(0.4) + std::sin(0.4 + t2), 1e-14);
}

TEST(ForwardKinematics, PrismaticJointSlidesAlongZ) {
  Robot r;
  Joint j;
  j.type = JointType::Prismatic;
  j.theta = 0.5;
  j.offset = 0.1;
  j.a = 0.2;
  r.joints = {j};
  r.links.resize(1);
  Eigen::VectorXd q(1);
  q << 0.3;
  const Eigen::Vector3d p = toolPose(r, q).translation();
  EXPECT_NEAR(p.z(), 0.4, 1e-15);
  EXPECT_NEAR(p.x(), 0.2 * std::cos(0.5), 1e-15);
  EXPECT_NEAR(p.y(), 0.2 * std::sin(0.5), 1e-15);
}

TEST(ForwardKinematics, ModifiedAndStandardDescribeTheSameArm) {
  // A planar 2R arm in Craig's convention: row i carries a_{i-1}; the tool adds the last a.
  const Robot standard = planar2R(0.7, 0.4);
  Robot modified = planar2R(0.0, 0.7);
  modified.convention = DhConvention::Modified;
  modified.tool.translation() = Eigen::Vector3d(0.4, 0, 0);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = randomVector(rng, 2, M_PI);
    EXPECT_TRUE(
        compareMatrices(toolPose(modified, q).matrix(), toolPose(standard, q).matrix(), 1e-14));
  }
}

TEST(ForwardKinematics, WrongSizeOfQIsRefused) {
  const Robot r = planar2R(1, 1);
  KinematicsData data;
  Eigen::VectorXd q(3);
  q.setZero();
  try {
    forwardKinematics(r, q, data);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q has 3 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 joints"), std::string::npos) << e.what();
  }
}

/// Central difference of the tool pose: [dp; omega] with omega from dR R^T.
Jacobian numericJacobian(const Robot& r, const Eigen::VectorXd& q, double h) {
  Jacobian J(6, r.dof());
  for (int i = 0; i < r.dof(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp(i) += h;
    qm(i) -= h;
    const Eigen::Isometry3d Xp = toolPose(r, qp), Xm = toolPose(r, qm);
    J.col(i).head<3>() = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::Matrix3d dR = (Xp.linear() - Xm.linear()) / (2 * h);
    const Eigen::Matrix3d W = dR * toolPose(r, q).linear().transpose();
    J.col(i).tail<3>() =
        Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
  }
  return J;
}

TEST(GeometricJacobian, MatchesCentralDifferencesOnRandomRobots) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200; ++k) {
    const Robot r = randomRobot(rng);
    const Eigen::VectorXd q = randomVector(rng, r.dof(), M_PI);
    KinematicsData data;
    Jacobian J;
    geometricJacobian(r, q, data, J);
    EXPECT_TRUE(compareMatrices(J, numericJacobian(r, q, 1e-6), 1e-7)) << "robot " << k;
  }
}

TEST(Rpy, RoundTripAndGimbalLock) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    EXPECT_TRUE(compareMatrices(rotationFromRpy(rpyFromRotation(R)), R, 1e-12));
  }
  for (double pitch : {M_PI / 2, -M_PI / 2}) {
    const Eigen::Matrix3d R = rotationFromRpy(Eigen::Vector3d(0.3, pitch, -0.8));
    const Eigen::Vector3d rpy = rpyFromRotation(R);
    EXPECT_TRUE(rpy.allFinite());
    EXPECT_TRUE(compareMatrices(rotationFromRpy(rpy), R, 1e-12));
  }
}

TEST(Rpy, NearGimbalLockTheAnglesStillReproduceTheRotation) {
  // Pitches just off +-90 degrees, as URDF literals such as 1.57079632679 give them: reading
  // roll and yaw both from the tiny entries of R would be off by about 1e-16 / cos(pitch).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (double off : {0.0, 1e-15, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-7, 1e-5}) {
    for (double side : {1.0, -1.0}) {
      for (int k = 0; k < 20; ++k) {
        const double pitch = side * (M_PI / 2 - off);
        const Eigen::Matrix3d R =
            rotationFromRpy(Eigen::Vector3d(angle(rng), pitch, angle(rng)));
        const Eigen::Vector3d rpy = rpyFromRotation(R);
        const double error = (rotationFromRpy(rpy) - R).cwiseAbs().maxCoeff();
        EXPECT_LT(error, 1e-14) << "pitch " << pitch << " off " << off;
      }
    }
  }
  // The literal of the ROS-Industrial and Kinova files.
  const Eigen::Matrix3d R = rotationFromRpy(Eigen::Vector3d(1.57079632679, 1.57079632679, 0));
  EXPECT_LT((rotationFromRpy(rpyFromRotation(R)) - R).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(AnalyticJacobian, MatchesDifferencesOfRollPitchYaw) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 100; ++k) {
    const Robot r = randomRobot(rng);
    const Eigen::VectorXd q = randomVector(rng, r.dof(), M_PI);
    KinematicsData data;
    Jacobian J, Ja;
    geometricJacobian(r, q, data, J);
    const Eigen::Vector3d rpy = rpyFromRotation(data.tool.linear());
    if (std::abs(std::cos(rpy.y())) < 0.1 || std::abs(std::abs(rpy.x()) - M_PI) < 0.1 ||
        std::abs(std::abs(rpy.z()) - M_PI) < 0.1)
      continue; // near the gimbal lock or the +-pi wrap, differences are meaningless
    analyticJacobianRpy(J, rpy, Ja);
    Jacobian numeric(6, r.dof());
    const double h = 1e-6;
    for (int i = 0; i < r.dof(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp(i) += h;
      qm(i) -= h;
      const Eigen::Isometry3d Xp = toolPose(r, qp), Xm = toolPose(r, qm);
      numeric.col(i).head<3>() = (Xp.translation() - Xm.translation()) / (2 * h);
      numeric.col(i).tail<3>() =
          (rpyFromRotation(Xp.linear()) - rpyFromRotation(Xm.linear())) / (2 * h);
    }
    EXPECT_TRUE(compareMatrices(Ja, numeric, 1e-6)) << "robot " << k;
  }
}

TEST(AnalyticJacobian, RefusesPitchOfNinetyDegrees) {
  Jacobian J = Jacobian::Identity(6, 6);
  Jacobian Ja;
  EXPECT_THROW(analyticJacobianRpy(J, Eigen::Vector3d(0, M_PI / 2, 0), Ja), std::domain_error);
}

} // namespace
} // namespace ms::test
