// Timed paths (trajectory/trajectory.hpp) against closed forms and second computations.
//
// Trapezoid over D with peak speed v and acceleration a: ramps of v / a, T = D / v + v / a when
// D >= v^2 / a; else T = 2 sqrt(D / a) with peak sqrt(D a). Quintic: T = max(1.875 D / v,
// sqrt(10 / sqrt(3) D / a)).
//
// Pendulum: one revolute joint about z, a point mass m at distance l (the link's COM at the
// origin of {S_1}, at the tip), gravity g along -y. The mass is at l (cos q, sin q), its
// potential m g l sin q, so tau = m l^2 qdd + m g l cos q.
//
// Planar 2R arm (lengths l1, l2, joints about z): its position Jacobian is
// [[-l1 s1 - l2 s12, -l2 s12], [l1 c1 + l2 c12, l2 c12]] and det J = l1 l2 sin q2.
//
// Elbow flip: with l1 = l2 = 1 the branch q2 > 0 reaching (x, y) has cos q2 = (x^2 + y^2 - 2)/2
// and q1 = atan2(y, x) - q2 / 2. On the line x = 1 from y = 1 down to y = -1, q1 falls from 0;
// a lower limit q1 >= -0.5 ends this branch where q1(y) = -0.5, and the IK must jump to the
// other one (q2 < 0).

#include "trajectory/trajectory.hpp"

#include "design/design_service.hpp"
#include "design/evaluation.hpp"
#include "dynamics/dynamics.hpp"
#include "io/design_json.hpp"
#include "io/project_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "model/validation.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <numbers>

namespace ms::test {
namespace {

using std::numbers::pi;

Waypoint planar(double x, double y) {
  Waypoint w;
  w.position = {x, y, 0.0};
  w.constrained = planeRows();
  w.tolerance = 1e-6;
  return w;
}

Task pathTask(std::vector<Waypoint> waypoints, SegmentKind kind, double speed, double acc) {
  Task t;
  t.waypoints = std::move(waypoints);
  TaskPath p;
  for (std::size_t i = 0; i + 1 < t.waypoints.size(); ++i) {
    PathSegment s;
    s.kind = kind;
    s.law.speed = speed;
    s.law.acceleration = acc;
    p.segments.push_back(s);
  }
  t.path = p;
  return t;
}

Eigen::Vector3d tip(const Robot& r, const Eigen::VectorXd& q) {
  KinematicsData k;
  forwardKinematics(r, q, k);
  return k.tool.translation();
}

TEST(Trajectory, TheProfilesTimesAndPeaksAreTheirClosedForms) {
  const MotionProfile p = MotionProfile::trapezoid(1.0, 0.5, 1.0);
  EXPECT_DOUBLE_EQ(p.rampTime, 0.5);
  EXPECT_DOUBLE_EQ(p.duration, 1.0 / 0.5 + 0.5 / 1.0);
  EXPECT_DOUBLE_EQ(p.peakSpeed, 0.5);
  EXPECT_DOUBLE_EQ(p.position(p.duration), 1.0);
  EXPECT_DOUBLE_EQ(p.speed(1.25), 0.5);
  EXPECT_DOUBLE_EQ(p.position(0.5), 0.125);
  const MotionProfile s = MotionProfile::trapezoid(0.1, 0.5, 1.0); // never reaches 0.5 m/s
  EXPECT_DOUBLE_EQ(s.duration, 2.0 * std::sqrt(0.1));
  EXPECT_DOUBLE_EQ(s.peakSpeed, std::sqrt(0.1));
  EXPECT_NEAR(s.position(s.duration / 2), 0.05, 1e-15);
  const MotionProfile q = MotionProfile::quinticProfile(1.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(q.duration, std::sqrt(10.0 / std::sqrt(3.0)));
  double peakA = 0.0, peakV = 0.0, integral = 0.0;
  const int steps = 100000;
  for (int i = 0; i <= steps; ++i) {
    const double t = q.duration * i / steps;
    peakA = std::max(peakA, std::abs(q.accelerationAt(t)));
    peakV = std::max(peakV, q.speed(t));
    integral += (i == 0 || i == steps ? 0.5 : 1.0) * q.speed(t) * q.duration / steps;
  }
  EXPECT_NEAR(peakA, 1.0, 1e-6); // the acceleration bound is the binding one here
  EXPECT_NEAR(peakV, 1.875 / q.duration, 1e-9);
  EXPECT_NEAR(integral, 1.0, 1e-9); // the speed integrates to the distance
  TimeLaw law;
  law.duration = 3.0;
  const MotionProfile d = MotionProfile::of(law, 2.0);
  EXPECT_DOUBLE_EQ(d.duration, 3.0);
  EXPECT_DOUBLE_EQ(d.peakSpeed, 1.0); // 1.5 D / T
  EXPECT_NEAR(d.position(3.0), 2.0, 1e-15);
  EXPECT_THROW(MotionProfile::trapezoid(1.0, 0.0, 1.0), std::invalid_argument);
  // Every law of the table is rest to rest over its distance, in its duration: zero speed at
  // both ends, the whole distance at the end, a speed that integrates to the distance and an
  // acceleration that integrates to the speed; over a given duration and within bounds.
  ASSERT_EQ(timeLaws().size(), kTimeLawCount);
  for (const TimeLawInfo* info : timeLaws()) {
    SCOPED_TRACE(std::string(info->name));
    EXPECT_EQ(timeLawFromName(info->name), info->kind);
    EXPECT_EQ(&timeLaw(info->kind), info);
    TimeLaw given;
    given.kind = info->kind;
    given.duration = 2.0;
    for (const MotionProfile& m : {MotionProfile::bounded(info->kind, 0.8, 0.5, 0.7),
                                   MotionProfile::of(given, 0.8)}) {
      ASSERT_GT(m.duration, 0.0);
      EXPECT_EQ(m.law, info->kind);
      EXPECT_EQ(m.speed(0.0), 0.0);
      EXPECT_EQ(m.speed(m.duration), 0.0);
      EXPECT_NEAR(m.position(m.duration), 0.8, 1e-15);
      double distance = 0.0, speed = 0.0, vmax = 0.0, amax = 0.0;
      const int n = 20000;
      const double h = m.duration / n;
      for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) * h; // midpoint rule
        distance += m.speed(t) * h;
        speed += m.accelerationAt(t) * h;
        vmax = std::max(vmax, m.speed(t));
        amax = std::max(amax, std::abs(m.accelerationAt(t)));
        EXPECT_NEAR(m.position(t + 0.5 * h) - m.position(t - 0.5 * h), m.speed(t) * h, 1e-7);
      }
      EXPECT_NEAR(distance, 0.8, 1e-6);
      EXPECT_NEAR(speed, 0.0, 1e-6);
      EXPECT_NEAR(vmax, m.peakSpeed, 1e-4);
      EXPECT_NEAR(amax, m.acceleration, 1e-3);
    }
    EXPECT_LE(MotionProfile::bounded(info->kind, 0.8, 0.5, 0.7).peakSpeed, 0.5 + 1e-12);
    EXPECT_LE(MotionProfile::bounded(info->kind, 0.8, 0.5, 0.7).acceleration, 0.7 + 1e-12);
  }
  EXPECT_FALSE(timeLawFromName("Quintic"));
}

TEST(Trajectory, APendulumsTorqueOnAPtpMoveIsItsFormula) {
  const double m = 2.0, l = 0.8, g = 9.81;
  Robot r;
  r.name = "pendulum";
  Joint j;
  j.a = l;
  r.joints = {j};
  Link link;
  link.mass = m; // a point mass at the tip: the origin of {S_1}
  r.links = {link};
  r.gravity = {0.0, -g, 0.0};
  const double q0 = -0.5, q1 = 1.0;
  const Eigen::Vector3d a = tip(r, Eigen::VectorXd::Constant(1, q0));
  const Eigen::Vector3d b = tip(r, Eigen::VectorXd::Constant(1, q1));
  Task task = pathTask({planar(a.x(), a.y()), planar(b.x(), b.y())}, SegmentKind::Ptp, 1.0, 2.0);
  task.path->start = Eigen::VectorXd::Constant(1, q0);
  TrajectoryOptions o;
  o.timeStep = 0.01;
  const TrajectoryResult res = planTrajectory(r, task, o);
  // |dq| = 1.5 rad at 1 rad/s and 2 rad/s^2: T = 1.5 / 1 + 1 / 2.
  EXPECT_NEAR(res.duration, 2.0, 1e-12);
  ASSERT_EQ(res.samples.size(), 201u);
  EXPECT_TRUE(res.feasible()) << (res.events.empty() ? "" : res.events[0].message);
  const MotionProfile joint = MotionProfile::trapezoid(q1 - q0, 1.0, 2.0);
  double peak = 0.0, sumSquares = 0.0;
  for (const TrajectorySample& s : res.samples) {
    const double q = q0 + joint.position(s.time), qdd = joint.accelerationAt(s.time);
    EXPECT_NEAR(s.q(0), q, 1e-12) << s.time;
    EXPECT_NEAR(s.qd(0), joint.speed(s.time), 1e-12) << s.time;
    const double tau = m * l * l * qdd + m * g * l * std::cos(q);
    // Where the acceleration switches (the ramps' ends) either side's value is right.
    const auto near = [&](double t) {
      return std::abs(s.tau(0) - (m * l * l * joint.accelerationAt(t) + m * g * l * std::cos(q))) < 1e-9;
    };
    EXPECT_TRUE(near(s.time) || near(s.time - 1e-9) || near(s.time + 1e-9))
        << s.time << ": " << s.tau(0) << " vs " << tau;
    peak = std::max(peak, std::abs(tau));
    sumSquares += tau * tau;
  }
  EXPECT_NEAR(res.joints[0].peakEffort, peak, 1e-12);
  EXPECT_NEAR(res.joints[0].peakSpeed, 1.0, 1e-12);
  // RMS over time (trapezoidal weights) against the samples' plain RMS, close at this step.
  EXPECT_NEAR(res.joints[0].rmsEffort, std::sqrt(sumSquares / static_cast<double>(res.samples.size())), 0.02 * peak);
}

TEST(Trajectory, A2RArmOnALinPathStaysOnTheLineWithQdEqualToJInverseXdot) {
  const double l1 = 1.0, l2 = 0.8;
  const Robot r = planar2R(l1, l2);
  const Eigen::Vector3d p0(1.2, 0.3, 0.0), p1(0.6, 1.0, 0.0);
  const Task task = pathTask({planar(p0.x(), p0.y()), planar(p1.x(), p1.y())}, SegmentKind::Lin, 0.4, 1.5);
  TrajectoryOptions o;
  o.timeStep = 0.002;
  const TrajectoryResult res = planTrajectory(r, task, o);
  EXPECT_TRUE(res.feasible()) << (res.events.empty() ? "" : res.events[0].message);
  const MotionProfile& profile = res.profiles.at(0);
  EXPECT_NEAR(res.duration, MotionProfile::trapezoid((p1 - p0).norm(), 0.4, 1.5).duration, 1e-12);
  const Eigen::Vector3d u = (p1 - p0).normalized();
  double worst = 0.0;
  for (std::size_t i = 0; i < res.samples.size(); ++i) {
    const TrajectorySample& s = res.samples[i];
    const Eigen::Vector3d p = tip(r, s.q);
    // On the line, at the distance the time law gives.
    EXPECT_NEAR((p - p0 - u * u.dot(p - p0)).norm(), 0.0, 1e-9) << s.time;
    EXPECT_NEAR(u.dot(p - p0), profile.position(s.time), 1e-9) << s.time;
    if (i == 0 || i + 1 == res.samples.size()) continue;
    const double q1 = s.q(0), q12 = s.q(0) + s.q(1);
    Eigen::Matrix2d J;
    J << -l1 * std::sin(q1) - l2 * std::sin(q12), -l2 * std::sin(q12), l1 * std::cos(q1) + l2 * std::cos(q12),
        l2 * std::cos(q12);
    const Eigen::Vector2d xdot = u.head<2>() * profile.speed(s.time);
    const Eigen::Vector2d qd = J.inverse() * xdot;
    worst = std::max(worst, (qd - s.qd.head<2>()).norm());
  }
  // Three-point differences: O(dt^2) where the speed is smooth, O(dt) at the ramps' ends.
  EXPECT_LT(worst, 5e-3);
  EXPECT_LT(res.velocityConsistency, 5e-3);
  EXPECT_GT(res.indices[0].min, 1.0); // CN along the path
  EXPECT_LE(res.indices[0].min, res.indices[0].mean);
  EXPECT_LE(res.indices[0].mean, res.indices[0].max);
}

TEST(Trajectory, ACircPathStaysOnItsCircleThroughTheViaPoint) {
  const Robot r = planar2R(1.0, 1.0);
  const Eigen::Vector3d c(0.8, 0.4, 0.0);
  const double radius = 0.5;
  const auto on = [&](double phi) { return Eigen::Vector3d(c + radius * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0)); };
  const Eigen::Vector3d a = on(-0.5), via = on(0.7), b = on(2.0);
  Task task = pathTask({planar(a.x(), a.y()), planar(b.x(), b.y())}, SegmentKind::Circ, 0.3, 1.0);
  task.path->segments[0].via = via;
  TrajectoryOptions o;
  o.timeStep = 0.005;
  const TrajectoryResult res = planTrajectory(r, task, o);
  EXPECT_TRUE(res.feasible()) << (res.events.empty() ? "" : res.events[0].message);
  EXPECT_NEAR(res.profiles[0].distance, radius * 2.5, 1e-12); // the arc from -0.5 to 2.0 rad
  double closestToVia = 1e9;
  for (const TrajectorySample& s : res.samples) {
    const Eigen::Vector3d p = tip(r, s.q);
    EXPECT_NEAR((p - c).norm(), radius, 1e-9) << s.time;
    closestToVia = std::min(closestToVia, (p - via).norm());
  }
  EXPECT_LT(closestToVia, 0.3 * o.timeStep); // the arc passes through via
  // A via point on the line of the ends is refused.
  task.path->segments[0].via = 0.5 * (a + b);
  EXPECT_THROW(planTrajectory(r, task, o), std::invalid_argument);
}

TEST(Trajectory, APathThroughTheStretchedPoseIsASingularityAtThatTime) {
  const Robot r = planar2R(1.0, 1.0);
  const Task task = pathTask({planar(1.5, 0.0), planar(2.0, 0.0), planar(1.5, 0.1)}, SegmentKind::Lin, 0.25, 1.0);
  TrajectoryOptions o;
  const TrajectoryResult res = planTrajectory(r, task, o);
  const double T1 = res.segmentStart.at(1);
  bool found = false;
  for (const PathEvent& e : res.events)
    if (e.kind == PathEvent::Kind::Singularity) {
      EXPECT_LE(e.time, T1 + 1e-12);
      EXPECT_GE(e.endTime, T1 - 1e-12);
      EXPECT_LT(e.endTime - e.time, 0.1);
      found = true;
    }
  EXPECT_TRUE(found);
  EXPECT_FALSE(res.feasible());

  // Crossing q2 = 0 in joint space (PTP; the joint limits leave the end only the branch q2 < 0):
  // det J = sin q2 changes sign where q2 = 0, 2/7 of the way (q2 from 0.2 to -0.5), between
  // two samples, and the sign rule alone (1/CN threshold off) finds it.
  Robot limited = planar2R(1.0, 1.0);
  limited.joints[1].lower = -3.0;
  limited.joints[1].upper = 0.3;
  const Eigen::Vector3d a = tip(limited, Eigen::Vector2d(0.2, 0.2));
  const Eigen::Vector3d b = tip(limited, Eigen::Vector2d(-0.1, -0.5));
  Task ptp = pathTask({planar(a.x(), a.y()), planar(b.x(), b.y())}, SegmentKind::Ptp, 1.0, 2.0);
  ptp.path->start = Eigen::Vector2d(0.2, 0.2);
  o.singularInverseCn = 1e-12;
  const TrajectoryResult cross = planTrajectory(limited, ptp, o);
  const MotionProfile& p = cross.profiles.at(0);
  double lo = 0.0, hi = p.duration; // the time the normalised profile reaches 1/3
  for (int i = 0; i < 100; ++i)
    (p.position(0.5 * (lo + hi)) < 0.2 / 0.7 ? lo : hi) = 0.5 * (lo + hi);
  // A joint move through a singular pose is no fault: the joints are interpolated directly.
  EXPECT_TRUE(cross.events.empty()) << cross.events.size();
  EXPECT_TRUE(cross.feasible());
  const auto crossing = std::find_if(cross.samples.begin(), cross.samples.end(),
                                     [](const TrajectorySample& s) { return s.q(1) < 0.0; });
  ASSERT_NE(crossing, cross.samples.end()); // it does pass q2 = 0

  // The same sign rule on a LIN (1/CN threshold off): l1 = l2 folds the arm at the base, and a
  // line through the base crosses q2 = pi smoothly (det J = sin q2 changes sign there, with no
  // branch jump), at x = 0 (no sample falls on the fold itself, where q1 is free).
  Robot folded = planar2R(1.0, 1.0);
  folded.joints[1].lower = -1.0;
  folded.joints[1].upper = 5.0;
  const double x0 = -0.503, x1 = 0.63; // the fold at t = 2.615 s, between two samples
  Task line = pathTask({planar(x0, 0.0), planar(x1, 0.0)}, SegmentKind::Lin, 0.2, 1.0);
  const double q2 = std::acos((x0 * x0 - 2.0) / 2.0); // the fold with q2 < pi
  line.path->start = Eigen::Vector2d(pi - q2 / 2, q2);
  const TrajectoryResult through = planTrajectory(folded, line, o);
  const MotionProfile& lp = through.profiles.at(0);
  double l = 0.0, h = lp.duration; // the time the tool reaches x = 0
  for (int i = 0; i < 100; ++i)
    (lp.position(0.5 * (l + h)) < -x0 ? l : h) = 0.5 * (l + h);
  ASSERT_EQ(through.events.size(), 1u);
  EXPECT_EQ(through.events[0].kind, PathEvent::Kind::Singularity);
  EXPECT_NEAR(through.events[0].time, l, 0.02); // linear interpolation between two samples
}

// A PTP segment ends on the branch nearest its start (docs/trajectory.md): the end joints are
// the IK solution nearest the start joints among every branch an independent solver finds.
// Without a closed form the PTP end was the warm start's convergence, which on a 6R full-pose
// move landed on another branch 3 times in 14 (thesis' angular 6-DOF arm: 3.13 rad of travel
// where 2.28 would do). Now every branch an enumeration with restarts finds is weighed; the
// end travels no farther than the nearest branch an independent solver with more restarts
// finds (within 0.1 rad: two numeric solutions of one branch differ within the tolerance; the
// branches the warm start chose were 0.85 to 1.6 rad farther).
TEST(Trajectory, APtpSegmentOfANumericArmEndsOnTheNearestBranch) {
  for (const char* file : {"thesis-c-angular-6dof.json", "thesis-d-fanuc.json"}) {
    SCOPED_TRACE(file);
    const Robot r = loadProject(resource(std::string("robots/") + file)).robots.front();
    IkOptions all;
    all.enumerate = true;
    all.restarts = 100;
    all.maxSolutions = 16;
    IkSolver solver(all);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-2.5, 2.5);
    int tried = 0;
    for (int i = 0; i < 60; ++i) {
      JointVector qa(r.dof()), qb(r.dof());
      for (int j = 0; j < r.dof(); ++j)
        qa(j) = u(rng), qb(j) = u(rng);
      KinematicsData ka, kb;
      forwardKinematics(r, qa, ka);
      forwardKinematics(r, qb, kb);
      Waypoint wa;
      wa.position = ka.tool.translation();
      wa.rpy = rpyFromRotation(ka.tool.linear());
      wa.constrained = ComponentMask::fullPose();
      Waypoint wb = wa;
      wb.position = kb.tool.translation();
      wb.rpy = rpyFromRotation(kb.tool.linear());
      Task t;
      t.waypoints = {wa, wb};
      TaskPath path;
      PathSegment sg;
      sg.kind = SegmentKind::Ptp;
      sg.law.speed = 1.0;
      sg.law.acceleration = 2.0;
      path.segments = {sg};
      path.start = qa;
      t.path = path;
      TrajectoryOptions o;
      o.timeStep = 0.05;
      const TrajectoryResult res = planTrajectory(r, t, o);
      const IkResult& ik = solver.solve(r, wb, std::span<const JointVector>(&qa, 1));
      if (ik.status != IkStatus::Converged) continue;
      ++tried;
      double nearest = std::numeric_limits<double>::infinity();
      for (const IkSolution& sol : ik.solutions) {
        JointVector q = sol.q;
        for (int j = 0; j < r.dof(); ++j) // on the turn nearest the start
          q(j) += 2 * pi * std::round((qa(j) - q(j)) / (2 * pi));
        nearest = std::min(nearest, (q - qa).norm());
      }
      EXPECT_LE((res.samples.back().q - qa).norm(), nearest + 0.1) << "pair " << i;
    }
    EXPECT_GE(tried, 10);
  }
}

TEST(Trajectory, APtpSegmentEndsOnTheBranchNearestItsStart) {
  const Project p = loadProject(resource("examples/thesis-plate.json"));
  // A planar 2R whose warm-started return from the far point landed on the elbow farther from
  // it, and the plate's robots, out and back along their waypoints.
  std::vector<std::pair<Robot, Task>> cases;
  {
    const Robot r = planar2R(1.0, 0.8);
    const Eigen::Vector2d qa(-1.5, 0.3);
    const Eigen::Vector3d a = tip(r, qa);
    Task t;
    t.waypoints = {planar(a.x(), a.y()), planar(1.2 * std::cos(2.0), 1.2 * std::sin(2.0))};
    TaskPath start;
    start.start = qa;
    t.path = start;
    cases.emplace_back(r, t);
  }
  for (const Robot& robot : p.robots)
    cases.emplace_back(robot, p.task);
  for (const auto& [robot, task] : cases) {
    Task cycle = task;
    for (int w = static_cast<int>(task.waypoints.size()) - 2; w >= 0; --w)
      cycle.waypoints.push_back(task.waypoints[static_cast<std::size_t>(w)]);
    TaskPath path;
    if (task.path) path.start = task.path->start;
    for (std::size_t i = 0; i + 1 < cycle.waypoints.size(); ++i) {
      PathSegment s;
      s.kind = SegmentKind::Ptp;
      s.law.speed = 1.0;
      s.law.acceleration = 2.0;
      path.segments.push_back(s);
    }
    cycle.path = path;
    TrajectoryOptions o;
    o.timeStep = 0.05;
    const TrajectoryResult res = planTrajectory(robot, cycle, o);
    ASSERT_FALSE(res.samples.empty()) << robot.name;
    // Every branch at every end, from a solver of its own with many restarts.
    IkOptions all;
    all.enumerate = true;
    all.restarts = 200;
    all.maxSolutions = 16;
    IkSolver solver(all);
    for (std::size_t k = 0; k < path.segments.size(); ++k) {
      const auto first = std::find_if(res.samples.begin(), res.samples.end(),
                                      [&](const TrajectorySample& s) { return s.segment == static_cast<int>(k); });
      const auto last = std::find_if(res.samples.rbegin(), res.samples.rend(),
                                     [&](const TrajectorySample& s) { return s.segment == static_cast<int>(k); });
      ASSERT_NE(first, res.samples.end());
      const JointVector start = k == 0 ? first->q : (first - 1)->q;
      const JointVector end = last->q;
      const IkResult& r = solver.solve(robot, cycle.waypoints[k + 1], std::span<const JointVector>(&start, 1));
      ASSERT_EQ(r.status, IkStatus::Converged) << robot.name << " segment " << k;
      double nearest = std::numeric_limits<double>::infinity();
      for (const IkSolution& sol : r.solutions) {
        JointVector q = sol.q;
        for (int j = 0; j < robot.dof(); ++j) // unwrapped towards the start
          if (robot.joints[static_cast<std::size_t>(j)].isRevolute())
            q(j) += 2 * pi * std::round((start(j) - q(j)) / (2 * pi));
        nearest = std::min(nearest, (q - start).norm());
      }
      EXPECT_LE((end - start).norm(), nearest + 1e-3) << robot.name << " segment " << k;
    }
  }
}

TEST(Trajectory, AnElbowFlipForcedByAJointLimitIsABranchJumpAtItsTime) {
  Robot r = planar2R(1.0, 1.0);
  r.joints[0].lower = -0.5;
  r.joints[0].upper = 2.0;
  r.joints[1].lower = -3.0;
  r.joints[1].upper = 3.0;
  Task task = pathTask({planar(1.0, 1.0), planar(1.0, -1.0)}, SegmentKind::Lin, 0.5, 2.0);
  task.path->start = Eigen::Vector2d(0.0, pi / 2); // the branch q2 > 0
  TrajectoryOptions o;
  const TrajectoryResult res = planTrajectory(r, task, o);
  // Where the branch q2 > 0 meets q1 = -0.5 (the derivation above), by bisection on y.
  const auto q1Of = [](double y) { return std::atan2(y, 1.0) - 0.5 * std::acos((y * y - 1.0) / 2.0); };
  double lo = 0.0, hi = 1.0; // q1(lo) < -0.5 < q1(hi)
  for (int i = 0; i < 100; ++i)
    (q1Of(0.5 * (lo + hi)) < -0.5 ? lo : hi) = 0.5 * (lo + hi);
  const double distance = 1.0 - lo;
  const MotionProfile& p = res.profiles.at(0);
  double t0 = 0.0, t1 = p.duration;
  for (int i = 0; i < 100; ++i)
    (p.position(0.5 * (t0 + t1)) < distance ? t0 : t1) = 0.5 * (t0 + t1);
  const PathEvent* jump = nullptr;
  for (const PathEvent& e : res.events)
    if (e.kind == PathEvent::Kind::BranchJump && e.joint == 1) jump = &e;
  ASSERT_NE(jump, nullptr);
  EXPECT_GE(jump->time, t0 - 1e-9);
  EXPECT_LE(jump->time, t0 + o.timeStep + 1e-9); // the first sample past the limit
  EXPECT_GT(jump->value, 3.0);                   // q2 from about +1.9 to about -1.9
  EXPECT_EQ(jump->endTime, jump->time);          // one step
  EXPECT_FALSE(res.feasible());
  // Every sample still reaches the path (the other branch does).
  for (const TrajectorySample& s : res.samples)
    EXPECT_TRUE(s.reached) << s.time;
}

// A blended corner: the lines x = 1.2 (up to y = 1) and y = 1 (back to x = 0.5) meet at a
// right angle; with a blend of t = 0.2 m the tool leaves the first line at y = 0.8 on the arc of
// radius t / tan(45 deg) = 0.2 about (1.0, 0.8), a quarter circle, and joins the second line at
// x = 1.0. The path's length is 0.6 + 0.1 pi + 0.5, run by one trapezoid.
TEST(Trajectory, ABlendJoinsTwoLinesByTheirTangentArcWithoutStopping) {
  const Robot r = planar2R(1.0, 1.0);
  Task task = pathTask({planar(1.2, 0.2), planar(1.2, 1.0), planar(0.5, 1.0)}, SegmentKind::Lin, 0.3, 1.0);
  const TrajectoryResult stop = planTrajectory(r, task);
  task.path->segments[0].blend = 0.2;
  TrajectoryOptions o;
  o.timeStep = 0.005;
  const TrajectoryResult res = planTrajectory(r, task, o);
  EXPECT_TRUE(res.feasible()) << (res.events.empty() ? "" : res.events[0].message);
  const double length = 0.6 + 0.1 * pi + 0.5;
  EXPECT_NEAR(res.duration, MotionProfile::trapezoid(length, 0.3, 1.0).duration, 1e-12);
  EXPECT_LT(res.duration, stop.duration); // no stop at the corner
  const Eigen::Vector2d centre(1.0, 0.8);
  for (const TrajectorySample& s : res.samples) {
    const Eigen::Vector3d p = tip(r, s.q);
    const double onFirst = p.y() <= 0.8 ? std::abs(p.x() - 1.2) : 1e9;
    const double onSecond = p.x() <= 1.0 ? std::abs(p.y() - 1.0) : 1e9;
    const double onArc = p.x() >= 1.0 && p.y() >= 0.8 ? std::abs((p.head<2>() - centre).norm() - 0.2) : 1e9;
    EXPECT_LT(std::min({onFirst, onSecond, onArc}), 1e-9) << s.time << ": " << p.transpose();
    EXPECT_EQ(s.segment, s.time < res.segmentStart[1] ? 0 : 1) << s.time;
  }
  // The second segment starts at the arc's middle, where the tool still moves.
  EXPECT_NEAR(res.profiles[1].position(res.segmentStart[1]), 0.6 + 0.05 * pi, 1e-9);
  const auto middle = std::min_element(res.samples.begin(), res.samples.end(),
                                       [&](const TrajectorySample& a, const TrajectorySample& b) {
                                         return std::abs(a.time - res.segmentStart[1]) <
                                                std::abs(b.time - res.segmentStart[1]);
                                       });
  EXPECT_GT(middle->qd.norm(), 0.1);
  EXPECT_LT(res.velocityConsistency, 0.02);
  // A blend only joins LIN to LIN: on a PTP segment or on the last one it is refused.
  task.path->segments[0].kind = SegmentKind::Ptp;
  std::vector<Problem> problems = validate(task);
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].path, "path.segments[0].blend");
  EXPECT_EQ(problems[0].code, ProblemCode::BlendNeedsLin);
  task.path->segments[0].kind = SegmentKind::Lin;
  task.path->segments[1].blend = 0.1;
  EXPECT_EQ(validate(task).at(0).path, "path.segments[1].blend");
  task.path->segments[1].blend = 0.0;
  task.path->segments[0].blend = -0.1;
  EXPECT_EQ(validate(task).at(0).code, ProblemCode::Negative);
  // Through the project file.
  task.path->segments[0].blend = 0.2;
  Project p;
  p.task = task;
  EXPECT_EQ(parseProject(serializeProject(p)).task.path->segments[0].blend, 0.2);
}

TEST(Trajectory, AChainOfThousandsOfBlendedSegmentsIsPlannedAlongItsLines) {
  // 3000 blended LIN segments zigzagging up: one unit, planned in linear time and memory (each
  // segment kept a copy of the whole chain, and every sample searched it from its start).
  const Robot r = planar2R(1.0, 1.0);
  constexpr int kSegments = 3000;
  std::vector<Waypoint> w;
  for (int i = 0; i <= kSegments; ++i)
    w.push_back(planar(1.2 + 0.01 * (i % 2), -0.6 + 1.2 * i / kSegments));
  Task task = pathTask(w, SegmentKind::Lin, 0.2, 2.0);
  for (int i = 0; i + 1 < kSegments; ++i) // the last segment has no LIN after it
    task.path->segments[static_cast<std::size_t>(i)].blend = 0.002;
  TrajectoryOptions o;
  o.timeStep = 0.02;
  const TrajectoryResult res = planTrajectory(r, task, o);
  ASSERT_EQ(res.segmentStart.size(), static_cast<std::size_t>(kSegments));
  int previous = 0;
  for (const TrajectorySample& s : res.samples) {
    // The segment holding the sample, from when each segment starts (found by bisection on
    // the profile, apart from the sampling).
    const auto after = std::upper_bound(res.segmentStart.begin(), res.segmentStart.end(), s.time);
    const int expected = static_cast<int>(after - res.segmentStart.begin()) - 1;
    ASSERT_TRUE(s.segment == expected || std::abs(s.time - res.segmentStart[s.segment + 1 < kSegments ? s.segment + 1 : s.segment]) < 1e-9)
        << s.time << ": segment " << s.segment << ", expected " << expected;
    ASSERT_GE(s.segment, previous);
    previous = s.segment;
    // On its segment's line, or on the blend arc near one of its ends.
    const Eigen::Vector2d a = w[s.segment].position.head<2>(), b = w[s.segment + 1].position.head<2>();
    const Eigen::Vector2d p = s.target.head<2>(), d = (b - a).normalized();
    const double off = std::abs((p - a).x() * d.y() - (p - a).y() * d.x());
    ASSERT_LE(off, 0.002) << s.time << " segment " << s.segment;
  }
  EXPECT_EQ(previous, kSegments - 1);
}

TEST(Trajectory, ThePayloadsTorquesEqualThoseOfTheMergedLastLink) {
  Robot puma = loadPreset("puma560.json");
  puma.tool = transformFromXyzRpy({0.02, -0.01, 0.15}, {0.3, -0.2, 0.5});
  Payload load;
  load.mass = 3.5;
  load.com = {0.01, 0.03, 0.08};
  load.inertia << 0.02, 0.001, -0.002, 0.001, 0.03, 0.0015, -0.002, 0.0015, 0.025;
  // The merge by hand: the payload's COM and inertia in {S_6}, then the parallel-axis theorem.
  Robot merged = puma;
  Link& last = merged.links.back();
  const Eigen::Vector3d c2 = puma.tool.linear() * load.com + puma.tool.translation();
  const Eigen::Matrix3d R = puma.tool.linear();
  const double m = last.mass + load.mass;
  const Eigen::Vector3d c = (last.mass * last.com + load.mass * c2) / m;
  const auto steiner = [](double mass, const Eigen::Vector3d& d) {
    Eigen::Matrix3d S;
    S << d.y() * d.y() + d.z() * d.z(), -d.x() * d.y(), -d.x() * d.z(), -d.x() * d.y(),
        d.x() * d.x() + d.z() * d.z(), -d.y() * d.z(), -d.x() * d.z(), -d.y() * d.z(),
        d.x() * d.x() + d.y() * d.y();
    return Eigen::Matrix3d(mass * S);
  };
  last.inertia = last.inertia + steiner(last.mass, last.com - c) + R * load.inertia * R.transpose() +
                 steiner(load.mass, c2 - c);
  last.com = c;
  last.mass = m;
  std::mt19937_64 rng(17);
  DynamicsData a, b;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = randomVector(rng, 6, pi), qd = randomVector(rng, 6, 2.0),
                          qdd = randomVector(rng, 6, 5.0);
    const JointVector withLoad = torquesWithPayload(puma, a, load, q, qd, qdd);
    const JointVector reference = rnea(merged, b, q, qd, qdd);
    EXPECT_TRUE(compareMatrices(withLoad, reference, 1e-9)) << withLoad.transpose() << "\n"
                                                            << reference.transpose();
    const JointVector viaHelper = rnea(withPayload(puma, load), b, q, qd, qdd);
    EXPECT_TRUE(compareMatrices(viaHelper, reference, 1e-9));
  }
  // No payload: plain RNEA.
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3);
  EXPECT_TRUE(compareMatrices(torquesWithPayload(puma, a, Payload{}, q, q, q), rnea(puma, b, q, q, q), 0.0));
}

TEST(Trajectory, LimitsAreCheckedWithTheirWorstMarginAndPtpStaysWithinVelocityLimits) {
  Robot r = planar2R(1.0, 0.8);
  r.links[0].mass = 2.0;
  r.links[1].mass = 1.0;
  r.joints[0].velocityLimit = 0.3;
  r.joints[1].velocityLimit = 5.0;
  r.joints[0].effortLimit = 1e3;
  r.joints[1].effortLimit = 1e3;
  const Task lin = pathTask({planar(1.2, 0.3), planar(0.6, 1.0)}, SegmentKind::Lin, 0.8, 3.0);
  const TrajectoryResult fast = planTrajectory(r, lin);
  bool velocity = false;
  for (const PathEvent& e : fast.events)
    if (e.kind == PathEvent::Kind::VelocityLimit) {
      EXPECT_EQ(e.joint, 0);
      EXPECT_GT(e.value, 0.3);
      velocity = true;
    }
  EXPECT_TRUE(velocity);
  EXPECT_LT(fast.worstMargin, 0.0);
  EXPECT_EQ(fast.worstJoint, 0);
  EXPECT_FALSE(fast.worstIsEffort);
  EXPECT_NEAR(fast.joints[0].speedMargin, 1.0 - fast.joints[0].peakSpeed / 0.3, 1e-12);
  // PTP takes each joint's velocity limit as its speed bound.
  Task ptp = lin;
  ptp.path->segments[0].kind = SegmentKind::Ptp;
  const TrajectoryResult slow = planTrajectory(r, ptp);
  EXPECT_TRUE(slow.feasible()) << (slow.events.empty() ? "" : slow.events[0].message);
  EXPECT_LE(slow.joints[0].peakSpeed, 0.3 + 1e-12);
  // An effort limit below the gravity torque.
  r.joints[0].effortLimit = 1.0;
  r.gravity = {0.0, -9.81, 0.0};
  const TrajectoryResult heavy = planTrajectory(r, ptp);
  ASSERT_FALSE(heavy.events.empty());
  EXPECT_EQ(heavy.events[0].kind, PathEvent::Kind::EffortLimit);
  EXPECT_TRUE(heavy.worstIsEffort);
}

TEST(Trajectory, ThePathRoundTripsThroughTheProjectFileAndBadOnesAreRefused) {
  Project p;
  p.task.waypoints = {planar(1, 0), planar(0.5, 0.5), planar(0, 1)};
  TaskPath path;
  PathSegment a;
  a.kind = SegmentKind::Ptp;
  a.law.speed = 1.5;
  a.law.acceleration = 3;
  a.law.kind = TimeLawKind::Quintic;
  PathSegment b;
  b.kind = SegmentKind::Circ;
  b.via = {0.3, 0.8, 0.0};
  b.law.duration = 2.5;
  path.segments = {a, b};
  path.payload.mass = 1.25;
  path.payload.com = {0, 0, 0.1};
  path.payload.inertia = Eigen::Matrix3d::Identity() * 0.01;
  path.start = Eigen::Vector2d(0.1, 0.2);
  p.task.path = path;
  const Project q = parseProject(serializeProject(p));
  ASSERT_TRUE(q.task.path);
  ASSERT_EQ(q.task.path->segments.size(), 2u);
  EXPECT_EQ(q.task.path->segments[0].kind, SegmentKind::Ptp);
  EXPECT_EQ(q.task.path->segments[0].law.kind, TimeLawKind::Quintic);
  EXPECT_EQ(q.task.path->segments[1].law.kind, TimeLawKind::Trapezoid);
  EXPECT_EQ(q.task.path->segments[0].law.speed, 1.5);
  EXPECT_EQ(q.task.path->segments[1].kind, SegmentKind::Circ);
  EXPECT_EQ(q.task.path->segments[1].law.duration, 2.5);
  EXPECT_TRUE(compareMatrices(q.task.path->segments[1].via, b.via, 0.0));
  EXPECT_EQ(q.task.path->payload.mass, 1.25);
  EXPECT_TRUE(compareMatrices(q.task.path->payload.inertia, path.payload.inertia, 0.0));
  ASSERT_TRUE(q.task.path->start);
  EXPECT_TRUE(compareMatrices(*q.task.path->start, *path.start, 0.0));

  const auto fails = [](const std::string& pathJson, const std::string& where, const std::string& words) {
    const std::string text = R"({"schema_version": 1, "task": {"waypoints": [{"position": [1, 0, 0]},
        {"position": [0, 1, 0]}], "path": )" + pathJson + "}}";
    try {
      parseProject(text, "t.json");
    } catch (const ProjectError& e) {
      return e.path() == where && std::string(e.what()).find(words) != std::string::npos
                 ? ::testing::AssertionSuccess()
                 : ::testing::AssertionFailure() << e.path() << ": " << e.what();
    }
    return ::testing::AssertionFailure() << "no error";
  };
  EXPECT_TRUE(fails(R"({"segments": []})", "task.path.segments", "needs one per pair"));
  EXPECT_TRUE(fails(R"({"segments": [{"type": "spline"}]})", "task.path.segments[0].type", "\"ptp\", \"lin\" or \"circ\""));
  EXPECT_TRUE(fails(R"({"segments": [{"type": "circ"}]})", "task.path.segments[0]", "needs its \"via\""));
  EXPECT_TRUE(fails(R"({"segments": [{"type": "lin", "via": [0, 0, 0]}]})", "task.path.segments[0].via", "only a \"circ\""));
  EXPECT_TRUE(fails(R"({"segments": [{"speed": -1}]})", "task.path.segments[0].speed", "positive"));
  EXPECT_TRUE(fails(R"({"segments": [{"duration": -1}]})", "task.path.segments[0].duration", "negative"));
  EXPECT_TRUE(fails(R"({"segments": [{}], "payload": {"mass": -1}})", "task.path.payload.mass", "negative"));
  EXPECT_TRUE(fails(R"({"segments": [{}], "payload": {"mass": 1, "inertia": {"ixx": 1}}})",
                    "task.path.payload.inertia", "triangle inequality"));
  // The time law by name, from the table; "quintic": true is the earlier spelling.
  EXPECT_TRUE(fails(R"({"segments": [{"law": "sine"}]})", "task.path.segments[0].law",
                    "must be \"trapezoid\", \"quintic\", not \"sine\""));
  EXPECT_TRUE(fails(R"({"segments": [{"law": "trapezoid", "quintic": true}]})",
                    "task.path.segments[0].quintic", "contradicts"));
  const auto lawOf = [](const std::string& segment) {
    const std::string text = R"({"schema_version": 1, "task": {"waypoints": [{"position": [1, 0, 0]},
        {"position": [0, 1, 0]}], "path": {"segments": [)" + segment + "]}}}";
    return parseProject(text, "t.json").task.path->segments.at(0).law.kind;
  };
  EXPECT_EQ(lawOf("{}"), TimeLawKind::Trapezoid);
  EXPECT_EQ(lawOf(R"({"law": "quintic"})"), TimeLawKind::Quintic);
  EXPECT_EQ(lawOf(R"({"quintic": true})"), TimeLawKind::Quintic);
  EXPECT_EQ(lawOf(R"({"quintic": false})"), TimeLawKind::Trapezoid);
  EXPECT_EQ(lawOf(R"({"law": "quintic", "quintic": true})"), TimeLawKind::Quintic);
  EXPECT_NE(serializeProject(q).find(R"("law": "quintic")"), std::string::npos);
}

} // namespace
} // namespace ms::test

namespace ms::test {
namespace {

/// A planar 2R arm (1 m, 0.8 m) with masses at its links' middles and gravity in its plane.
Robot heavy2R(double m2) {
  Robot r = planar2R(1.0, 0.8);
  r.links[0].mass = 1.0;
  r.links[0].com = {-0.5, 0.0, 0.0};
  r.links[1].mass = m2;
  r.links[1].com = {-0.4, 0.0, 0.0};
  r.gravity = {0.0, -9.81, 0.0};
  return r;
}

TEST(Trajectory, TheSampleCountIsCheckedBeforeAnySampleIsMade) {
  const Robot r = heavy2R(1.0);
  TrajectoryOptions o;
  o.timeStep = 0.05;
  // A tiny speed: about 7e9 samples, refused at once (it used to fill the memory first).
  for (const double speed : {1e-9, 1e-300}) {
    const Task task = pathTask({planar(1.2, 0.3), planar(1.0, 0.6)}, SegmentKind::Lin, speed, 1.0);
    try {
      planTrajectory(r, task, o);
      ADD_FAILURE() << "speed " << speed << " was planned";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("more than 1000000 samples"), std::string::npos)
          << e.what();
    }
    // A design judges such a path as one it cannot plan, not as feasible.
    EXPECT_EQ(evaluatePath(r, task, {}).events, kUnplannablePath) << speed;
  }
  // A duration just beyond the limit: 1,000,002 samples.
  Task slow = pathTask({planar(1.2, 0.3), planar(1.0, 0.6)}, SegmentKind::Lin, 0.25, 1.0);
  slow.path->segments[0].law.duration = 50000.05;
  EXPECT_THROW(planTrajectory(r, slow, o), std::invalid_argument);
  // And an infinite one (a duration of 1e300 s at a step of 1e-300 s overflows any count).
  slow.path->segments[0].law.duration = 1e300;
  o.timeStep = 1e-300;
  EXPECT_THROW(planTrajectory(r, slow, o), std::invalid_argument);
}

TEST(TrajectoryInDesign, PathModeScoresFeasibilityAndThePathsIndexMeans) {
  const Task task = pathTask({planar(1.2, 0.3), planar(1.0, 0.6)}, SegmentKind::Lin, 0.25, 1.0);
  const Robot r = heavy2R(1.0);
  const PathEvaluation path = evaluatePath(r, task, {});
  EXPECT_FALSE(path.drives) << "not asked";
  DesignEvaluation e;
  applyPath(path, e);
  EXPECT_FALSE(e.drives); // not sized
  TrajectoryOptions o;
  o.timeStep = 0.05;
  const TrajectoryResult plan = planTrajectory(r, task, o);
  EXPECT_EQ(e.pathEvents, 0);
  for (std::size_t k = 0; k < kIndexCount; ++k)
    EXPECT_EQ(e.indices[k], plan.indices[k].mean) << k;
  // Without a path the plan cannot be made: the most events, no index.
  Task bare = task;
  bare.path.reset();
  DesignEvaluation none;
  applyPath(evaluatePath(r, bare, {}), none);
  EXPECT_EQ(none.pathEvents, kUnplannablePath);
  EXPECT_TRUE(std::isnan(none.indices[0]));

  // The weighted fitness: the waypoints first, then the path, then the indices.
  FitnessSettings s;
  s.fitness = FitnessForm::Weighted;
  s.useIndex.fill(false);
  s.path.use = true;
  DesignEvaluation x;
  x.qep = 0.0;
  x.pathEvents = 2;
  EXPECT_EQ(weightedFitness(x, task, s), 1e5 + 2);
  x.pathEvents = 0;
  EXPECT_EQ(weightedFitness(x, task, s), 0.0);
  x.qep = 1.0;
  EXPECT_EQ(weightedFitness(x, task, s), 1e6 + 1.0);
  // NSGA-II: the events right after QEP.
  x.pathEvents = 3;
  const std::vector<double> f = paretoObjectives(x, s);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1], 3.0);
}

TEST(TrajectoryInDesign, APathModeRunFindsAFeasibleMassBelowTheEffortLimit) {
  const Task task = pathTask({planar(1.2, 0.3), planar(1.0, 0.6)}, SegmentKind::Lin, 0.25, 1.0);
  TrajectoryOptions o;
  o.timeStep = 0.05;
  // The effort limit of joint 1: its peak with a 1.2 kg second link.
  const double limit = planTrajectory(heavy2R(1.2), task, o).joints[0].peakEffort;
  Robot templ = heavy2R(2.5);
  templ.joints[0].effortLimit = limit;
  const TrajectoryResult before = planTrajectory(templ, task, o);
  ASSERT_FALSE(before.feasible()); // the template is too heavy
  EXPECT_EQ(before.events[0].kind, PathEvent::Kind::EffortLimit);

  DesignJob job;
  job.templ = templ;
  job.task = task;
  job.threads = 2;
  job.settings.templateRobot = templ.name;
  job.settings.fitness = FitnessForm::Weighted;
  job.settings.useIndex.fill(false);
  job.settings.path.use = true;
  job.settings.population = 12;
  job.settings.generations = 8;
  job.settings.seed = 2;
  job.settings.parameters = {DesignParameter{1, DesignQuantity::Mass, 0.1, 3.0}};
  const DesignRun run = DesignService(job).run();
  ASSERT_EQ(run.bestDesign.size(), 1);
  EXPECT_EQ(run.best.pathEvents, 0);
  EXPECT_LT(run.bestDesign(0), 1.2);
  EXPECT_LT(run.bestFitness, 1e5);
  // The settings survive the project file; the thesis' fitness and a task without a path are
  // refused.
  const DesignRun back = designRunFromJson(designRunToJson(run));
  EXPECT_TRUE(back.settings.path.use);
  EXPECT_EQ(back.settings.path.timeStep, 0.05);
  EXPECT_EQ(back.best.pathEvents, 0);
  job.settings.fitness = FitnessForm::Thesis;
  EXPECT_EQ(validate(job.settings).at(0).code, ProblemCode::PathNeedsWeighted);
  job.settings.fitness = FitnessForm::Weighted;
  job.task.path.reset();
  bool noPath = false;
  for (const Problem& p : validate(job))
    noPath = noPath || p.code == ProblemCode::NoPath;
  EXPECT_TRUE(noPath);
}

} // namespace
} // namespace ms::test
