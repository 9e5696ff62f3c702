#pragma once
/// \file
/// The drive of a joint: a motor, a gearbox, friction, and where the drive's mass sits.
///
/// Joint side and motor side. G is the gearbox's ratio (motor turns per joint turn; for a
/// prismatic joint's screw, motor radians per metre, 2 pi / lead). The motor turns at G qd. The
/// dynamics (dynamics/dynamics.hpp) see a drive as
/// - its armature G^2 (J_m + J_g) on the diagonal of M (the rotor's and the gearbox's input
///   inertia, reflected; the gyroscopic torques of the spinning rotor are neglected, as in the
///   armature model of Corke's Robotics Toolbox and of URDF/MuJoCo `armature`);
/// - its friction on the joint side, viscous B qd plus Coulomb F sign(qd), in tau;
/// - its mass (motor plus gearbox) as a point mass on the link it is mounted on.
/// With no drives the dynamics are those of the bare links.
///
/// The checks of drive/drive_check.hpp go back to the motor side: the gearbox delivers
/// tau_out = tau - G^2 (J_m + J_g) qdd (the joint's torque without the drive's own armature), and
/// the motor gives tau_m = tau_out / (G eta) + (J_m + J_g) G qdd when it drives the load
/// (tau_out qd >= 0, also at rest), tau_out eta / G + (J_m + J_g) G qdd when the load drives it.

#include <Eigen/Core>

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace ms {

struct Motor {
  std::string name;
  std::string manufacturer;
  std::string kind;               ///< free text ("servo", "bldc", ...)
  double rotorInertia = 0.0;      ///< [kg m^2]
  double continuousTorque = 0.0;  ///< rated (thermal) torque [N m]
  double peakTorque = 0.0;        ///< [N m]
  double maxSpeed = 0.0;          ///< [rad/s]
  /// The peak torque the motor gives at a speed: (speed [rad/s], torque [N m]) points, speeds
  /// increasing from 0, interpolated linearly. Empty: peakTorque up to maxSpeed.
  std::vector<std::pair<double, double>> envelope;
  double mass = 0.0;                                        ///< [kg]
  double torqueConstant = 0.0;                              ///< [N m / A]; 0: not given
  double price = std::numeric_limits<double>::quiet_NaN(); ///< NaN: not given
  std::string datasheet;                                    ///< where the figures come from

  /// The envelope's torque at `speed` (>= 0): linear between its points, the last point's
  /// torque beyond it up to maxSpeed; 0 beyond maxSpeed.
  double envelopeTorque(double speed) const;
};

struct Gearbox {
  std::string name;
  std::string manufacturer;
  /// "harmonic", "planetary", "cycloidal", ... (rotary: for revolute joints) or "ballscrew"
  /// (linear: for prismatic joints, ratio in rad/m and torques in N).
  std::string kind;
  double ratio = 1.0;         ///< input turns per output turn (rad/m for a screw)
  double efficiency = 1.0;    ///< in (0, 1]
  double inertia = 0.0;       ///< at the input (motor) side [kg m^2]
  double ratedTorque = 0.0;   ///< at the output, for continuous use (RMS) [N m or N]
  double peakTorque = 0.0;    ///< at the output, momentary [N m or N]
  double maxInputSpeed = std::numeric_limits<double>::infinity(); ///< [rad/s]
  double mass = 0.0;                                        ///< [kg]
  double price = std::numeric_limits<double>::quiet_NaN(); ///< NaN: not given
  std::string datasheet;

  /// A screw, which turns rotation into the translation of a prismatic joint.
  bool linear() const { return kind == "ballscrew" || kind == "leadscrew"; }
};

/// A joint's drive.
struct Drive {
  Motor motor;
  Gearbox gearbox;
  double viscous = 0.0; ///< joint-side viscous friction [N m s/rad or N s/m]
  double coulomb = 0.0; ///< joint-side Coulomb friction [N m or N]
  /// Where the drive's mass sits. Unplaced: on the body before the joint, at the joint's origin
  /// (drivePlacement()). Placed: on body `frame` (0 the base, i the link moved by joint i, 1-based
  /// as the DH frames {S_i}) at `offset` in that frame [m].
  bool placed = false;
  int frame = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();

  double mass() const { return motor.mass + gearbox.mass; }
  /// G^2 (J_m + J_g), the drive's inertia seen at the joint [kg m^2 or kg].
  double armature() const {
    return gearbox.ratio * gearbox.ratio * (motor.rotorInertia + gearbox.inertia);
  }
};

/// Motors and gearboxes to choose from (io/drive_catalogue.hpp reads and writes them).
struct DriveCatalogue {
  std::vector<Motor> motors;
  std::vector<Gearbox> gearboxes;
};

/// The motor-gearbox pairs of `catalogue` for a revolute (rotary gearboxes) or prismatic
/// (screws) joint, as (motor, gearbox) indices: every motor with every fitting gearbox, in the
/// catalogue's order. A design run's drive choice picks one of them.
std::vector<std::pair<std::size_t, std::size_t>> drivePairs(const DriveCatalogue& catalogue,
                                                            bool revolute);

} // namespace ms
