#include "drive/drive_check.hpp"

#include "dynamics/dynamics.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ms {

std::string_view driveCheckName(DriveCheck check) {
  switch (check) {
  case DriveCheck::MotorPeak: return "motor-peak";
  case DriveCheck::MotorRms: return "motor-rms";
  case DriveCheck::MotorSpeed: return "motor-speed";
  case DriveCheck::Envelope: return "envelope";
  case DriveCheck::GearPeak: return "gear-peak";
  case DriveCheck::GearRated: return "gear-rated";
  case DriveCheck::GearSpeed: return "gear-speed";
  }
  return "";
}

std::string_view driveCheckTitle(DriveCheck check) {
  switch (check) {
  case DriveCheck::MotorPeak: return "motor peak torque";
  case DriveCheck::MotorRms: return "motor RMS torque";
  case DriveCheck::MotorSpeed: return "motor speed";
  case DriveCheck::Envelope: return "torque-speed envelope";
  case DriveCheck::GearPeak: return "gearbox peak torque";
  case DriveCheck::GearRated: return "gearbox rated (RMS) torque";
  case DriveCheck::GearSpeed: return "gearbox input speed";
  }
  return "";
}

std::vector<JointLoad> jointLoads(const Robot& robot, const Payload& payload,
                                  const std::vector<TrajectorySample>& samples) {
  const int n = robot.dof();
  std::vector<JointLoad> loads(static_cast<std::size_t>(n));
  for (JointLoad& l : loads) {
    l.time.reserve(samples.size());
    l.qd.reserve(samples.size());
    l.qdd.reserve(samples.size());
    l.tauOut.reserve(samples.size());
  }
  DynamicsData data;
  if (!samples.empty()) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const JointVector hold = torquesWithPayload(robot, data, payload, samples.back().q, zero, zero);
    for (int j = 0; j < n; ++j)
      loads[static_cast<std::size_t>(j)].hold = hold(j);
  }
  for (const TrajectorySample& s : samples) {
    const JointVector tau = torquesWithPayload(robot, data, payload, s.q, s.qd, s.qdd);
    for (int j = 0; j < n; ++j) {
      const Drive* drive = robot.drive(j);
      JointLoad& l = loads[static_cast<std::size_t>(j)];
      l.time.push_back(s.time);
      l.qd.push_back(s.qd(j));
      l.qdd.push_back(s.qdd(j));
      l.tauOut.push_back(tau(j) - (drive ? drive->armature() * s.qdd(j) : 0.0));
      if (std::abs(tau(j)) > l.peakEffort) l.peakEffort = std::abs(tau(j)), l.peakEffortTime = s.time;
      if (std::abs(s.qd(j)) > l.peakSpeed) l.peakSpeed = std::abs(s.qd(j)), l.peakSpeedTime = s.time;
    }
  }
  return loads;
}

namespace {

double motorTorque(const Drive& d, double tauOut, double qd, double qdd) {
  const double G = d.gearbox.ratio, eta = d.gearbox.efficiency;
  const double transmitted = tauOut * qd >= 0.0 ? tauOut / (G * eta) : tauOut * eta / G;
  return transmitted + (d.motor.rotorInertia + d.gearbox.inertia) * G * qdd;
}

/// The RMS of a signal over its sample times by the trapezoidal rule, accumulated sample by
/// sample, with `dwell` more seconds at a held value.
class RmsAccumulator {
public:
  void add(double t, double v) {
    if (m_count++ > 0) m_integral += 0.5 * (m_last * m_last + v * v) * (t - m_lastTime);
    else m_first = t;
    m_last = v;
    m_lastTime = t;
  }
  double value(double dwell, double held) const {
    if (m_count == 0) return 0.0;
    const double span = m_lastTime - m_first + dwell;
    return span > 0.0 ? std::sqrt((m_integral + held * held * dwell) / span) : std::abs(m_last);
  }

private:
  long m_count = 0;
  double m_integral = 0.0, m_first = 0.0, m_last = 0.0, m_lastTime = 0.0;
};

} // namespace

std::string utilisationText(double u, bool unit) {
  std::ostringstream s;
  const double p = 100.0 * u;
  if (!std::isfinite(p))
    s << (std::isnan(p) ? "undefined" : "inf");
  else if (std::abs(p) >= 100.0)
    s << std::fixed << std::setprecision(0) << p;
  else
    s << std::setprecision(3) << p;
  if (unit) s << " %";
  return s.str();
}

std::vector<std::pair<double, double>> motorOperatingPoints(const Drive& drive,
                                                            const JointLoad& load) {
  std::vector<std::pair<double, double>> points;
  points.reserve(load.time.size());
  for (std::size_t k = 0; k < load.time.size(); ++k)
    points.emplace_back(std::abs(drive.gearbox.ratio * load.qd[k]),
                        std::abs(motorTorque(drive, load.tauOut[k], load.qd[k], load.qdd[k])));
  return points;
}

DriveUtilisation checkDrive(const Drive& drive, const JointLoad& load, double dwell) {
  DriveUtilisation u;
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t n = load.time.size();
  RmsAccumulator motorRms, outRms;
  double peakMotor = 0.0, peakSpeed = 0.0, peakOut = 0.0, envelope = 0.0;
  double tPeakMotor = 0.0, tPeakSpeed = 0.0, tPeakOut = 0.0, tEnvelope = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = load.time[k];
    const double tm = motorTorque(drive, load.tauOut[k], load.qd[k], load.qdd[k]);
    const double w = std::abs(drive.gearbox.ratio * load.qd[k]);
    motorRms.add(t, tm);
    outRms.add(t, load.tauOut[k]);
    if (std::abs(tm) > peakMotor) peakMotor = std::abs(tm), tPeakMotor = t;
    if (w > peakSpeed) peakSpeed = w, tPeakSpeed = t;
    if (std::abs(load.tauOut[k]) > peakOut) peakOut = std::abs(load.tauOut[k]), tPeakOut = t;
    const double available = drive.motor.envelopeTorque(w);
    const double e = w > drive.motor.maxSpeed ? w / drive.motor.maxSpeed
                     : available > 0.0       ? std::abs(tm) / available
                     : tm == 0.0             ? 0.0
                                             : inf;
    if (e > envelope) envelope = e, tEnvelope = t;
  }
  auto set = [&](DriveCheck c, double value, double rating, double time) {
    const int i = static_cast<int>(c);
    u.value[i] = value;
    u.rating[i] = rating;
    u.time[i] = time;
    u.utilisation[i] = std::isfinite(rating) ? value / rating : 0.0;
  };
  set(DriveCheck::MotorPeak, peakMotor, drive.motor.peakTorque, tPeakMotor);
  const double heldMotor = motorTorque(drive, load.hold, 0.0, 0.0);
  set(DriveCheck::MotorRms, motorRms.value(dwell, heldMotor), drive.motor.continuousTorque, 0.0);
  set(DriveCheck::MotorSpeed, peakSpeed, drive.motor.maxSpeed, tPeakSpeed);
  set(DriveCheck::Envelope, envelope, 1.0, tEnvelope);
  set(DriveCheck::GearPeak, peakOut, drive.gearbox.peakTorque, tPeakOut);
  set(DriveCheck::GearRated, outRms.value(dwell, load.hold), drive.gearbox.ratedTorque, 0.0);
  set(DriveCheck::GearSpeed, peakSpeed, drive.gearbox.maxInputSpeed, tPeakSpeed);
  for (DriveCheck c : kAllDriveChecks)
    if (u.utilisation[static_cast<int>(c)] > u.worstUtilisation()) u.worst = c;
  return u;
}

DriveReport checkDrives(const Robot& robot, const Payload& payload,
                        const std::vector<TrajectorySample>& samples, double margin, double dwell) {
  if (!robot.hasDrives()) return checkDrives(robot, std::vector<JointLoad>{}, margin, dwell);
  return checkDrives(robot, jointLoads(robot, payload, samples), margin, dwell);
}

DriveReport checkDrives(const Robot& robot, const std::vector<JointLoad>& loads, double margin,
                        double dwell) {
  DriveReport report;
  report.margin = margin;
  report.joints.resize(static_cast<std::size_t>(robot.dof()));
  if (!robot.hasDrives()) return report;
  if (loads.size() != static_cast<std::size_t>(robot.dof()))
    throw std::invalid_argument("checkDrives: the loads are not of this robot's joints");
  for (int j = 0; j < robot.dof(); ++j) {
    const Drive* drive = robot.drive(j);
    if (!drive) continue;
    report.driveMass += drive->mass();
    const DriveUtilisation u = checkDrive(*drive, loads[static_cast<std::size_t>(j)], dwell);
    if (report.worstJoint < 0 || u.worstUtilisation() > report.worstUtilisation) {
      report.worstJoint = j;
      report.worstUtilisation = u.worstUtilisation();
    }
    report.joints[static_cast<std::size_t>(j)] = u;
  }
  // The joints' own limits, as the path's events check them (no margin).
  double worstExcess = 1.0;
  for (int j = 0; j < robot.dof(); ++j) {
    const Joint& joint = robot.joints[static_cast<std::size_t>(j)];
    const JointLoad& l = loads[static_cast<std::size_t>(j)];
    for (const JointLimitExcess& e :
         {JointLimitExcess{j, true, l.peakEffort, joint.effortLimit, l.peakEffortTime},
          JointLimitExcess{j, false, l.peakSpeed, joint.velocityLimit, l.peakSpeedTime}}) {
      if (!(e.value > e.limit)) continue; // within, or no limit (infinite)
      const double excess = e.limit > 0.0 ? e.value / e.limit : std::numeric_limits<double>::infinity();
      if (excess > worstExcess || !report.jointLimit) {
        worstExcess = excess;
        report.jointLimit = e;
      }
    }
  }
  return report;
}

std::string DriveReport::summary(const Robot& robot) const {
  if (worstJoint < 0) return "no drives";
  const DriveUtilisation& u = *joints[static_cast<std::size_t>(worstJoint)];
  const int c = static_cast<int>(u.worst);
  std::ostringstream s;
  const std::string& name = robot.joints[static_cast<std::size_t>(worstJoint)].name;
  s << "joint " << worstJoint + 1 << (name.empty() ? "" : " (" + name + ")") << ": "
    << driveCheckTitle(u.worst) << " at " << utilisationText(u.utilisation[c])
    << " of its rating";
  if (u.worst != DriveCheck::MotorRms && u.worst != DriveCheck::GearRated)
    s << " at t = " << u.time[c] << " s";
  const bool drivesPass = worstUtilisation * (1.0 + margin) <= 1.0;
  s << (drivesPass ? "" : margin > 0.0 ? " (fails with margin " + utilisationText(margin) + ")" : " (fails)");
  if (jointLimit) {
    const JointLimitExcess& e = *jointLimit;
    const Joint& joint = robot.joints[static_cast<std::size_t>(e.joint)];
    const char* unit = e.effort ? (joint.isRevolute() ? " N m" : " N")
                                : (joint.isRevolute() ? " rad/s" : " m/s");
    s << "; joint " << e.joint + 1 << (joint.name.empty() ? "" : " (" + joint.name + ")")
      << (e.effort ? " needs " : " moves at ") << e.value << unit << " at t = " << e.time
      << " s, beyond its " << (e.effort ? "effort" : "velocity") << " limit of " << e.limit << unit
      << " (fails)";
  }
  return s.str();
}

} // namespace ms
