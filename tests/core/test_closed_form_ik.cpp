// Closed-form IK (ik/closed_form_ik.hpp) against its oracles: forward kinematics of every
// returned solution, the joint values that made the target (they must be among the solutions),
// the numeric solver's multi-start (every branch it finds must be a closed-form one), and the
// families' detection on presets and on random DH tables of each family in both conventions.

#include "ik/closed_form_ik.hpp"

#include "analysis/task_analysis.hpp"
#include "ik/ik_solver.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace ms::test {
namespace {

using std::numbers::pi;

/// The waypoint at the tool pose of q, constraining `rows`.
Waypoint targetAt(const Robot& robot, const JointVector& q, ComponentMask rows) {
  const Eigen::Isometry3d T = toolPose(robot, q);
  Waypoint w;
  w.position = T.translation();
  w.constrained = rows;
  if (rows.anyOrientation()) w.rpy = rpyFromRotation(T.linear());
  w.tolerance = 1e-6;
  w.orientationTolerance = 1e-6;
  return w;
}

/// Its full pose, or its position.
Waypoint targetAt(const Robot& robot, const JointVector& q, bool pose) {
  return targetAt(robot, q, pose ? ComponentMask::fullPose() : ComponentMask::position());
}

/// x, y, z and the yaw (a SCARA's rows).
ComponentMask positionAndYaw() {
  ComponentMask m = ComponentMask::position();
  m.set(ComponentMask::Yaw);
  return m;
}

JointVector randomWithinLimits(std::mt19937_64& rng, const Robot& robot) {
  JointVector q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints[static_cast<std::size_t>(i)];
    const double lo = std::isfinite(j.lower) ? j.lower : (j.isRevolute() ? -pi : -1.0);
    const double hi = std::isfinite(j.upper) ? j.upper : (j.isRevolute() ? pi : 1.0);
    q(i) = uniform(rng, lo, hi);
  }
  return q;
}

struct Tally {
  int poses = 0, solutions = 0, found = 0, singular = 0;
};

/// Solves `count` random reachable targets constraining `rows`; every solution reaches its
/// target to 1e-10 of the robot's size and the joint values that made it are among the
/// solutions (a joint that does not move the constrained rows keeps the start: start from q).
Tally checkRandomTargets(const Robot& robot, ComponentMask rows, int count, std::uint64_t seed) {
  const IkFamily family = detectIkFamily(robot);
  std::mt19937_64 rng(seed);
  std::vector<ClosedFormSolution> solutions;
  solutions.reserve(8);
  Tally t;
  for (int k = 0; k < count; ++k) {
    const JointVector q = randomWithinLimits(rng, robot);
    const bool pose = rows == ComponentMask::fullPose();
    const Waypoint target = targetAt(robot, q, rows);
    EXPECT_TRUE(closedFormApplies(family, robot, target)) << robot.name;
    const int n = solveClosedForm(family, robot, target, pose ? JointVector() : q, solutions);
    ++t.poses;
    t.solutions += n;
    bool generating = false;
    const Eigen::Isometry3d want = toolPose(robot, q);
    for (const ClosedFormSolution& s : solutions) {
      const Eigen::Isometry3d got = toolPose(robot, s.q);
      EXPECT_LT((got.translation() - want.translation()).norm(), 1e-10 * family.scale)
          << robot.name << " pose " << k;
      if (pose) {
        EXPECT_LT((got.linear() - want.linear()).cwiseAbs().maxCoeff(), 1e-10);
      } else if (rows.anyOrientation()) {
        EXPECT_LT(std::abs(std::remainder(rpyFromRotation(got.linear())(2) -
                                          rpyFromRotation(want.linear())(2), 2 * pi)), 1e-10);
      }
      EXPECT_TRUE(s.q.allFinite());
      for (int i = 0; i < robot.dof(); ++i) {
        const Joint& j = robot.joints[static_cast<std::size_t>(i)];
        EXPECT_GE(s.q(i), j.lower);
        EXPECT_LE(s.q(i), j.upper);
      }
      generating = generating || IkSolver::sameSolution(robot, s.q, q, 1e-6);
      t.singular += s.singular ? 1 : 0;
    }
    t.found += generating ? 1 : 0;
    EXPECT_TRUE(generating) << robot.name << " pose " << k << ": " << n << " solutions, none is q";
  }
  return t;
}

Tally checkRandomTargets(const Robot& robot, bool pose, int count, std::uint64_t seed) {
  return checkRandomTargets(robot, pose ? ComponentMask::fullPose() : ComponentMask::position(),
                            count, seed);
}

TEST(ClosedFormIk, PresetsAreRecognised) {
  EXPECT_EQ(detectIkFamily(loadPreset("puma560.json")).description(),
            "elbow arm (axes 2 and 3 parallel) with a spherical wrist");
  EXPECT_EQ(detectIkFamily(loadPreset("stanford.json")).description(),
            "shoulder arm (axes 1 and 2 meet) with a spherical wrist");
  EXPECT_EQ(detectIkFamily(loadPreset("thesis-a-angular-3dof.json")).positioning,
            PositioningFamily::Elbow);
  EXPECT_EQ(detectIkFamily(loadPreset("ur5.json")).description(),
            "UR-like arm (axes 2 to 4 parallel, axes 5 and 6 meet)");
  EXPECT_EQ(detectIkFamily(loadPreset("thesis-b-scara.json")).description(),
            "SCARA-like arm (parallel axes, a stroke along them)");
  // The FANUC as the thesis models it has its wrist axes 0.64 m and 0.1 m apart (a4, a5): no
  // family; so has the thesis' generated tube welder.
  EXPECT_FALSE(detectIkFamily(loadPreset("thesis-d-fanuc.json")).any());
  EXPECT_FALSE(detectIkFamily(loadPreset("thesis-d-star.json")).any());
}

TEST(ClosedFormIk, PresetsReachEveryRandomPoseWithEveryBranch) {
  struct Case {
    const char* file;
    bool pose;
    int fewest, most; // branches per pose over the sample
  };
  for (const Case& c : {Case{"puma560.json", true, 1, 8}, Case{"stanford.json", true, 1, 8},
                        Case{"ur5.json", true, 1, 8},
                        Case{"thesis-a-angular-3dof.json", false, 1, 4},
                        Case{"thesis-b-scara.json", false, 1, 2}}) {
    SCOPED_TRACE(c.file);
    const Robot robot = loadPreset(c.file);
    const Tally t = checkRandomTargets(robot, c.pose, 1000, 7);
    EXPECT_EQ(t.found, t.poses);
    EXPECT_GE(t.solutions, t.poses * c.fewest);
    EXPECT_LE(t.solutions, t.poses * c.most);
    std::printf("%s: %d poses, %.2f solutions per pose within the limits\n", c.file, t.poses,
                static_cast<double>(t.solutions) / t.poses);
  }
}

// The first solution given a start is the branch nearest it in joint space (radians, each
// revolute value on its turn nearest the start), over every branch: the contract PTP segments
// rest on (sorted modulo 2 pi, the first was often a branch the limits send the long way). Starts near a random solution, targets random within the limits.
TEST(ClosedFormIk, TheFirstSolutionIsTheBranchNearestTheStart) {
  for (const char* file : {"puma560.json", "stanford.json", "ur5.json", "thesis-a-angular-3dof.json",
                           "thesis-b-scara.json"}) {
    SCOPED_TRACE(file);
    const Robot robot = loadPreset(file);
    const IkFamily family = detectIkFamily(robot);
    const bool pose = robot.dof() == 6;
    std::mt19937_64 rng(11);
    std::vector<ClosedFormSolution> all, one;
    all.reserve(8);
    one.reserve(8);
    int wrong = 0, tried = 0;
    for (int k = 0; k < 300; ++k) {
      const JointVector goal = randomWithinLimits(rng, robot);
      const JointVector start = randomWithinLimits(rng, robot);
      const Waypoint target = targetAt(robot, goal, pose ? ComponentMask::fullPose() : ComponentMask::position());
      const int n = solveClosedForm(family, robot, target, start, all);
      if (n == 0) continue;
      ++tried;
      double nearest = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i)
        nearest = std::min(nearest, (all[static_cast<std::size_t>(i)].q - start).norm());
      EXPECT_NEAR((all.front().q - start).norm(), nearest, 1e-9) << k;
      // Asked for one, it gives one of them (the nearest arm's nearest wrist: fast, for warm
      // starts; not always the nearest branch, which is why a PTP end asks for every branch).
      ASSERT_EQ(solveClosedForm(family, robot, target, start, one, 1), 1);
      bool among = false;
      for (int i = 0; i < n; ++i)
        among = among || (one.front().q - all[static_cast<std::size_t>(i)].q).norm() < 1e-9;
      EXPECT_TRUE(among) << k;
      wrong += (one.front().q - start).norm() > nearest + 1e-9;
    }
    std::printf("%s: the first of one is not the nearest branch in %d of %d\n", file, wrong, tried);
  }
}

/// A random DH table of a family, in either convention, with random lengths, offsets, signs,
/// base and tool. `twist(k)` and `length(k)` set the twist and the common normal's length
/// between the axes of joints k and k+1 (0-based), wherever the convention keeps them.
struct FamilyRobot {
  Robot robot;
  explicit FamilyRobot(std::mt19937_64& rng, int dof, const std::vector<JointType>& types) {
    RandomRobotOptions o;
    o.minDof = o.maxDof = dof;
    o.prismaticProbability = 0.0;
    robot = randomRobot(rng, o);
    for (int i = 0; i < dof; ++i) {
      Joint& j = robot.joints[static_cast<std::size_t>(i)];
      j.type = types[static_cast<std::size_t>(i)];
      if (!j.isRevolute()) {
        j.d = 0.0;
        j.theta = uniform(rng, -pi, pi);
        j.offset = uniform(rng, 0.2, 0.5);
      }
    }
  }
  bool modified() const { return robot.convention == DhConvention::Modified; }
  Joint& between(int k) { return robot.joints[static_cast<std::size_t>(modified() ? k + 1 : k)]; }
  void twist(int k, double alpha) { between(k).alpha = alpha; }
  void length(int k, double a) { between(k).a = a; }
  /// No offset along axis k between the common normals to its neighbours (the axes k-1, k, k+1
  /// then meet in one point when both normals have zero length).
  void noOffsetAlong(int k) { robot.joints[static_cast<std::size_t>(k)].d = 0.0; }
};

TEST(ClosedFormIk, RandomTablesOfEachFamilyInBothConventions) {
  std::mt19937_64 rng(11);
  const auto R = JointType::Revolute, P = JointType::Prismatic;
  const double right = pi / 2;
  int built = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Elbow: axes 2 and 3 parallel, axis 1 at a random angle to them, any offsets.
    FamilyRobot elbow(rng, 3, {R, R, R});
    elbow.twist(0, uniform(rng, 0.3, 2.8));
    elbow.twist(1, 0.0);
    // Shoulder with a revolute or a prismatic third joint: axes 1 and 2 meet.
    FamilyRobot shoulder(rng, 3, {R, R, trial % 2 ? P : R});
    shoulder.twist(0, trial % 3 ? right : uniform(rng, 0.3, 2.8));
    shoulder.length(0, 0.0);
    // SCARA: axes 1 and 2 parallel, the stroke along them.
    FamilyRobot scara(rng, 3, {R, R, P});
    scara.twist(0, 0.0);
    scara.twist(1, 0.0);
    // Six joints: an elbow or shoulder arm with a spherical wrist.
    FamilyRobot six(rng, 6, {R, R, trial % 2 ? P : R, R, R, R});
    six.twist(0, right);
    if (trial % 2) {
      six.length(0, 0.0);
    } else {
      six.twist(1, 0.0);
    }
    six.length(3, 0.0);
    six.length(4, 0.0);
    six.noOffsetAlong(4);
    six.twist(3, trial % 4 < 2 ? -right : uniform(rng, 0.4, 2.7));
    six.twist(4, right);
    const struct {
      FamilyRobot* arm;
      PositioningFamily family;
      bool wrist;
    } cases[] = {{&elbow, PositioningFamily::Elbow, false},
                 {&shoulder, PositioningFamily::Shoulder, false},
                 {&scara, PositioningFamily::None, false},
                 {&six, trial % 2 ? PositioningFamily::Shoulder : PositioningFamily::Elbow, true}};
    for (const auto& c : cases) {
      const Robot& robot = c.arm->robot;
      SCOPED_TRACE("trial " + std::to_string(trial) + (c.arm->modified() ? " modified" : " standard"));
      const IkFamily f = detectIkFamily(robot);
      ASSERT_EQ(f.positioning, c.family);
      ASSERT_EQ(f.sphericalWrist, c.wrist);
      // A three-joint SCARA is of the Parallel family (planar and SCARA-like arms).
      ASSERT_EQ(f.parallel, c.family == PositioningFamily::None);
      const Tally t = checkRandomTargets(robot, c.wrist, 25, 100 + trial);
      EXPECT_EQ(t.found, t.poses);
      ++built;
    }
  }
  EXPECT_EQ(built, 160);
}

/// Base and first twist such that the axes of a table whose twists are 0 run along +z or -z:
/// the yaw is then the sum of the turns (with the sign).
void axesAlongZ(std::mt19937_64& rng, Robot& robot, bool down) {
  robot.base.linear() = Eigen::AngleAxisd(uniform(rng, -pi, pi), Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(down ? pi : 0.0, Eigen::Vector3d::UnitX())
                            .toRotationMatrix();
  if (robot.convention == DhConvention::Modified) robot.joints[0].alpha = 0.0;
}

TEST(ClosedFormIk, RandomTablesOfTheParallelAndUrLikeFamilies) {
  std::mt19937_64 rng(23);
  const auto R = JointType::Revolute, P = JointType::Prismatic;
  ComponentMask planeAndYaw; // x, y and the yaw: the height is not constrained
  planeAndYaw.set(ComponentMask::X);
  planeAndYaw.set(ComponentMask::Y);
  planeAndYaw.set(ComponentMask::Yaw);
  int built = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Planar two-link arm, axes at any angle: x, y and z.
    FamilyRobot planar2(rng, 2, {R, R});
    planar2.twist(0, 0.0);
    // Planar three-link arm along z: x, y and the yaw.
    FamilyRobot planar3(rng, 3, {R, R, R});
    planar3.twist(0, 0.0);
    planar3.twist(1, 0.0);
    axesAlongZ(rng, planar3.robot, trial % 2 == 1);
    // Four-joint SCARA, the stroke anywhere in the chain, axes along +-z: x, y, z and the yaw.
    std::vector<JointType> types{R, R, R};
    types.insert(types.begin() + trial % 4, P);
    FamilyRobot scara(rng, 4, types);
    for (int k = 0; k < 3; ++k)
      scara.twist(k, 0.0);
    axesAlongZ(rng, scara.robot, trial % 3 == 0);
    // UR-like: axes 2 to 4 parallel, axes 5 and 6 meet, any offsets along the axes.
    FamilyRobot ur(rng, 6, {R, R, R, R, R, R});
    ur.twist(0, trial % 2 ? pi / 2 : uniform(rng, 0.3, 2.8));
    ur.twist(1, 0.0);
    ur.twist(2, 0.0);
    ur.twist(3, trial % 2 ? pi / 2 : uniform(rng, 0.3, 2.8));
    ur.twist(4, trial % 2 ? -pi / 2 : uniform(rng, 0.3, 2.8));
    ur.length(4, 0.0);
    const struct {
      FamilyRobot* arm;
      ComponentMask rows;
      const char* family;
    } cases[] = {{&planar2, ComponentMask::position(), "planar arm (parallel axes)"},
                 {&planar3, planeAndYaw, "planar arm (parallel axes)"},
                 {&scara, positionAndYaw(), "SCARA-like arm (parallel axes, a stroke along them)"},
                 {&ur, ComponentMask::fullPose(), "UR-like arm (axes 2 to 4 parallel, axes 5 and 6 meet)"}};
    for (const auto& c : cases) {
      const Robot& robot = c.arm->robot;
      SCOPED_TRACE("trial " + std::to_string(trial) + " " + c.family +
                   (c.arm->modified() ? " modified" : " standard"));
      ASSERT_EQ(detectIkFamily(robot).description(), c.family);
      const Tally t = checkRandomTargets(robot, c.rows, 25, 300 + trial);
      EXPECT_EQ(t.found, t.poses);
      ++built;
    }
  }
  EXPECT_EQ(built, 160);
}

TEST(ClosedFormIk, TheThesisScaraSolvesItsIkTableInClosedForm) {
  // ../shared/reference/seed-cases.md, robot B (Table 4.2.7): q = (76.628 deg, 243.6122 deg,
  // 63.054 deg, 1 m) reaches (3, 1, -1). Joint 3 does not move the tool point: it keeps the
  // start's value, and joints 1, 2 and 4 come out as the thesis printed them.
  const Robot b = loadPreset("thesis-b-scara.json");
  const double deg = pi / 180.0;
  JointVector thesis(4);
  thesis << 76.628 * deg, 243.6122 * deg, 63.054 * deg, 1.0;
  Waypoint w;
  w.position = {3.0, 1.0, -1.0};
  std::vector<ClosedFormSolution> out;
  ASSERT_EQ(solveClosedForm(detectIkFamily(b), b, w, thesis, out), 2);
  bool printed = false;
  for (const ClosedFormSolution& s : out) {
    EXPECT_LT((toolPose(b, s.q).translation() - w.position).norm(), 1e-9);
    EXPECT_EQ(s.q(2), thesis(2));
    printed = printed || IkSolver::sameSolution(b, s.q, thesis, 1e-4);
  }
  EXPECT_TRUE(printed);
}

TEST(ClosedFormIk, AGeneralTableIsNoFamily) {
  std::mt19937_64 rng(5);
  RandomRobotOptions o;
  o.minDof = o.maxDof = 6;
  int none = 0;
  for (int k = 0; k < 50; ++k)
    none += detectIkFamily(randomRobot(rng, o)).any() ? 0 : 1;
  EXPECT_EQ(none, 50);
  // Nor is a general table of two to four joints.
  o.minDof = 2;
  o.maxDof = 4;
  for (int k = 0; k < 50; ++k)
    EXPECT_FALSE(detectIkFamily(randomRobot(rng, o)).any());
}

TEST(ClosedFormIk, EveryBranchTheNumericMultiStartFindsIsAClosedFormOne) {
  for (const char* file : {"puma560.json", "stanford.json", "ur5.json"}) {
    SCOPED_TRACE(file);
    const Robot robot = loadPreset(file);
    IkOptions numeric;
    numeric.closedForm = false;
    numeric.enumerate = true;
    numeric.restarts = 300;
    numeric.maxSolutions = 16;
    numeric.distinctTolerance = 1e-4;
    IkSolver multiStart(numeric), closed;
    IkOptions all;
    all.enumerate = true;
    closed.setOptions(all);
    std::mt19937_64 rng(3);
    int equal = 0;
    const int poses = 25;
    int compared = 0;
    for (int k = 0; k < poses; ++k) {
      const JointVector q = randomWithinLimits(rng, robot);
      // Near the wrist singularity a numeric solution within the waypoint's tolerance may sit
      // 1e-3 rad along the nearly free direction (joints 4 and 6) from the exact branch.
      if (std::abs(std::sin(q(4))) < 0.05) continue;
      ++compared;
      const Waypoint target = targetAt(robot, q, true);
      const IkResult exact = closed.solve(robot, target, {});
      ASSERT_TRUE(exact.closedForm);
      const std::vector<IkSolution> branches = exact.solutions;
      const IkResult& found = multiStart.solve(robot, target, {});
      for (const IkSolution& s : found.solutions) {
        bool known = false;
        for (const IkSolution& b : branches)
          known = known || IkSolver::sameSolution(robot, s.q, b.q, 1e-3);
        EXPECT_TRUE(known) << "pose " << k << ": the numeric solver found a branch the closed form "
                           << "did not: " << s.q.transpose() << " (closed form: "
                           << branches.size() << ")";
      }
      equal += found.solutions.size() == branches.size() ? 1 : 0;
    }
    std::printf("%s: the multi-start found as many branches as the closed form at %d of %d poses\n",
                file, equal, compared);
    EXPECT_GE(compared, poses * 8 / 10);
    EXPECT_GE(equal, compared * 8 / 10);
  }
}

TEST(ClosedFormIk, SingularConfigurationsGiveFiniteFlaggedSolutions) {
  const Robot puma = loadPreset("puma560.json");
  JointVector q(6);
  q << 0.3, -0.4, 0.5, 0.7, 0.0, -0.2; // joint 5 at 0: axes 4 and 6 aligned
  const IkFamily f = detectIkFamily(puma);
  std::vector<ClosedFormSolution> out;
  const Waypoint wristSingular = targetAt(puma, q, true);
  ASSERT_GT(solveClosedForm(f, puma, wristSingular, JointVector(), out), 0);
  bool flagged = false;
  for (const ClosedFormSolution& s : out) {
    EXPECT_TRUE(s.q.allFinite());
    EXPECT_LT((toolPose(puma, s.q).translation() - wristSingular.position).norm(), 1e-10);
    flagged = flagged || s.singular;
  }
  EXPECT_TRUE(flagged);

  // UR5 with joint 5 at 0: axis 6 along axes 2 to 4, joints 2-4 and 6 share one turn.
  const Robot ur5 = loadPreset("ur5.json");
  JointVector qu(6);
  qu << 0.3, -1.2, 1.4, -0.5, 0.0, 0.8;
  const Waypoint urSingular = targetAt(ur5, qu, true);
  const IkFamily fu = detectIkFamily(ur5);
  ASSERT_GT(solveClosedForm(fu, ur5, urSingular, qu, out), 0);
  int marked = 0;
  for (const ClosedFormSolution& s : out) {
    EXPECT_TRUE(s.q.allFinite());
    marked += s.singular ? 1 : 0;
    EXPECT_LT((toolPose(ur5, s.q).translation() - urSingular.position).norm(), 1e-10);
  }
  EXPECT_GE(marked, 1); // the branches of this shoulder; the other shoulder's are regular
  // Joint 6 keeps the start's value, so the start itself is a solution.
  EXPECT_TRUE(IkSolver::sameSolution(ur5, out.front().q, qu, 1e-9));

  // Next to the wrist singularities, where the subproblems give the roots to about 1e-8 only:
  // every solution reaches the pose to 1e-10 (refined by damped Newton steps), the generating
  // one is among them, and within 1.4e-6 rad the solutions are marked.
  for (const Robot* arm : {&puma, &ur5}) {
    for (const double near : {1e-7, 1e-6, 1e-5}) {
      SCOPED_TRACE(arm->name + " joint 5 at " + std::to_string(near));
      JointVector qn = arm == &puma ? q : qu;
      qn(4) = near;
      const Waypoint target = targetAt(*arm, qn, true);
      const int n = solveClosedForm(detectIkFamily(*arm), *arm, target, JointVector(), out);
      EXPECT_GE(n, 2);
      bool generating = false, anyMarked = false;
      for (const ClosedFormSolution& s : out) {
        EXPECT_TRUE(s.q.allFinite());
        EXPECT_LT((toolPose(*arm, s.q).translation() - target.position).norm(), 1e-10);
        EXPECT_LE(s.orientationError, 1e-10);
        generating = generating || IkSolver::sameSolution(*arm, s.q, qn, 1e-7);
        anyMarked = anyMarked || s.singular;
      }
      EXPECT_EQ(anyMarked, near < 1.4e-6);
      EXPECT_TRUE(generating);
    }
  }

  // The thesis' 3-DOF arm stretched (q3 = 0): elbow up and down coincide.
  const Robot arm = loadPreset("thesis-a-angular-3dof.json");
  const IkFamily fa = detectIkFamily(arm);
  JointVector stretched(3);
  stretched << 0.4, -0.6, 0.0;
  const Waypoint far = targetAt(arm, stretched, false);
  ASSERT_GT(solveClosedForm(fa, arm, far, JointVector(), out), 0);
  for (const ClosedFormSolution& s : out) {
    EXPECT_TRUE(s.singular);
    EXPECT_LT((toolPose(arm, s.q).translation() - far.position).norm(), 1e-9);
  }
  // Just beyond the reach: no closed-form solution, and the solver reports it unreachable.
  Waypoint beyond = far;
  beyond.position = far.position * (1.0 + 1e-6);
  EXPECT_EQ(solveClosedForm(fa, arm, beyond, JointVector(), out), 0);
  IkSolver solver;
  const IkResult& r = solver.solve(arm, beyond, {});
  EXPECT_FALSE(r.closedForm);
  EXPECT_NE(r.status, IkStatus::Converged);
  // Just inside: solved.
  Waypoint inside = far;
  inside.position = far.position * (1.0 - 1e-6);
  EXPECT_GT(solveClosedForm(fa, arm, inside, JointVector(), out), 0);
}

TEST(ClosedFormIk, JointLimitsDropBranchesAndChooseTheTurn) {
  Robot arm = loadPreset("thesis-a-angular-3dof.json");
  JointVector q(3);
  q << 0.4, -0.6, 1.1;
  const Waypoint target = targetAt(arm, q, false);
  const IkFamily f = detectIkFamily(arm);
  std::vector<ClosedFormSolution> out;
  const int unlimited = solveClosedForm(f, arm, target, JointVector(), out);
  ASSERT_EQ(unlimited, 4);
  // Elbow only on one side: half of the branches remain.
  arm.joints[2].lower = 0.0;
  arm.joints[2].upper = pi;
  const int limited = solveClosedForm(f, arm, target, JointVector(), out);
  EXPECT_EQ(limited, 2);
  for (const ClosedFormSolution& s : out)
    EXPECT_GE(s.q(2), 0.0);
  // Without limits, each revolute value is the turn nearest the start's.
  Robot free = loadPreset("thesis-a-angular-3dof.json");
  JointVector start = q;
  start(0) += 2 * pi;
  start(1) -= 4 * pi;
  ASSERT_GT(solveClosedForm(detectIkFamily(free), free, target, start, out), 0);
  bool nearest = false;
  for (const ClosedFormSolution& s : out) {
    EXPECT_LE(std::abs(s.q(0) - start(0)), pi + 1e-12);
    EXPECT_LE(std::abs(s.q(1) - start(1)), pi + 1e-12);
    nearest = nearest || (s.q - start).norm() < 1e-9;
  }
  EXPECT_TRUE(nearest);
  // A joint whose range is [2 pi, 3 pi]: the value is shifted by a whole turn into it.
  Robot turned = loadPreset("thesis-a-angular-3dof.json");
  turned.joints[0].lower = 2 * pi;
  turned.joints[0].upper = 3 * pi;
  ASSERT_GT(solveClosedForm(detectIkFamily(turned), turned, target, JointVector(), out), 0);
  for (const ClosedFormSolution& s : out) {
    EXPECT_GE(s.q(0), 2 * pi);
    EXPECT_LE(s.q(0), 3 * pi);
  }
}

TEST(ClosedFormIk, TheAnalysisSaysWhichSolverItUsed) {
  const Robot puma = loadPreset("puma560.json");
  std::mt19937_64 rng(9);
  Task task;
  for (int k = 0; k < 4; ++k)
    task.waypoints.push_back(targetAt(puma, randomWithinLimits(rng, puma), true));
  const TaskAnalysis closed = analyzeTask(puma, task);
  EXPECT_EQ(closed.reachedCount, 4);
  for (const WaypointAnalysis& w : closed.waypoints) {
    EXPECT_TRUE(w.closedForm);
    EXPECT_GE(w.solutionsFound, 1);
  }
  EXPECT_EQ(closed.ikFamily, "elbow arm (axes 2 and 3 parallel) with a spherical wrist");
  AnalysisOptions numeric;
  numeric.ik.closedForm = false;
  const TaskAnalysis searched = analyzeTask(puma, task, numeric);
  for (const WaypointAnalysis& w : searched.waypoints)
    EXPECT_FALSE(w.closedForm);
  // The thesis' robot C on the plate is redundant on positions: numeric, and said so.
  const Robot c = loadPreset("thesis-c-angular-6dof.json");
  const Project plate = loadProject(resource("examples/thesis-plate.json"));
  const TaskAnalysis redundant = analyzeTask(c, plate.task);
  for (const WaypointAnalysis& w : redundant.waypoints)
    EXPECT_FALSE(w.closedForm);
  // The thesis' SCARA on the same plate: joint 3 does not move the tool point, so every
  // waypoint is solved in closed form (joint 3 warm-started from waypoint to waypoint).
  const TaskAnalysis scara = analyzeTask(loadPreset("thesis-b-scara.json"), plate.task);
  EXPECT_EQ(scara.closedFormCount, static_cast<int>(plate.task.waypoints.size()));
  EXPECT_EQ(scara.reachedCount, static_cast<int>(plate.task.waypoints.size()));
}

} // namespace
} // namespace ms::test
