#pragma once
/// \file
/// A planned path (trajectory/trajectory.hpp) as CSV: one line per sample.

#include "trajectory/trajectory.hpp"

#include <string>

namespace ms {

/// Columns: t, segment (1-based), reached (0/1), x, y, z (the tool's planned position), then
/// q1..qn, qd1..qdn, qdd1..qddn, tau1..taun, then CN, KM, FM, MSV, DM, DI ("inf" and "nan"
/// spelled out). SI units, angles in radians.
std::string trajectoryCsv(const Robot& robot, const TrajectoryResult& result);

} // namespace ms
