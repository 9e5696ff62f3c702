#pragma once
/// \file
/// The checks of a joint's drive along a timed path (trajectory/trajectory.hpp), with the
/// motor-side torque of model/drive.hpp:
///
///     motor speed  w_m = G qd
///     motor torque tau_m = tau_out / (G eta) + (J_m + J_g) G qdd   (tau_out qd >= 0)
///                  tau_m = tau_out eta / G + (J_m + J_g) G qdd     (tau_out qd < 0)
///
/// where tau_out is the torque the gearbox delivers: the joint's torque (dynamics with the
/// drives' masses and friction and the payload) without the drive's own armature.
///
/// Each check is a utilisation, the value over its rating (1 = at the rating):
/// - motor peak: max |tau_m| / peak torque;
/// - motor RMS: the RMS of tau_m over the cycle (the path, then `dwell` seconds holding its last
///   pose at rest: the static torque there, with the payload) / continuous torque, the thermal
///   check;
/// - motor speed: max |w_m| / maximum speed;
/// - envelope: max over the samples of |tau_m| / the envelope's torque at |w_m| (a sample
///   beyond the maximum speed counts as |w_m| / maximum speed);
/// - gearbox peak: max |tau_out| / its peak torque;
/// - gearbox rated: the RMS of tau_out / its rated torque;
/// - gearbox speed: max |w_m| / its maximum input speed (0 when it has none).
/// RMS values integrate the square by the trapezoidal rule over the samples' times. A drive
/// passes with safety margin m when every utilisation times (1 + m) is at most 1.
///
/// The joints' own limits are checked as the timed path checks them (its effort-limit and
/// velocity-limit events): |tau| (the dynamics' torque, the armature's included) and |qd| at
/// most the joint's effort and velocity limits, without margin. Drives pass only where the
/// path has no such event, so `size` and `trajectory` agree on what passes.

#include "model/drive.hpp"
#include "model/robot.hpp"
#include "model/task.hpp"
#include "trajectory/trajectory.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ms {

enum class DriveCheck { MotorPeak, MotorRms, MotorSpeed, Envelope, GearPeak, GearRated, GearSpeed };
inline constexpr int kDriveCheckCount = 7;
inline constexpr std::array<DriveCheck, kDriveCheckCount> kAllDriveChecks{
    DriveCheck::MotorPeak, DriveCheck::MotorRms,  DriveCheck::MotorSpeed, DriveCheck::Envelope,
    DriveCheck::GearPeak,  DriveCheck::GearRated, DriveCheck::GearSpeed};
/// "motor-peak", "motor-rms", "motor-speed", "envelope", "gear-peak", "gear-rated", "gear-speed".
std::string_view driveCheckName(DriveCheck check);
/// "motor peak torque", ..., for messages.
std::string_view driveCheckTitle(DriveCheck check);

/// A utilisation as percent text: 3 significant digits below 100 %, whole percent above
/// ("45.6 %", "7890 %"); without " %" when `unit` is false (table cells under a [%] header).
std::string utilisationText(double utilisation, bool unit = true);

/// One joint's motion and gearbox output torque along the path.
struct JointLoad {
  std::vector<double> time, qd, qdd, tauOut;
  /// The output torque that holds the path's last pose at rest (the dwell's torque).
  double hold = 0.0;
  /// The largest |tau| (the joint's torque, the armature's included) and |qd|, and their times.
  double peakEffort = 0.0, peakEffortTime = 0.0, peakSpeed = 0.0, peakSpeedTime = 0.0;
};

/// A joint's own effort or velocity limit exceeded on the path.
struct JointLimitExcess {
  int joint = 0;
  bool effort = true;  ///< else the velocity limit
  double value = 0.0;  ///< [N m or N; rad/s or m/s]
  double limit = 0.0;
  double time = 0.0;   ///< [s]
};

/// The loads of every joint of `robot` (with its drives) carrying `payload` along `samples`.
std::vector<JointLoad> jointLoads(const Robot& robot, const Payload& payload,
                                  const std::vector<TrajectorySample>& samples);

struct DriveUtilisation {
  std::array<double, kDriveCheckCount> utilisation{}; ///< kAllDriveChecks order
  std::array<double, kDriveCheckCount> value{};       ///< [N m, rad/s; N for a screw's gear]
  std::array<double, kDriveCheckCount> rating{};      ///< infinite where there is none
  std::array<double, kDriveCheckCount> time{};        ///< of the worst sample (peaks) [s]
  DriveCheck worst = DriveCheck::MotorPeak;
  double worstUtilisation() const { return utilisation[static_cast<int>(worst)]; }
  bool passes(double margin) const { return worstUtilisation() * (1.0 + margin) <= 1.0; }
};

/// The drive's utilisations on the load; `dwell` [s] >= 0 lengthens the cycle by holding the
/// path's last pose at rest (load.hold).
DriveUtilisation checkDrive(const Drive& drive, const JointLoad& load, double dwell = 0.0);

/// The motor's operating points (|w_m|, |tau_m|) along the load, for torque-speed charts.
std::vector<std::pair<double, double>> motorOperatingPoints(const Drive& drive,
                                                            const JointLoad& load);

struct DriveReport {
  std::vector<std::optional<DriveUtilisation>> joints; ///< per joint; unset: no drive
  int worstJoint = -1;                                 ///< -1: no drives
  double worstUtilisation = 0.0;
  double margin = 0.0;
  double driveMass = 0.0; ///< of all drives [kg]
  /// The joint limit exceeded most (value over limit), when one is.
  std::optional<JointLimitExcess> jointLimit;
  bool passes() const {
    return worstJoint >= 0 && worstUtilisation * (1.0 + margin) <= 1.0 && !jointLimit;
  }
  /// "joint 2 (q2): motor RMS torque at 112 % of its rating at ..." for the worst joint, and
  /// the joint limit exceeded, if one is.
  std::string summary(const Robot& robot) const;
};

/// Checks every drive of the robot on its joints' loads (jointLoads() of the same robot).
DriveReport checkDrives(const Robot& robot, const std::vector<JointLoad>& loads,
                        double margin = 0.0, double dwell = 0.0);
/// Checks every drive of the robot along the samples of a planned path.
DriveReport checkDrives(const Robot& robot, const Payload& payload,
                        const std::vector<TrajectorySample>& samples, double margin = 0.0,
                        double dwell = 0.0);

} // namespace ms
