// Inverse kinematics: FK -> IK -> FK round trips, the thesis' plate task, unreachable and
// singular targets, joint limits, warm starts, and enumeration of distinct solutions.

#include "ik/evonorm_ik.hpp"
#include "ik/ik_solver.hpp"
#include "test_support.hpp"

namespace ms::test {
namespace {

/// The numeric solver that these tests test (closed forms: test_closed_form_ik.cpp).
IkOptions levenbergMarquardt() {
  IkOptions o;
  o.closedForm = false;
  return o;
}


JointVector randomWithinLimits(const Robot& r, std::mt19937_64& rng) {
  JointVector q(r.dof());
  for (int i = 0; i < r.dof(); ++i) {
    const Joint& j = r.joints[i];
    const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
    const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
    q(i) = uniform(rng, lo, hi);
  }
  return q;
}

Waypoint poseOf(const Eigen::Isometry3d& X, double tol) {
  Waypoint w;
  w.position = X.translation();
  w.rpy = rpyFromRotation(X.linear());
  w.constrained = ComponentMask::fullPose();
  w.tolerance = tol;
  w.orientationTolerance = tol;
  return w;
}

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, FkIkFkOnRandomReachableFullPoses) {
  const Robot robot = loadPreset(GetParam());
  std::mt19937_64 rng(71);
  IkOptions options = levenbergMarquardt();
  options.restarts = 50;
  IkSolver solver(options);
  constexpr int kTargets = 400;
  int converged = 0;
  for (int k = 0; k < kTargets; ++k) {
    const JointVector qTrue = randomWithinLimits(robot, rng);
    const Waypoint target = poseOf(toolPose(robot, qTrue), 1e-6);
    const IkResult& r = solver.solve(robot, target, {});
    if (r.status != IkStatus::Converged) continue;
    ++converged;
    // The reported solution really reaches the target: an independent FK and error.
    const PoseError e = poseError(toolPose(robot, r.best.q), target);
    EXPECT_LE(e.position, 1e-6);
    EXPECT_LE(e.orientation, 1e-6);
    for (int i = 0; i < robot.dof(); ++i) {
      EXPECT_GE(r.best.q(i), robot.joints[i].lower);
      EXPECT_LE(r.best.q(i), robot.joints[i].upper);
    }
  }
  EXPECT_GE(converged, static_cast<int>(0.995 * kTargets)) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Presets, RoundTrip,
                         ::testing::Values("puma560.json", "ur5.json",
                                           "thesis-c-angular-6dof.json"));

TEST(Ik, PositionOnlyPlateTaskWithThreeDofAndScara) {
  const Project p = loadProject(resource("examples/thesis-plate.json"));
  for (const char* name : {"angular-3dof", "scara-4dof", "angular-6dof"}) {
    const Robot& robot = p.robot(name);
    IkSolver solver(levenbergMarquardt());
    for (std::size_t w = 0; w < p.task.waypoints.size(); ++w) {
      const IkResult& r = solver.solve(robot, p.task.waypoints[w], {});
      EXPECT_EQ(r.status, IkStatus::Converged) << name << " waypoint " << w + 1;
      EXPECT_LE((toolPose(robot, r.best.q).translation() - p.task.waypoints[w].position).norm(),
                1e-3);
    }
  }
}

TEST(Ik, TargetsOutsideTheWorkspaceAreUnreachableWithTheClosestPose) {
  const Robot robot = loadPreset("thesis-a-angular-3dof.json"); // reach 6 m from the origin
  std::mt19937_64 rng(72);
  IkSolver solver(levenbergMarquardt());
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d dir =
        Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized();
    Waypoint target;
    target.position = uniform(rng, 6.5, 20.0) * dir;
    const IkResult& r = solver.solve(robot, target, {});
    EXPECT_EQ(r.status, IkStatus::Unreachable) << "target " << target.position.transpose();
    // The closest pose is the stretched arm pointing at the target.
    EXPECT_NEAR(r.best.positionError, target.position.norm() - 6.0, 1e-3);
    EXPECT_NEAR((r.reached.translation() - 6.0 * dir).norm(), 0.0, 2e-2);
    EXPECT_TRUE(r.best.q.allFinite());
  }
}

TEST(Ik, TargetsJustBeyondReachAreNotReachedAndJustWithinAre) {
  // The thesis' arm reaches 6 m from the origin. A target a few tolerances beyond the sphere is
  // out of reach (the closest pose misses it by more than the tolerance); one just inside the
  // tolerance band counts as reached. A residual accepted at 10 tolerances would pass the first.
  const Robot robot = loadPreset("thesis-a-angular-3dof.json");
  std::mt19937_64 rng(9);
  IkSolver solver(levenbergMarquardt());
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d dir =
        Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -0.5, 0.5))
            .normalized();
    Waypoint beyond;
    beyond.tolerance = 1e-3;
    beyond.position = (6.0 + 3 * beyond.tolerance) * dir;
    const IkResult& out = solver.solve(robot, beyond, {});
    EXPECT_NE(out.status, IkStatus::Converged) << beyond.position.transpose();
    EXPECT_GT(out.best.positionError, beyond.tolerance);
    Waypoint within = beyond;
    within.position = (6.0 + 0.5 * within.tolerance) * dir;
    const IkResult& in = solver.solve(robot, within, {});
    EXPECT_EQ(in.status, IkStatus::Converged) << within.position.transpose();
    EXPECT_LE(in.best.positionError, within.tolerance);
  }
}

TEST(Ik, ATargetBeyondTheReachBoundSkipsTheRestarts) {
  // The thesis' arm: the bound (sum of hypot(a, d), tool) is its true reach, 6 m.
  const Robot robot = loadPreset("thesis-a-angular-3dof.json");
  IkSolver solver(levenbergMarquardt());
  const Eigen::Vector3d dir = Eigen::Vector3d(0.6, 0.0, 0.8);
  Waypoint w;
  w.tolerance = 1e-3;
  w.position = (6.0 + 1.01e-3) * dir; // just beyond the bound plus the tolerance
  EXPECT_TRUE(IkSolver::beyondReach(robot, w));
  const IkResult& far = solver.solve(robot, w, {});
  EXPECT_TRUE(far.beyondReach);
  EXPECT_EQ(far.starts, 1); // one start for the closest pose, no restarts
  EXPECT_EQ(far.status, IkStatus::Unreachable);
  EXPECT_NEAR(far.best.positionError, 1.01e-3, 1e-4);
  w.position = (6.0 + 0.99e-3) * dir; // within the tolerance of the sphere: may be reached
  EXPECT_FALSE(IkSolver::beyondReach(robot, w));
  EXPECT_EQ(solver.solve(robot, w, {}).status, IkStatus::Converged);
  // Only the constrained components count: y and z of a far x.
  Waypoint partial;
  partial.position = Eigen::Vector3d(100.0, 0.0, 1.0);
  partial.constrained = ComponentMask();
  partial.constrained.set(ComponentMask::Y);
  partial.constrained.set(ComponentMask::Z);
  EXPECT_FALSE(IkSolver::beyondReach(robot, partial));
  // A stroke without limits reaches anywhere; with limits its largest extent counts.
  Robot scara = loadPreset("thesis-b-scara.json");
  Waypoint deep;
  deep.position = Eigen::Vector3d(1.0, 0.0, -50.0);
  EXPECT_FALSE(IkSolver::beyondReach(scara, deep));
  scara.joints[3].lower = 0.0;
  scara.joints[3].upper = 2.0;
  EXPECT_TRUE(IkSolver::beyondReach(scara, deep));
}

TEST(Ik, AfterTheClosedFormFindsNoSolutionOnlyAFewRestartsAreTried) {
  // 1e-4 beyond the 3-DOF arm's reach, tolerance 1e-3: no exact solution, so the closed form
  // finds none; the numeric solver still reaches it within the tolerance, with at most
  // kRestartsAfterClosedForm restarts (24 are configured).
  const Robot robot = loadPreset("thesis-a-angular-3dof.json");
  IkOptions o;
  o.restarts = 24;
  IkSolver solver(o);
  Waypoint w;
  w.tolerance = 1e-3;
  w.position = (6.0 + 1e-4) * Eigen::Vector3d(0.0, 0.6, -0.8);
  const IkResult& r = solver.solve(robot, w, {});
  EXPECT_FALSE(r.closedForm);
  EXPECT_FALSE(r.beyondReach);
  EXPECT_LE(r.starts, kRestartsAfterClosedForm);
  EXPECT_EQ(r.status, IkStatus::Converged);
  EXPECT_TRUE(r.closedFormApplies);
  // A membership test asks the closed form alone: unreachable at once, no numeric start.
  o.numericAfterClosedForm = false;
  IkSolver exact(o);
  const IkResult& e = exact.solve(robot, w, {});
  EXPECT_EQ(e.status, IkStatus::Unreachable);
  EXPECT_EQ(e.starts, 0);
  EXPECT_TRUE(e.closedFormApplies);
  EXPECT_FALSE(e.closedForm);
  // Within reach it still solves in closed form.
  w.position = (6.0 - 1e-4) * Eigen::Vector3d(0.0, 0.6, -0.8);
  EXPECT_TRUE(exact.solve(robot, w, {}).closedForm);
}

Waypoint planarTarget(double x, double y) {
  Waypoint w;
  w.position = Eigen::Vector3d(x, y, 0);
  w.constrained = ComponentMask();
  w.constrained.set(ComponentMask::X);
  w.constrained.set(ComponentMask::Y);
  w.tolerance = 1e-9;
  return w;
}

TEST(Ik, TargetAtTheSingularStretchedPoseGivesAClearStatusAndNoNaN) {
  const Robot robot = planar2R(1.0, 1.0);
  IkSolver solver(levenbergMarquardt());
  for (double tol : {1e-3, 1e-9}) {
    Waypoint target = planarTarget(2.0, 0.0);
    target.tolerance = tol;
    const IkResult& r = solver.solve(robot, target, {});
    EXPECT_TRUE(r.status == IkStatus::Converged || r.status == IkStatus::Singular ||
                r.status == IkStatus::Unreachable)
        << ikStatusName(r.status);
    EXPECT_TRUE(r.best.q.allFinite());
    EXPECT_TRUE(std::isfinite(r.best.positionError));
    EXPECT_LT(r.best.positionError, 1e-3); // it gets there, however slowly
    if (r.status != IkStatus::Converged) {
      EXPECT_GT(r.best.positionError, tol);
    }
  }
}

TEST(Ik, EnumerationFindsElbowUpAndElbowDown) {
  const Robot robot = planar2R(1.0, 0.8);
  IkOptions o = levenbergMarquardt();
  o.enumerate = true;
  o.restarts = 30;
  IkSolver solver(o);
  const IkResult& r = solver.solve(robot, planarTarget(1.2, 0.5), {});
  ASSERT_EQ(r.status, IkStatus::Converged);
  ASSERT_EQ(r.solutions.size(), 2u);
  // Closed form: cos(q2) = (x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2), q2 = +-acos(...).
  const double c2 = (1.2 * 1.2 + 0.5 * 0.5 - 1.0 - 0.64) / (2 * 0.8);
  const double q2 = std::acos(c2);
  EXPECT_NEAR(std::abs(r.solutions[0].q(1)), q2, 1e-6);
  EXPECT_NEAR(std::abs(r.solutions[1].q(1)), q2, 1e-6);
  EXPECT_LT(r.solutions[0].q(1) * r.solutions[1].q(1), 0.0); // one up, one down
}

TEST(Ik, JointLimitThatBlocksTheTargetIsReported) {
  Robot robot = planar2R(1.0, 1.0);
  robot.joints[0].lower = -0.2;
  robot.joints[0].upper = 0.2;
  robot.joints[1].lower = -0.1;
  robot.joints[1].upper = 0.1;
  IkSolver solver(levenbergMarquardt());
  const IkResult& r =
      solver.solve(robot, planarTarget(0.0, 2.0), {}); // straight up: needs q1 = 90 deg
  EXPECT_EQ(r.status, IkStatus::JointLimit) << ikStatusName(r.status);
  EXPECT_NEAR(r.best.q(0), 0.2, 1e-9);
}

TEST(Ik, WarmStartAtTheSolutionConvergesAtOnce) {
  const Robot robot = loadPreset("puma560.json");
  std::mt19937_64 rng(73);
  IkSolver solver(levenbergMarquardt());
  for (int k = 0; k < 20; ++k) {
    const JointVector q = randomWithinLimits(robot, rng);
    const Waypoint target = poseOf(toolPose(robot, q), 1e-6);
    const JointVector starts[] = {q};
    const IkResult& r = solver.solve(robot, target, starts);
    EXPECT_EQ(r.status, IkStatus::Converged);
    EXPECT_EQ(r.starts, 1);
    EXPECT_EQ(r.iterations, 0);
  }
}

TEST(Ik, PartialOrientationConstraint) {
  // SCARA: position and yaw only (it cannot tilt its tool).
  const Robot robot = loadPreset("thesis-b-scara.json");
  std::mt19937_64 rng(74);
  IkSolver solver(levenbergMarquardt());
  for (int k = 0; k < 50; ++k) {
    JointVector q(4);
    q << uniform(rng, -M_PI, M_PI), uniform(rng, -M_PI, M_PI), uniform(rng, -M_PI, M_PI),
        uniform(rng, 0.2, 1.5);
    Waypoint target = poseOf(toolPose(robot, q), 1e-6);
    target.constrained = ComponentMask::position();
    target.constrained.set(ComponentMask::Yaw);
    const IkResult& r = solver.solve(robot, target, {});
    ASSERT_EQ(r.status, IkStatus::Converged);
    const Eigen::Vector3d rpy = rpyFromRotation(r.reached.linear());
    EXPECT_NEAR(std::remainder(rpy.z() - target.rpy->z(), 2 * M_PI), 0.0, 1e-6);
  }
}

TEST(Ik, WrongSizeOfStartIsRefused) {
  const Robot robot = planar2R(1, 1);
  IkSolver solver(levenbergMarquardt());
  const JointVector starts[] = {JointVector::Zero(3)};
  EXPECT_THROW(solver.solve(robot, planarTarget(1, 1), starts), std::invalid_argument);
}

TEST(Ik, SameSeedSameAnswer) {
  const Robot robot = loadPreset("thesis-c-angular-6dof.json");
  Waypoint target;
  target.position = Eigen::Vector3d(2.0, 2.0, -1.0);
  IkSolver a, b;
  const JointVector qa = a.solve(robot, target, {}).best.q;
  const JointVector qb = b.solve(robot, target, {}).best.q;
  EXPECT_TRUE(compareMatrices(qa, qb, 0.0));
}

TEST(EvoNormIk, ReachesAPlateWaypointApproximately) {
  const Project p = loadProject(resource("examples/thesis-plate.json"));
  const Robot& robot = p.robot("angular-3dof");
  Waypoint target = p.task.waypoints[0];
  target.tolerance = 1e-2;
  EvoNormOptions o;
  o.population = 100;
  o.generations = 150;
  const IkResult r = solveIkEvoNorm(robot, target, o);
  EXPECT_EQ(r.status, IkStatus::Converged) << r.best.positionError;
  EXPECT_LT((toolPose(robot, r.best.q).translation() - target.position).norm(), 1e-2);
  // With the task's own 1 mm tolerance the thesis-style search is reported honestly.
  const IkResult tight = solveIkEvoNorm(robot, p.task.waypoints[0], o);
  EXPECT_EQ(tight.status == IkStatus::Converged, tight.best.positionError <= 1e-3);
}

} // namespace
} // namespace ms::test
