#pragma once
/// \file
/// Inverse kinematics with EvoNorm, as the thesis solved it (section 2.2.2): minimise the
/// waypoint's error over the joint box with forward kinematics only. Slow and approximate
/// compared with IkSolver; offered to reproduce and compare with the thesis.

#include "ik/ik_solver.hpp"
#include "search/evonorm.hpp"

namespace ms {

/// Minimises |e|^2 (the residual of IkSolver, orientation rows weighted alike) over the joint
/// limits (revolute joints without limits: [-pi, pi]; prismatic: [-R, R], R the robot's reach).
/// The status is Converged when the best individual is within the waypoint's tolerances, else
/// Unreachable with the best individual as the closest pose found.
IkResult solveIkEvoNorm(const Robot& robot, const Waypoint& target, const EvoNormOptions& options);

} // namespace ms
