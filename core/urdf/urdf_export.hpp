#pragma once
/// \file
/// URDF export: a robot as a URDF document that ROS tools (RViz, kdl_parser, MoveIt) read.
///
/// Layout of the document, for a robot with n joints (names in brackets are used when the robot
/// has them, as a robot imported from URDF does: Robot::baseName, Link::name, Robot::toolName;
/// a name that is taken gets `_2`, `_3`, ...):
/// - `base_link` [baseName], the root, is the world (base) frame. A fixed joint `base_joint`
///   with origin Robot::base carries `link0`, the DH frame {S_0}.
/// - `link<i>` [Link::name] (i = 1..n) is the DH frame {S_i}: its frame is exactly that DH
///   frame, so its `<inertial>` holds Link::mass, the origin at Link::com and Link::inertia.
/// - Modified DH: joint i (a URDF joint named after the robot's joint) connects link<i-1> to
///   link<i> with origin Rx(alpha) Tx(a) Rz(offset) Tz(d) (revolute) or Rx(alpha) Tx(a) Rz(theta)
///   Tz(offset) (prismatic) and axis (0, 0, sign).
/// - Standard DH: the joint axis is z_{i-1}, but {S_i} is not on it, so each row is a joint from
///   link<i-1> to a massless `link<i>_axis` (origin Rz(offset) Tz(d) or Rz(theta) Tz(offset),
///   axis (0, 0, sign)) followed by a fixed joint `link<i>_dh` with origin Tx(a) Rx(alpha).
/// - A fixed joint `tool_joint` [toolName + `_joint`] with origin Robot::tool carries the link
///   `tool` [toolName]. A link whose name is the tool's (a chain imported up to that link)
///   is called `<name>_dh`: the tool frame keeps the name, at its original pose.
/// - URDF q equals our q: sign and offset are in the axis and the origins, so q = 0 is the same
///   pose in both. Limits are those of q; a revolute joint with no limits becomes `continuous`;
///   an infinite bound of any other joint is written as +-kUrdfUnboundedLimit (URDF has no
///   infinity) and read back as infinite. Velocity and effort limits are written as the joint
///   has them, an unknown one as kUrdfUnboundedLimit (urdfExportNotes() says which); damping
///   and friction as `<dynamics>` when not 0.
/// - `<visual>` and `<collision>`: the robot's kept shapes (Robot::baseShapes on the root,
///   Link::shapes on link<i>, whose frame is the one they are expressed in) with their
///   materials; for a robot without any, cylinders along the constant a and d segments and
///   from the last frame to the tool, as the 3D view draws the arm (a prismatic joint's travel
///   is not drawn). Gravity is not part of URDF and is not written.
///
/// Numbers are written with the shortest decimal form that reads back to the same double.

#include "io/atomic_file.hpp"
#include "model/robot.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ms {

/// The magnitude that stands for an infinite joint limit in a URDF file [rad or m].
inline constexpr double kUrdfUnboundedLimit = 1e9;

/// What the export writes in place of what the robot does not know: joints with no velocity
/// or effort limit (written as kUrdfUnboundedLimit, never as 0, which MoveIt would read as a
/// limit of zero), and the drives, which URDF cannot hold (their mass, armature and friction are
/// left out). One sentence per kind; empty when everything is written.
std::vector<std::string> urdfExportNotes(const Robot& robot);

/// The robot as URDF text (layout above).
/// \throws ValidationError if the robot is not valid (see validate()).
std::string robotToUrdf(const Robot& robot);

/// Writes robotToUrdf(robot) to `file` atomically (see writeFileAtomically()).
/// \throws ValidationError for an invalid robot, std::runtime_error if the file cannot be written
/// (FileExistsError with WriteMode::NoReplace when it exists).
void saveUrdf(const Robot& robot, const std::filesystem::path& file,
              WriteMode mode = WriteMode::Replace);

} // namespace ms
