// Drives (model/drive.hpp), their checks along a path (drive/drive_check.hpp) and the sizing
// (drive/sizing.hpp), against closed forms, KDL and brute force.
//
// Turntable: one revolute joint about z, gravity along -z (so it does no work), a link of
// inertia I_z about the axis, a drive of ratio G, efficiency 1, motor and gearbox inertias J_m,
// J_g and viscous friction B. On q = A sin(w t):
//   tau_out = I qdd + B qd = -I A w^2 sin(w t) + B A w cos(w t),
//   tau_m = tau_out / G + (J_m + J_g) G qdd = a sin(w t) + b cos(w t) with
//   a = -(I / G + (J_m + J_g) G) A w^2 and b = B A w / G,
// so over a period |tau_m| peaks at sqrt(a^2 + b^2) and its RMS is sqrt((a^2 + b^2) / 2); the
// same for tau_out with a = -I A w^2, b = B A w; the motor's speed peaks at G A w.
//
// Pendulum (joint about z, gravity along -y, a point mass m at the tip of a link of length l):
// tau_out = m l^2 qdd + m g l cos q + B qd + F sign(qd), and with efficiency eta the motor gives
// tau_out / (G eta) while it drives the load (tau_out qd >= 0), tau_out eta / G while the load
// drives it, plus (J_m + J_g) G qdd.

#include "drive/drive_check.hpp"
#include "drive/sizing.hpp"

#include "design/design_service.hpp"
#include "dynamics/dynamics.hpp"
#include "io/design_json.hpp"
#include "io/drive_catalogue.hpp"
#include "io/project_file.hpp"
#include "kdl_oracle.hpp"
#include "model/validation.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ms::test {
namespace {

using std::numbers::pi;

Motor motor(const std::string& name, double continuous, double peak, double speed, double mass,
            double inertia = 0.0) {
  Motor m;
  m.name = name;
  m.continuousTorque = continuous;
  m.peakTorque = peak;
  m.maxSpeed = speed;
  m.mass = mass;
  m.rotorInertia = inertia;
  return m;
}

Gearbox gearbox(const std::string& name, double ratio, double rated, double peak, double mass,
                double efficiency = 1.0, double inertia = 0.0) {
  Gearbox g;
  g.name = name;
  g.kind = "harmonic";
  g.ratio = ratio;
  g.ratedTorque = rated;
  g.peakTorque = peak;
  g.mass = mass;
  g.efficiency = efficiency;
  g.inertia = inertia;
  return g;
}

/// Samples of q_j(t) = offset_j + amplitude_j sin(w t) over [0, duration] every dt.
std::vector<TrajectorySample> sineSamples(const Eigen::VectorXd& offset,
                                          const Eigen::VectorXd& amplitude, double w,
                                          double duration, double dt) {
  std::vector<TrajectorySample> out;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= steps; ++k) {
    TrajectorySample s;
    s.time = k * dt;
    const double sn = std::sin(w * s.time), cs = std::cos(w * s.time);
    s.q = offset + amplitude * sn;
    s.qd = amplitude * (w * cs);
    s.qdd = amplitude * (-w * w * sn);
    out.push_back(s);
  }
  return out;
}

Robot turntable(double Iz) {
  Robot r;
  r.name = "turntable";
  r.joints.push_back(Joint{});
  Link l;
  l.mass = 1.0;
  l.inertia = Eigen::Vector3d(Iz, Iz, Iz).asDiagonal();
  r.links.push_back(l);
  return r;
}

double checkValue(const DriveUtilisation& u, DriveCheck c) {
  return u.value[static_cast<int>(c)];
}

TEST(Drives, ATurntablesPeakAndRmsTorquesAreTheirClosedForms) {
  const double Iz = 0.4, G = 50.0, Jm = 2e-5, Jg = 1e-5, B = 0.3, A = 0.8, w = 2.0 * pi;
  Robot robot = turntable(Iz);
  Drive d;
  d.motor = motor("m", 2.0, 6.0, 400.0, 1.0, Jm);
  d.gearbox = gearbox("g", G, 20.0, 40.0, 0.5, 1.0, Jg);
  d.viscous = B;
  robot.drives = {d};
  ASSERT_TRUE(validate(robot).empty());

  const auto samples = sineSamples(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, A), w,
                                   1.0, 1e-4);
  const DriveReport report = checkDrives(robot, Payload{}, samples);
  ASSERT_TRUE(report.joints[0]);
  const DriveUtilisation& u = *report.joints[0];
  const double a = -(Iz / G + (Jm + Jg) * G) * A * w * w, b = B * A * w / G;
  const double ao = -Iz * A * w * w, bo = B * A * w;
  EXPECT_NEAR(checkValue(u, DriveCheck::MotorPeak), std::hypot(a, b), 1e-6 * std::hypot(a, b));
  EXPECT_NEAR(checkValue(u, DriveCheck::MotorRms), std::hypot(a, b) / std::sqrt(2.0),
              1e-6 * std::hypot(a, b));
  EXPECT_NEAR(checkValue(u, DriveCheck::GearPeak), std::hypot(ao, bo), 1e-6 * std::hypot(ao, bo));
  EXPECT_NEAR(checkValue(u, DriveCheck::GearRated), std::hypot(ao, bo) / std::sqrt(2.0),
              1e-6 * std::hypot(ao, bo));
  EXPECT_NEAR(checkValue(u, DriveCheck::MotorSpeed), G * A * w, 1e-9);
  EXPECT_NEAR(u.utilisation[static_cast<int>(DriveCheck::MotorRms)],
              std::hypot(a, b) / std::sqrt(2.0) / 2.0, 1e-6);
  EXPECT_EQ(report.driveMass, 1.5);

  // A dwell holds the last pose at rest, which takes no torque on a turntable (the last sample
  // still moves, at b): the mean square scales by T / (T + dwell).
  const DriveUtilisation withDwell = checkDrive(d, jointLoads(robot, {}, samples)[0], 3.0);
  EXPECT_NEAR(checkValue(withDwell, DriveCheck::MotorRms),
              checkValue(u, DriveCheck::MotorRms) * std::sqrt(1.0 / 4.0), 1e-9);
}

TEST(Drives, APendulumsMotorTorqueFollowsTheEfficiencyOfThePowerFlow) {
  const double m = 2.0, l = 0.5, g = 9.81, G = 80.0, eta = 0.7, Jm = 3e-5, Jg = 2e-5, B = 0.2,
               F = 0.5;
  Robot robot;
  robot.name = "pendulum";
  Joint j;
  j.a = l;
  robot.joints.push_back(j);
  Link link;
  link.mass = m; // at the origin of {S_1}: the tip
  robot.links.push_back(link);
  robot.gravity = {0.0, -g, 0.0};
  Drive d;
  d.motor = motor("m", 1.0, 3.0, 600.0, 0.0, Jm);
  d.gearbox = gearbox("g", G, 30.0, 60.0, 0.0, eta, Jg);
  d.viscous = B;
  d.coulomb = F;
  robot.drives = {d};

  const auto samples = sineSamples(Eigen::VectorXd::Constant(1, 0.3),
                                   Eigen::VectorXd::Constant(1, 1.2), 3.0, 2.0, 1e-3);
  const std::vector<JointLoad> loads = jointLoads(robot, {}, samples);
  const auto points = motorOperatingPoints(d, loads[0]);
  int driving = 0, driven = 0;
  double peak = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double q = samples[k].q(0), qd = samples[k].qd(0), qdd = samples[k].qdd(0);
    const double sign = qd > 0 ? 1.0 : qd < 0 ? -1.0 : 0.0;
    const double tauOut = m * l * l * qdd + m * g * l * std::cos(q) + B * qd + F * sign;
    ASSERT_NEAR(loads[0].tauOut[k], tauOut, 1e-9) << k;
    const bool motoring = tauOut * qd >= 0.0;
    (motoring ? driving : driven)++;
    const double tauM = (motoring ? tauOut / (G * eta) : tauOut * eta / G) + (Jm + Jg) * G * qdd;
    ASSERT_NEAR(points[k].second, std::abs(tauM), 1e-12) << k;
    ASSERT_NEAR(points[k].first, std::abs(G * qd), 1e-12) << k;
    peak = std::max(peak, std::abs(tauM));
  }
  EXPECT_GT(driving, 100); // both power flows occur on this motion
  EXPECT_GT(driven, 100);
  EXPECT_NEAR(checkValue(checkDrive(d, loads[0]), DriveCheck::MotorPeak), peak, 1e-12);
  // A dwell holds the last pose at rest: m g l cos q / (G eta) at the motor, for that long.
  const double T = samples.back().time, dwell = 5.0;
  const double rms0 = checkValue(checkDrive(d, loads[0]), DriveCheck::MotorRms);
  const double hold = m * g * l * std::cos(samples.back().q(0)) / (G * eta);
  EXPECT_NEAR(checkValue(checkDrive(d, loads[0], dwell), DriveCheck::MotorRms),
              std::sqrt((rms0 * rms0 * T + hold * hold * dwell) / (T + dwell)), 1e-9);
  // The joint's full torque is tau_out plus the armature G^2 (J_m + J_g) qdd.
  DynamicsData data;
  const auto& s = samples[77];
  EXPECT_NEAR(rnea(robot, data, s.q, s.qd, s.qdd)(0),
              loads[0].tauOut[77] + G * G * (Jm + Jg) * s.qdd(0), 1e-9);
}

TEST(Drives, TheEnvelopeLimitsTorqueBySpeedAndASampleBeyondMaxSpeedCountsBySpeed) {
  Motor mo = motor("m", 3.0, 4.0, 300.0, 0.0);
  mo.envelope = {{0.0, 4.0}, {100.0, 4.0}, {300.0, 1.0}};
  EXPECT_EQ(mo.envelopeTorque(50.0), 4.0);
  EXPECT_NEAR(mo.envelopeTorque(200.0), 2.5, 1e-12);
  EXPECT_EQ(mo.envelopeTorque(301.0), 0.0);
  Drive d;
  d.motor = mo;
  d.gearbox = gearbox("g", 10.0, 100.0, 200.0, 0.0);
  JointLoad load;
  load.time = {0.0, 1.0};
  load.qd = {20.0, 31.0};   // motor at 200 rad/s, then 310 rad/s
  load.qdd = {0.0, 0.0};
  load.tauOut = {20.0, 1.0}; // motor 2 N m at 200 rad/s: 2 / 2.5 of the envelope
  const DriveUtilisation u = checkDrive(d, load);
  EXPECT_NEAR(u.utilisation[static_cast<int>(DriveCheck::Envelope)], 310.0 / 300.0, 1e-12);
  load.qd = {20.0, 0.0};
  const DriveUtilisation v = checkDrive(d, load);
  EXPECT_NEAR(v.utilisation[static_cast<int>(DriveCheck::Envelope)], 2.0 / 2.5, 1e-12);
  EXPECT_NEAR(v.utilisation[static_cast<int>(DriveCheck::MotorSpeed)], 200.0 / 300.0, 1e-12);
  EXPECT_EQ(v.utilisation[static_cast<int>(DriveCheck::GearSpeed)], 0.0); // no rating given
  EXPECT_EQ(v.worst, DriveCheck::Envelope);
  EXPECT_TRUE(v.passes(0.2));
  EXPECT_FALSE(v.passes(0.3)); // 0.8 * 1.3 > 1
}

TEST(Drives, ThePumasMassMatrixWithArmatureIsKdlsPlusTheDiagonalG2Jm) {
  // Motor inertias and gear ratios of the Puma 560 in Corke's Robotics Toolbox for Python
  // (models/DH/Puma560.py): Jm [kg m^2] and G.
  const double Jm[6] = {291e-6, 409e-6, 299e-6, 35e-6, 35e-6, 35e-6};
  const double G[6] = {-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686};
  const Robot bare = loadPreset("puma560.json");
  Robot robot = bare;
  robot.drives.resize(6);
  for (int i = 0; i < 6; ++i) {
    Drive d;
    d.motor = motor("m" + std::to_string(i), 1.0, 2.0, 100.0, 0.0, Jm[i]);
    d.gearbox = gearbox("g" + std::to_string(i), std::abs(G[i]), 10.0, 20.0, 0.0);
    robot.drives[i] = d;
  }
  ASSERT_TRUE(validate(robot).empty());
  const KDL::Chain chain = toKdlChain(bare);
  KDL::ChainDynParam dp(chain, KDL::Vector(0, 0, -9.81));
  std::mt19937_64 rng(17);
  DynamicsData data;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomVector(rng, 6, pi);
    KDL::JntArray kq(6);
    kq.data = q;
    KDL::JntSpaceInertiaMatrix kM(6);
    ASSERT_GE(dp.JntToMass(kq, kM), 0);
    Eigen::MatrixXd expected = kM.data;
    for (int i = 0; i < 6; ++i)
      expected(i, i) += G[i] * G[i] * Jm[i];
    EXPECT_TRUE(compareMatrices(massMatrix(robot, data, q), expected, 1e-9)) << trial;
    // RNEA agrees with M qdd + C qd + G (the armature is in M, not in C or G).
    const Eigen::VectorXd qd = randomVector(rng, 6, 2.0), qdd = randomVector(rng, 6, 3.0);
    const JointMatrix M = massMatrix(robot, data, q);
    const JointMatrix C = coriolisMatrix(robot, data, q, qd);
    const JointVector g = gravityTorques(robot, data, q);
    const JointVector sum = M * qdd + C * qd + g;
    EXPECT_TRUE(compareMatrices(rnea(robot, data, q, qd, qdd), sum, 1e-9)) << trial;
  }
}

TEST(Drives, ADrivesMassJoinsTheBodyBeforeItsJointOrTheOneItIsPlacedOn) {
  std::mt19937_64 rng(5);
  for (DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
    RandomRobotOptions o;
    Robot bare = randomRobot(rng, o);
    bare.convention = convention;
    const int n = bare.dof();
    Robot robot = bare;
    robot.drives.resize(static_cast<std::size_t>(n));
    Robot merged = bare; // the oracle: each drive's mass merged into its body by hand
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
    KinematicsData kin0;
    forwardKinematics(bare, q0, kin0);
    for (int i = 0; i < n; ++i) {
      Drive d;
      d.motor = motor("m", 1.0, 2.0, 100.0, 0.7 + 0.1 * i);
      d.gearbox = gearbox("g", 50.0, 10.0, 20.0, 0.3);
      d.gearbox.kind = bare.joints[i].isRevolute() ? "harmonic" : "ballscrew";
      if (i == n - 1) { // the last drive placed on the last link, off its axis
        d.placed = true;
        d.frame = n;
        d.offset = {0.05, -0.02, 0.1};
      }
      robot.drives[i] = d;
      // The joint's origin at q = 0, in frame i: standard DH, the origin of {S_i}; modified DH,
      // the origin of {S_i+1}.
      const int frame = d.placed ? d.frame : i;
      const Eigen::Vector3d at =
          d.placed ? d.offset
          : convention == DhConvention::Standard
              ? Eigen::Vector3d::Zero()
              : Eigen::Vector3d(kin0.frames[i].inverse() * kin0.frames[i + 1].translation());
      if (frame == 0) continue;
      Link& link = merged.links[frame - 1];
      const double m0 = link.mass, m1 = d.mass();
      const Eigen::Vector3d c = (m0 * link.com + m1 * at) / (m0 + m1);
      auto shift = [](double m, const Eigen::Vector3d& r) {
        return Eigen::Matrix3d(m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()));
      };
      link.inertia = link.inertia + shift(m0, link.com - c) + shift(m1, at - c);
      link.com = c;
      link.mass = m0 + m1;
    }
    ASSERT_TRUE(validate(robot).empty()) << validate(robot).front().toString();
    DynamicsData a, b;
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = randomVector(rng, n, 1.0), qd = randomVector(rng, n, 1.0);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
      // Zero acceleration: the armature does not enter, only the masses.
      EXPECT_TRUE(compareMatrices(rnea(robot, a, q, qd, zero), rnea(merged, b, q, qd, zero), 1e-9));
    }
  }
}

SizingOptions withMargin(double margin) {
  SizingOptions o;
  o.margin = margin;
  return o;
}

/// A planar 2R arm in a vertical plane (gravity along -y) swinging both joints.
struct SwingCase {
  Robot robot = planar2R(0.6, 0.4);
  std::vector<TrajectorySample> samples;
  DriveCatalogue catalogue;
  SwingCase() {
    robot.gravity = {0.0, -9.81, 0.0};
    robot.links[0].mass = 4.35;
    robot.links[0].com = {-0.3, 0.0, 0.0};
    robot.links[1].mass = 2.2;
    robot.links[1].com = {-0.2, 0.0, 0.0};
    samples = sineSamples(Eigen::Vector2d(0.0, 0.2), Eigen::Vector2d(0.6, 0.8), 2.0, pi, 2e-3);
    // Motors from 0.3 to 4 kg, gearboxes of two ratios: some pairs are just enough.
    catalogue.motors = {motor("M1", 0.08, 0.25, 600.0, 0.3, 1e-5),
                        motor("M2", 0.2, 0.6, 600.0, 0.6, 2e-5),
                        motor("M3", 0.45, 1.3, 500.0, 1.2, 5e-5),
                        motor("M4", 1.0, 3.0, 400.0, 2.5, 1.2e-4),
                        motor("M5", 2.0, 6.0, 300.0, 4.0, 3e-4)};
    catalogue.gearboxes = {gearbox("G50", 50.0, 20.0, 45.0, 0.4, 0.8, 1e-5),
                           gearbox("G100", 100.0, 35.0, 80.0, 0.7, 0.7, 1e-5),
                           gearbox("G100L", 100.0, 60.0, 120.0, 1.5, 0.7, 3e-5)};
  }
};

TEST(DriveSizing, TheChoiceEqualsTheLightestPassingSetByBruteForceWithTheMassCoupling) {
  const SwingCase c;
  const double margin = 0.2;
  const SizingResult result = sizeDrives(c.robot, {}, c.samples, c.catalogue, withMargin(margin));
  ASSERT_TRUE(result.feasible) << result.message;
  EXPECT_TRUE(result.converged);

  // Brute force over every pair for both joints: the lightest set whose every check passes.
  const int pairs = static_cast<int>(c.catalogue.motors.size() * c.catalogue.gearboxes.size());
  double best = std::numeric_limits<double>::infinity();
  std::pair<int, int> bestPair{-1, -1};
  int feasibleSets = 0;
  for (int p0 = 0; p0 < pairs; ++p0)
    for (int p1 = 0; p1 < pairs; ++p1) {
      Robot r = c.robot;
      r.drives.resize(2);
      const int choice[2] = {p0, p1};
      double mass = 0.0;
      for (int j = 0; j < 2; ++j) {
        Drive d;
        d.motor = c.catalogue.motors[choice[j] / 3];
        d.gearbox = c.catalogue.gearboxes[choice[j] % 3];
        r.drives[j] = d;
        mass += d.mass();
      }
      if (!checkDrives(r, {}, c.samples, margin).passes()) continue;
      ++feasibleSets;
      if (mass < best - 1e-12) {
        best = mass;
        bestPair = {p0, p1};
      }
    }
  ASSERT_GT(feasibleSets, 0);
  EXPECT_LT(feasibleSets, pairs * pairs); // the margin rules some sets out
  for (int j = 0; j < 2; ++j) {
    const int p = j == 0 ? bestPair.first : bestPair.second;
    EXPECT_EQ(result.joints[j].motor, p / 3) << "joint " << j + 1;
    EXPECT_EQ(result.joints[j].gearbox, p % 3) << "joint " << j + 1;
  }
  EXPECT_NEAR(result.report.driveMass, best, 1e-12);
  EXPECT_TRUE(result.report.passes());

  // The coupling matters here: sized on the bare links (one pass), the shoulder's drive would be
  // lighter than it must be to carry the elbow's drive.
  SizingOptions once;
  once.margin = margin;
  once.maxIterations = 1;
  const SizingResult first = sizeDrives(c.robot, {}, c.samples, c.catalogue, once);
  EXPECT_FALSE(first.converged);
  EXPECT_FALSE(first.feasible);
  EXPECT_NE(first.message.find("still changed after 1 passes"), std::string::npos) << first.message;
  EXPECT_LT(first.robot.drive(0)->mass(), result.robot.drive(0)->mass());
  EXPECT_FALSE(checkDrives(first.robot, {}, c.samples, margin).passes());
}

TEST(DriveSizing, NothingPassingNamesTheJointThePairAndTheCheck) {
  SwingCase c;
  c.catalogue.motors.resize(2); // only the small motors
  const SizingResult result = sizeDrives(c.robot, {}, c.samples, c.catalogue, withMargin(0.2));
  EXPECT_FALSE(result.feasible);
  EXPECT_FALSE(result.joints[0].found);
  EXPECT_NE(result.message.find("joint 1: "), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("no motor-gearbox pair passes"), std::string::npos);
  const DriveCheck worst = result.joints[0].utilisation.worst;
  EXPECT_NE(result.message.find(std::string(driveCheckTitle(worst))), std::string::npos);
  // A motor whose envelope falls to 0 below its maximum speed: every pair's envelope check is
  // infinite on this path, and the sizing still names the closest pair (no crash).
  SwingCase e;
  e.catalogue.motors = {motor("E", 0.1, 0.3, 600.0, 0.3, 1e-5)};
  e.catalogue.motors[0].envelope = {{0.0, 0.3}, {100.0, 0.0}};
  e.catalogue.gearboxes = {e.catalogue.gearboxes[1]}; // ratio 100: the motor runs above 100 rad/s
  const SizingResult none = sizeDrives(e.robot, {}, e.samples, e.catalogue, withMargin(0.2));
  EXPECT_FALSE(none.feasible);
  EXPECT_EQ(none.joints[0].motor, 0);
  EXPECT_EQ(none.joints[0].gearbox, 0);
  EXPECT_TRUE(std::isinf(none.joints[0].utilisation.utilisation[static_cast<int>(DriveCheck::Envelope)]));
  EXPECT_NE(none.message.find("torque-speed envelope at inf %"), std::string::npos) << none.message;
  // A catalogue without a gearbox of the joint's kind is refused.
  c.catalogue.gearboxes = {gearbox("S", 300.0, 1000.0, 2000.0, 0.5)};
  c.catalogue.gearboxes[0].kind = "ballscrew";
  EXPECT_THROW(sizeDrives(c.robot, {}, c.samples, c.catalogue, {}), std::invalid_argument);
}

// One definition of "passes" for size and trajectory: a joint's own effort or velocity limit
// exceeded on the path (the trajectory's event) fails the drives too, at the same torque and
// without margin; at the limit exactly both pass. (size --check said every drive passed while
// trajectory reported 199.7 N m against a 150 N m effort limit.)
TEST(DriveSizing, AJointLimitTheTrajectoryReportsFailsTheDrivesAlike) {
  const Project p = loadProject(resource("examples/thesis-plate-drives.json"));
  Robot robot = p.robot("angular-3dof");
  TrajectoryOptions t;
  const TrajectoryResult first = planTrajectory(robot, p.task, t);
  SizingOptions so;
  so.margin = 0.2;
  const SizingResult sized =
      sizeDrives(robot, p.task.path->payload, first.samples, bundledDriveCatalogue(), so);
  ASSERT_TRUE(sized.feasible) << sized.message;
  robot = sized.robot;
  const TrajectoryResult plan = planTrajectory(robot, p.task, t);
  ASSERT_TRUE(plan.feasible());
  const double peak = plan.joints[1].peakEffort;
  const double speed = plan.joints[2].peakSpeed;
  auto effortEvents = [&](const TrajectoryResult& r, PathEvent::Kind kind) {
    return std::count_if(r.events.begin(), r.events.end(),
                         [&](const PathEvent& e) { return e.kind == kind; });
  };
  for (const auto& [limit, fails] : {std::pair{peak, false}, std::pair{peak * (1 - 1e-9), true}}) {
    Robot limited = robot;
    limited.joints[1].effortLimit = limit;
    const TrajectoryResult r = planTrajectory(limited, p.task, t);
    const DriveReport report = checkDrives(limited, p.task.path->payload, r.samples, 0.2);
    EXPECT_EQ(effortEvents(r, PathEvent::Kind::EffortLimit) > 0, fails) << limit;
    EXPECT_EQ(report.passes(), !fails) << report.summary(limited);
    if (fails) {
      ASSERT_TRUE(report.jointLimit);
      EXPECT_EQ(report.jointLimit->joint, 1);
      EXPECT_TRUE(report.jointLimit->effort);
      EXPECT_EQ(report.jointLimit->value, peak);
      EXPECT_NE(report.summary(limited).find("beyond its effort limit"), std::string::npos)
          << report.summary(limited);
      // Sizing cannot pass it either, and says why.
      const SizingResult again =
          sizeDrives(limited, p.task.path->payload, r.samples, bundledDriveCatalogue(), so);
      EXPECT_FALSE(again.feasible);
      EXPECT_NE(again.message.find("effort limit"), std::string::npos) << again.message;
    }
  }
  // The velocity limit alike.
  Robot slow = robot;
  slow.joints[2].velocityLimit = speed * (1 - 1e-9);
  const TrajectoryResult r = planTrajectory(slow, p.task, t);
  EXPECT_GT(effortEvents(r, PathEvent::Kind::VelocityLimit), 0);
  const DriveReport report = checkDrives(slow, p.task.path->payload, r.samples, 0.2);
  EXPECT_FALSE(report.passes());
  ASSERT_TRUE(report.jointLimit);
  EXPECT_FALSE(report.jointLimit->effort);
  EXPECT_EQ(report.jointLimit->joint, 2);
}

TEST(DriveSizing, TheCriterionPicksByPriceOrRatingAndKeptDrivesStay) {
  SwingCase c;
  const double prices[5] = {500.0, 400.0, 300.0, 100.0, 600.0}; // M4, a big one, is the cheapest
  for (std::size_t i = 0; i < c.catalogue.motors.size(); ++i)
    c.catalogue.motors[i].price = prices[i];
  for (Gearbox& g : c.catalogue.gearboxes)
    g.price = 50.0;
  SizingOptions o;
  o.criterion = SizingCriterion::Price;
  const SizingResult cheap = sizeDrives(c.robot, {}, c.samples, c.catalogue, o);
  ASSERT_TRUE(cheap.feasible) << cheap.message;
  EXPECT_EQ(cheap.joints[0].motor, 3);
  EXPECT_EQ(cheap.joints[1].motor, 3);
  // Same price for every gearbox: the lighter one that passes.
  EXPECT_EQ(cheap.joints[1].gearbox, 0);
  c.catalogue.motors[2].price = std::numeric_limits<double>::quiet_NaN();
  const SizingResult priced = sizeDrives(c.robot, {}, c.samples, c.catalogue, o);
  EXPECT_EQ(priced.joints[0].candidates, 4 * 3); // a motor without a price is no candidate
  o.criterion = SizingCriterion::Rating; // the least continuous output torque that passes
  const SizingResult smallest = sizeDrives(c.robot, {}, c.samples, c.catalogue, o);
  ASSERT_TRUE(smallest.feasible) << smallest.message;
  auto rating = [&](const JointSizing& js) {
    const Motor& m = c.catalogue.motors[js.motor];
    const Gearbox& g = c.catalogue.gearboxes[js.gearbox];
    return std::min(m.continuousTorque * g.ratio * g.efficiency, g.ratedTorque);
  };
  EXPECT_LE(rating(smallest.joints[1]), rating(cheap.joints[1]));
  o.criterion = SizingCriterion::Mass;
  o.keep = {false, true};
  Robot kept = c.robot;
  kept.drives.resize(2);
  Drive fixed;
  fixed.motor = c.catalogue.motors[4];
  fixed.gearbox = c.catalogue.gearboxes[2];
  fixed.viscous = 0.05;
  kept.drives[1] = fixed;
  const SizingResult withKept = sizeDrives(kept, {}, c.samples, c.catalogue, o);
  EXPECT_FALSE(withKept.joints[1].sized);
  EXPECT_EQ(withKept.robot.drive(1)->motor.name, "M5");
  EXPECT_EQ(withKept.robot.drive(1)->viscous, 0.05);
}

std::string catalogueWith(const std::string& motorExtra, const std::string& gearExtra) {
  return R"({"format": "manipulator-studio-drives", "version": 1,
    "motors": [{"name": "A", "continuous_torque": 1, "peak_torque": 3, "max_speed": 300)" +
         motorExtra + R"(}],
    "gearboxes": [{"name": "H", "kind": "harmonic", "ratio": 100, "rated_torque": 30,
                   "peak_torque": 60)" +
         gearExtra + "}]}";
}

void expectRefused(const std::string& text, const std::string& path, const std::string& words) {
  try {
    parseDriveCatalogue(text, "cat.json");
    ADD_FAILURE() << "accepted; expected " << path;
  } catch (const ProjectError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_EQ(e.where(), "cat.json");
  }
}

TEST(DriveCatalogue, EachKindOfBadValueIsRefusedWithItsJsonPath) {
  EXPECT_NO_THROW(parseDriveCatalogue(catalogueWith("", ""), "cat.json"));
  expectRefused(R"({"format": "manipulator-studio-drives", "version": 1, "motors": [{"name": "A",
    "continuous_torque": 2, "peak_torque": 1, "max_speed": 3}]})",
                "motors[0].peak_torque", "below the continuous torque");
  expectRefused(catalogueWith("", R"(, "efficiency": 1.5)"), "gearboxes[0].efficiency",
                "at most 1");
  expectRefused(R"({"format": "manipulator-studio-drives", "version": 1, "gearboxes": [{"name":
    "H", "ratio": 0, "rated_torque": 30, "peak_torque": 60}]})",
                "gearboxes[0].ratio", "must be positive");
  expectRefused(catalogueWith(R"(, "mass": -1)", ""), "motors[0].mass", "negative");
  expectRefused(catalogueWith(R"(, "rotor_inertia": "big")", ""), "motors[0].rotor_inertia",
                "expected a number");
  expectRefused(catalogueWith(R"(, "envelope": [[10, 3], [20, 2]])", ""), "motors[0].envelope[0]",
                "start at speed 0");
  expectRefused(catalogueWith(R"(, "envelope": [[0, 3], [200, 2], [100, 1]])", ""),
                "motors[0].envelope[2]", "must increase");
  expectRefused(catalogueWith(R"(, "envelope": [[0, 4]])", ""), "motors[0].envelope[0][1]",
                "above the peak torque");
  expectRefused(catalogueWith(R"(, "envelope": [[0, 3, 1]])", ""), "motors[0].envelope[0]",
                "[speed, torque]");
  expectRefused(catalogueWith(R"(, "colour": "red")", ""), "motors[0].colour", "unknown key");
  expectRefused(catalogueWith("", R"(, "max_input_speed": 0)"), "gearboxes[0].max_input_speed",
                "must be positive");
  expectRefused(R"({"format": "manipulator-studio-drives", "version": 1, "gearboxes": [{"name":
    "H", "ratio": 10, "rated_torque": 30, "peak_torque": 20}]})",
                "gearboxes[0].peak_torque", "below the rated torque");
  expectRefused(R"({"format": "manipulator-studio-drives", "version": 1, "motors": [{"name": "A",
    "continuous_torque": 1, "peak_torque": 3, "max_speed": 300}, {"name": "A",
    "continuous_torque": 1, "peak_torque": 3, "max_speed": 300}]})",
                "motors[1].name", "two motors are called \"A\"");
  expectRefused(R"({"format": "manipulator-studio-drives", "version": 1, "motors": [{"name": "A",
    "peak_torque": 3, "max_speed": 300}]})",
                "motors[0]", "missing \"continuous_torque\"");
  expectRefused(R"({"format": "robots", "version": 1})", "format", "is not");
  expectRefused(R"({"format": "manipulator-studio-drives", "version": 2})", "version",
                "not supported");
}

TEST(DriveCatalogue, TheBundledCatalogueLoadsAndRoundTrips) {
  const DriveCatalogue& bundled = bundledDriveCatalogue();
  EXPECT_GE(bundled.motors.size() + bundled.gearboxes.size(), 30u);
  int screws = 0;
  for (const Gearbox& g : bundled.gearboxes)
    screws += g.linear();
  EXPECT_GT(screws, 0);
  for (const Motor& m : bundled.motors)
    EXPECT_FALSE(m.datasheet.empty()) << m.name;
  for (const Gearbox& g : bundled.gearboxes)
    EXPECT_FALSE(g.datasheet.empty()) << g.name;
  const DriveCatalogue again = parseDriveCatalogue(serializeDriveCatalogue(bundled));
  // Every field survives: the text written again is the same.
  EXPECT_EQ(serializeDriveCatalogue(again), serializeDriveCatalogue(bundled));
  ASSERT_EQ(again.motors.size(), bundled.motors.size());
  for (std::size_t i = 0; i < again.motors.size(); ++i) {
    EXPECT_EQ(again.motors[i].name, bundled.motors[i].name);
    EXPECT_EQ(again.motors[i].envelope, bundled.motors[i].envelope);
    EXPECT_EQ(again.motors[i].rotorInertia, bundled.motors[i].rotorInertia);
  }
  ASSERT_EQ(again.gearboxes.size(), bundled.gearboxes.size());
  for (std::size_t i = 0; i < again.gearboxes.size(); ++i)
    EXPECT_EQ(again.gearboxes[i].maxInputSpeed, bundled.gearboxes[i].maxInputSpeed);
  // A user's entry of the same name replaces the bundled one.
  DriveCatalogue mine;
  mine.motors.push_back(bundled.motors[0]);
  mine.motors[0].mass = 9.0;
  const DriveCatalogue merged = mergeCatalogues(bundled, mine);
  EXPECT_EQ(merged.motors.size(), bundled.motors.size());
  EXPECT_EQ(merged.motors[0].mass, 9.0);
}

TEST(DriveCatalogue, MergingReplacesByNameAndAppendsInOrderAtAnySize) {
  const auto named = [](const std::string& name, double mass) {
    return motor(name, 1.0, 3.0, 100.0, mass, 1e-5);
  };
  DriveCatalogue a, b;
  a.motors = {named("A", 1), named("B", 2), named("A", 3)}; // a name twice: both replaced
  b.motors = {named("C", 4), named("A", 5), named("C", 6), named("D", 7)};
  const DriveCatalogue m = mergeCatalogues(a, b);
  ASSERT_EQ(m.motors.size(), 5u); // A, B, A, C (then replaced by the second C), D
  std::vector<std::pair<std::string, double>> got;
  for (const Motor& x : m.motors)
    got.emplace_back(x.name, x.mass);
  EXPECT_EQ(got, (std::vector<std::pair<std::string, double>>{{"A", 5}, {"B", 2}, {"A", 5},
                                                               {"C", 6}, {"D", 7}}));
  // A million-entry merge is a matter of a moment (it was quadratic: 200,000 took minutes).
  DriveCatalogue big, more;
  for (int i = 0; i < 200000; ++i) {
    big.motors.push_back(named("m" + std::to_string(i), 1.0));
    more.motors.push_back(named("m" + std::to_string(2 * i), 2.0));
  }
  const DriveCatalogue all = mergeCatalogues(big, more);
  ASSERT_EQ(all.motors.size(), 300000u);
  EXPECT_EQ(all.motors[2].mass, 2.0);  // m2 replaced
  EXPECT_EQ(all.motors[3].mass, 1.0);  // m3 kept
  EXPECT_EQ(all.motors[200000].name, "m200000"); // appended after, in order
}

TEST(DriveCatalogue, DrivesRoundTripThroughTheProjectFileAndBadOnesNameTheirJoint) {
  Project p;
  Robot r = planar2R(0.5, 0.4);
  r.drives.resize(2);
  Drive d;
  d.motor = motor("M", 1.0, 3.0, 300.0, 1.2, 4e-5);
  d.motor.envelope = {{0.0, 3.0}, {300.0, 1.0}};
  d.gearbox = gearbox("H", 100.0, 30.0, 60.0, 0.5, 0.7, 1e-5);
  d.viscous = 0.1;
  d.coulomb = 0.2;
  d.placed = true;
  d.frame = 1;
  d.offset = {0.1, 0.0, 0.05};
  r.drives[1] = d;
  p.robots.push_back(r);
  const Project back = parseProject(serializeProject(p));
  const Robot& b = back.robots.at(0);
  ASSERT_EQ(b.drives.size(), 2u);
  EXPECT_FALSE(b.drives[0]);
  ASSERT_TRUE(b.drives[1]);
  EXPECT_EQ(b.drives[1]->motor.envelope, d.motor.envelope);
  EXPECT_EQ(b.drives[1]->armature(), d.armature());
  EXPECT_EQ(b.drives[1]->frame, 1);
  EXPECT_EQ(b.drives[1]->offset, d.offset);
  EXPECT_EQ(b.drives[1]->coulomb, 0.2);

  auto refused = [&](Robot bad, const std::string& path) {
    Project q;
    q.robots.push_back(std::move(bad));
    try {
      parseProject(serializeProject(q), "p.json");
      ADD_FAILURE() << "accepted; expected " << path;
    } catch (const ProjectError& e) {
      EXPECT_EQ(e.path(), path) << e.what();
    }
  };
  Robot screw = r;
  screw.drives[1]->gearbox.kind = "ballscrew";
  refused(screw, "robots[0].joints[1].drive.gearbox.kind");
  Robot frame = r;
  frame.drives[1]->frame = 5;
  refused(frame, "robots[0].joints[1].drive.frame");
  Robot ratio = r;
  ratio.drives[1]->gearbox.ratio = 0.0;
  refused(ratio, "robots[0].joints[1].drive.gearbox.ratio");
}


/// The swing arm's task: a line from (0.9, 0) to (0.7, 0.3) at 0.5 m/s, 2 m/s^2.
Task swingLine() {
  Task task;
  for (const auto& [x, y] : {std::pair{0.9, 0.0}, std::pair{0.7, 0.3}}) {
    Waypoint w;
    w.position = {x, y, 0.0};
    w.constrained = planeRows();
    w.tolerance = 1e-4;
    task.waypoints.push_back(w);
  }
  TaskPath path;
  path.segments.resize(1);
  path.segments[0].law.speed = 0.5;
  path.segments[0].law.acceleration = 2.0;
  task.path = path;
  return task;
}

TEST(DrivesInDesign, DriveChoicesAsGenesFindTheLightestPassingSetOfABruteForce) {
  // The swing arm on a line, its links fixed; each joint's drive is a gene over the catalogue's
  // 15 pairs (drivePairs(): motor-major, so pair p is motor p / 3 with gearbox p % 3). The
  // chosen drives are checked on the path, not sized.
  SwingCase c;
  const Task task = swingLine();
  Robot templ = c.robot;
  templ.name = "swing";
  templ.joints[0].a = 0.7;
  auto catalogue = std::make_shared<const DriveCatalogue>(c.catalogue);
  const auto pairs = drivePairs(c.catalogue, true);
  ASSERT_EQ(pairs.size(), 15u);
  EXPECT_EQ(pairs[7], (std::pair<std::size_t, std::size_t>{2, 1}));

  // Brute force over the 225 sets: the lightest that passes every check with the margin.
  IkSolver solver;
  IndexData data;
  const DesignEvaluation reach = evaluateDesign(templ, task, solver, data, 1.0);
  ASSERT_EQ(reach.reached, 2);
  double lightest = std::numeric_limits<double>::infinity();
  int passing = 0;
  for (std::size_t p0 = 0; p0 < pairs.size(); ++p0)
    for (std::size_t p1 = 0; p1 < pairs.size(); ++p1) {
      Robot r = templ;
      r.drives.resize(2);
      for (int j = 0; j < 2; ++j) {
        const auto [m, g] = pairs[j == 0 ? p0 : p1];
        Drive d;
        d.motor = c.catalogue.motors[m];
        d.gearbox = c.catalogue.gearboxes[g];
        r.drives[static_cast<std::size_t>(j)] = d;
      }
      DesignEvaluation e = reach;
      PathEvaluationOptions po;
      po.drives = PathDrives::Check;
      applyPath(evaluatePath(r, task, po), e);
      ASSERT_EQ(e.pathEvents, 0);
      if (!e.drives || e.drives->failures != 0) continue;
      ++passing;
      lightest = std::min(lightest, e.drives->mass);
    }
  ASSERT_GT(passing, 0);
  ASSERT_LT(passing, 225);

  DesignJob job;
  job.templ = templ;
  job.task = task;
  job.threads = 2;
  job.settings.templateRobot = templ.name;
  job.settings.fitness = FitnessForm::Weighted;
  job.settings.useIndex.fill(false);
  job.settings.path.use = true;
  job.settings.drives.use = true;
  job.settings.drives.catalogue = catalogue;
  job.settings.population = 30;
  job.settings.generations = 25;
  job.settings.seed = 2;
  job.settings.parameters = {DesignParameter{0, DesignQuantity::A, 0.7, 0.7}};
  std::vector<double> levels;
  for (std::size_t p = 0; p < pairs.size(); ++p)
    levels.push_back(static_cast<double>(p));
  job.settings.choices = {{ChoiceKind::Drive, 0, levels}, {ChoiceKind::Drive, 1, levels}};
  EXPECT_TRUE(validate(job).empty()) << validate(job).front().toString();
  const DesignRun run = DesignService(job).run();
  ASSERT_TRUE(run.best.drives);
  EXPECT_EQ(run.best.drives->failures, 0);
  EXPECT_EQ(run.best.drives->mass, lightest);
  ASSERT_EQ(run.bestDrives.size(), 2u);
  EXPECT_EQ(run.bestDrives[0]->mass() + run.bestDrives[1]->mass(), lightest);
  // The designed robot has the chosen drives; the choices survive the project file.
  const Robot designed = designedRobot(run, templ, {templ});
  ASSERT_TRUE(designed.hasDrives());
  EXPECT_EQ(designed.drive(1)->motor.name, run.bestDrives[1]->motor.name);
  const DesignRun back = designRunFromJson(designRunToJson(run));
  ASSERT_EQ(back.settings.choices.size(), 2u);
  EXPECT_EQ(back.settings.choices[1].name(), "drive2");
  EXPECT_EQ(back.settings.choices[1].values, levels);
  // Drive choices need drive sizing (its catalogue, path mode).
  job.settings.drives.use = false;
  bool refused = false;
  for (const Problem& p : validate(job.settings))
    refused = refused || (p.path == "choices" && p.code == ProblemCode::DrivesNeedPath);
  EXPECT_TRUE(refused);
}

TEST(DrivesInDesign, ARunTradesTheLinkLengthAgainstTheDriveMassAndKeepsTheBestDrives) {
  // The 2R arm of SwingCase with a free first link: the task (a line from (0.9, 0) to (0.7, 0.3))
  // needs a1 >= 0.5, and a longer link needs heavier drives.
  SwingCase c;
  const Task task = swingLine();
  Robot templ = c.robot;
  templ.name = "swing";
  templ.joints[0].a = 0.8;
  auto catalogue = std::make_shared<const DriveCatalogue>(c.catalogue);

  // Brute force on a grid of a1: the lightest drives of a design whose path is feasible.
  double lightest = std::numeric_limits<double>::infinity();
  double templMass = 0.0;
  for (int k = 0; k <= 60; ++k) {
    Robot r = templ;
    r.joints[0].a = 0.3 + 0.01 * k;
    DesignEvaluation e;
    IkSolver solver;
    IndexData data;
    e = evaluateDesign(r, task, solver, data, 1.0);
    if (e.reached < 2) continue;
    PathEvaluationOptions po;
    po.drives = PathDrives::Size;
    po.catalogue = catalogue.get();
    applyPath(evaluatePath(r, task, po), e);
    if (e.pathEvents != 0 || !e.drives || e.drives->failures != 0) continue;
    lightest = std::min(lightest, e.drives->mass);
    if (k == 50) templMass = e.drives->mass;
  }
  ASSERT_TRUE(std::isfinite(lightest));
  ASSERT_LT(lightest, templMass); // the trade exists: the template's link is too long

  DesignJob job;
  job.templ = templ;
  job.task = task;
  job.threads = 2;
  job.settings.templateRobot = templ.name;
  job.settings.fitness = FitnessForm::Weighted;
  job.settings.useIndex.fill(false);
  job.settings.path.use = true;
  job.settings.drives.use = true;
  job.settings.drives.catalogue = catalogue;
  job.settings.population = 12;
  job.settings.generations = 10;
  job.settings.seed = 3;
  job.settings.parameters = {DesignParameter{0, DesignQuantity::A, 0.3, 0.9}};
  const DesignRun run = DesignService(job).run();
  ASSERT_EQ(run.bestDesign.size(), 1);
  EXPECT_EQ(run.best.pathEvents, 0);
  ASSERT_TRUE(run.best.drives);
  EXPECT_EQ(run.best.drives->failures, 0);
  EXPECT_EQ(run.best.drives->mass, lightest);
  EXPECT_NEAR(run.bestFitness, std::log(lightest), 1e-12);
  // The designed robot carries the drives it was sized with.
  const Robot designed = designedRobot(run, templ, {templ});
  ASSERT_TRUE(designed.hasDrives());
  double mass = 0.0;
  for (int j = 0; j < 2; ++j)
    mass += designed.drive(j)->mass();
  EXPECT_EQ(mass, lightest);
  // The settings and the drives survive the project file.
  const DesignRun back = designRunFromJson(designRunToJson(run));
  EXPECT_TRUE(back.settings.drives.use);
  EXPECT_EQ(back.settings.drives.margin, 0.2);
  ASSERT_TRUE(back.best.drives);
  EXPECT_EQ(back.best.drives->mass, lightest);
  ASSERT_EQ(back.bestDrives.size(), 2u);
  EXPECT_EQ(back.bestDrives[1]->motor.name, run.bestDrives[1]->motor.name);
  // Drive sizing needs path mode and a catalogue with a pair for every joint.
  job.settings.path.use = false;
  EXPECT_EQ(validate(job.settings).at(0).code, ProblemCode::DrivesNeedPath);
  job.settings.path.use = true;
  job.settings.drives.catalogue.reset();
  bool noCatalogue = false;
  for (const Problem& p : validate(job))
    noCatalogue = noCatalogue || p.code == ProblemCode::NoCatalogue;
  EXPECT_TRUE(noCatalogue);
}

} // namespace
} // namespace ms::test
