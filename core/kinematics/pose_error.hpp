#pragma once
/// \file
/// How far a tool pose is from a waypoint: the one residual that IK minimises and that task
/// analysis and design runs report.
///
/// Components, in this order: the constrained position differences target - tool [m]; then, if
/// all three angles are constrained, the rotation vector of R_target R_tool^T [rad], else each
/// constrained roll-pitch-yaw difference wrapped to [-pi, pi]. The angular components are
/// weighted by w = tolerance / orientation_tolerance, so that a residual within both
/// tolerances has a comparable size in each part.

#include "model/robot.hpp"
#include "model/task.hpp"

#include <Eigen/Geometry>

namespace ms {

/// At most six components, on the stack.
using PoseResidualVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

struct PoseError {
  double position = 0.0;        ///< norm of the constrained position differences [m]
  double orientation = 0.0;     ///< rotation angle, or largest constrained angle difference [rad]
  double weightedSquared = 0.0; ///< position^2 + (tolerance / orientation_tolerance)^2 * angles^2
  bool within(const Waypoint& w) const {
    return position <= w.tolerance && orientation <= w.orientationTolerance;
  }
};

/// The residual components of `tool` against `target` (see the file comment) into `e`, and
/// the position and orientation errors. Does not allocate.
PoseError poseResidual(const Eigen::Isometry3d& tool, const Waypoint& target,
                       PoseResidualVector& e);

/// The errors alone.
PoseError poseError(const Eigen::Isometry3d& tool, const Waypoint& target);

} // namespace ms
