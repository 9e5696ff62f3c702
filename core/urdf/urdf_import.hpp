#pragma once
/// \file
/// URDF import: a serial chain of revolute, continuous, prismatic and fixed joints as a robot in
/// standard DH.
///
/// How the DH table is recovered (all at q = 0, in the root link's frame, which becomes the
/// world frame):
/// - The chain runs from the root link to the only leaf; every link may have at most one child
///   joint. Fixed joints are folded into their neighbours: their transforms into the geometry,
///   their links' inertials into the body of the nearest moving joint before them.
/// - Joint i's axis line (the joint frame's origin and its axis) becomes z_{i-1}, pointing along
///   the URDF axis, so sign = +1 and our q is the URDF q (limits carry over unchanged).
/// - x_i is the common normal of axes i and i+1, pointing from axis i to axis i+1 (a_i >= 0).
///   Intersecting axes: x_i is along z_{i-1} x z_i (turned to point along x_{i-1}), a_i = 0.
///   Parallel axes (sine of the angle below 1e-8): the normal through the origin of {S_{i-1}},
///   d_i = 0; coincident axes keep x_{i-1}.
/// - {S_0} lies where x_1 meets axis 1, with x_0 = x_1 (so d_1 = 0 and theta_1 = 0 at q = 0);
///   its pose is Robot::base. {S_n} is {S_{n-1}} turned (or slid) by joint n, with a_n = d_n =
///   alpha_n = 0; the pose of the leaf link relative to it is Robot::tool.
/// - A revolute joint's theta at q = 0 becomes its offset; a prismatic joint's d at q = 0 becomes
///   its offset and its angle the row's theta.
/// - Each moving joint's body (its child link and the links fixed to it) gets the summed mass,
///   the common centre of mass and the inertia about it, expressed in {S_i}. Inertials of links
///   before the first moving joint are fixed to the world and are dropped.
/// - Bounds beyond +-kUrdfUnboundedLimit and continuous joints give infinite limits. Gravity is
///   the default (0, 0, -9.81); effort, velocity, dynamics, visuals and collisions are not kept.
/// - The result is checked: its forward kinematics must reproduce the URDF chain's tip pose at
///   several configurations (to 1e-8 of the robot's size), else the import fails.

#include "model/robot.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ms {

/// A URDF document that cannot be imported. The message names the source and says what and
/// where: "robot.urdf: joint 'elbow': axis (0,0,0) is zero".
class UrdfError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

/// The robot described by URDF text; `sourceName` prefixes error messages.
/// \throws UrdfError for malformed XML, an invalid URDF, a chain that is not serial, a floating or
///         planar joint, a mimic joint, a zero or non-unit axis (length off 1 by more than 1e-3),
///         reversed limits, an invalid inertial, no moving joint or more than kMaxJoints.
Robot robotFromUrdf(const std::string& xml, const std::string& sourceName = "<text>");

/// Reads a URDF file and imports it (robotFromUrdf, with the file name in messages).
/// \throws UrdfError, also when the file cannot be read.
Robot loadUrdf(const std::filesystem::path& file);

} // namespace ms
