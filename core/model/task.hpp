#pragma once
/// \file
/// A task: end-effector waypoints, each constraining some of x, y, z, roll, pitch, yaw.

#include <Eigen/Core>

#include <bitset>
#include <optional>
#include <string>
#include <vector>

namespace ms {

/// Which of the six pose components (x, y, z, roll, pitch, yaw) a waypoint constrains. The same
/// bits select rows of the geometric Jacobian [v; omega] for the indices (see indices.hpp).
class ComponentMask {
public:
  enum Component { X = 0, Y, Z, Roll, Pitch, Yaw };

  constexpr ComponentMask() = default;
  static ComponentMask position() { return ComponentMask(0b000111); }
  static ComponentMask fullPose() { return ComponentMask(0b111111); }
  static ComponentMask fromBits(unsigned bits) { return ComponentMask(bits & 0b111111u); }

  bool has(Component c) const { return (m_bits >> c) & 1u; }
  void set(Component c, bool on = true) {
    m_bits = on ? (m_bits | (1u << c)) : (m_bits & ~(1u << c));
  }
  unsigned bits() const { return m_bits; }
  bool empty() const { return m_bits == 0; }
  bool anyPosition() const { return (m_bits & 0b000111u) != 0; }
  bool anyOrientation() const { return (m_bits & 0b111000u) != 0; }
  int count() const { return static_cast<int>(std::bitset<6>(m_bits).count()); }
  /// "x,y,z,roll,pitch,yaw" style text of the set components.
  std::string toString() const;

  friend bool operator==(ComponentMask a, ComponentMask b) { return a.m_bits == b.m_bits; }
  friend bool operator!=(ComponentMask a, ComponentMask b) { return a.m_bits != b.m_bits; }

private:
  constexpr explicit ComponentMask(unsigned bits) : m_bits(bits) {}
  unsigned m_bits = 0;
};

/// Parses one component name ("x", "y", "z", "roll", "pitch", "yaw"); nullopt if unknown.
std::optional<ComponentMask::Component> componentFromName(const std::string& name);
const char* componentName(ComponentMask::Component c);

struct Waypoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< in the base frame [m]
  std::optional<Eigen::Vector3d> rpy;                 ///< roll, pitch, yaw [rad], if given
  ComponentMask constrained = ComponentMask::position();
  double tolerance = 1e-3;            ///< position tolerance [m]
  double orientationTolerance = 1e-2; ///< orientation tolerance [rad]
};

/// A box or a sphere in the base frame: the task region of workspace analyses
/// (workspace/workspace.hpp) and of the GCI in design runs.
struct WorkspaceRegion {
  enum class Shape { Box, Sphere } shape = Shape::Box;
  Eigen::Vector3d lower = Eigen::Vector3d::Zero(), upper = Eigen::Vector3d::Zero(); ///< box [m]
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(); ///< sphere [m]
  double radius = 0.0;                              ///< sphere [m]

  bool contains(const Eigen::Vector3d& p) const;
  /// "box [x0, y0, z0] - [x1, y1, z1] m", "sphere at [x, y, z] m, radius r m".
  std::string description() const;
};

/// How the tool moves from one waypoint to the next (trajectory/trajectory.hpp).
enum class SegmentKind {
  Ptp,  ///< joint space: every joint from its value at one waypoint to the next, synchronised
  Lin,  ///< a straight line for the position, the shortest rotation (slerp) for the orientation
  Circ, ///< a circular arc through `via` for the position, slerp for the orientation
};

/// The time laws (trajectory/time_law.hpp has their table).
enum class TimeLawKind {
  Trapezoid, ///< a trapezoidal speed profile
  Quintic,   ///< the path parameter as 10 tau^3 - 15 tau^4 + 6 tau^5 (continuous acceleration)
};

/// The time law of a segment: rest to rest, by default a trapezoidal speed profile.
struct TimeLaw {
  /// Peak speed and acceleration: along the path [m/s, m/s^2] for LIN and CIRC (along the
  /// orientation's rotation angle [rad/s, rad/s^2] when the position does not move), of every
  /// joint [rad/s or m/s, and per s^2] for PTP (each joint also within its velocity limit).
  double speed = 0.25;
  double acceleration = 1.0;
  double duration = 0.0; ///< > 0: the segment takes this long, and speed and acceleration are unused
  TimeLawKind kind = TimeLawKind::Trapezoid;
};

struct PathSegment { ///< from waypoint i to waypoint i + 1
  SegmentKind kind = SegmentKind::Lin;
  TimeLaw law;
  Eigen::Vector3d via = Eigen::Vector3d::Zero(); ///< CIRC: a point of the arc between its ends [m]
  /// LIN into LIN: the tool does not stop at this segment's end waypoint but leaves the line
  /// this far before it [m] (at most half of either line) on the arc tangent to both lines, and
  /// the chain of segments so joined moves by one time law (its first segment's). 0: stop.
  double blend = 0.0;
};

/// A load the tool carries: a rigid body fixed to the tool frame.
struct Payload {
  double mass = 0.0;                                 ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();     ///< in the tool frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); ///< about the COM, tool frame axes [kg m^2]
};

/// The task as a timed path: one segment per pair of consecutive waypoints, and the payload.
struct TaskPath {
  std::vector<PathSegment> segments;
  Payload payload;
  /// Joint values at the first waypoint (the start branch); unset: the task analysis' choice.
  std::optional<Eigen::VectorXd> start;
};

struct Task {
  std::string name;
  std::vector<Waypoint> waypoints;
  /// The timed path through the waypoints; unset: the waypoints are judged one by one.
  std::optional<TaskPath> path;
  /// Where the task happens, when given: workspace analyses and the GCI of design runs count
  /// only the samples whose tool point lies in it.
  std::optional<WorkspaceRegion> region;
};

} // namespace ms
