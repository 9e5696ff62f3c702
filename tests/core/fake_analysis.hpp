#pragma once
// A hand-built one-waypoint task analysis, for tests of the comparison (core and GUI).

#include "analysis/task_analysis.hpp"

#include <cmath>
#include <string>

namespace ms::test {

/// One waypoint with the given status, CN, KM and DM; FM = 1/KM, MSV = KM/2, DI = CN - 1, so
/// the best robot of each index is known by construction.
inline TaskAnalysis fakeAnalysis(const std::string& name, IkStatus status, double cn, double km,
                                 double dm) {
  TaskAnalysis a;
  a.robot = name;
  WaypointAnalysis w;
  w.status = status;
  w.indices.cn = cn;
  w.indices.km = km;
  w.indices.fm = 1.0 / km;
  w.indices.msv = km / 2;
  w.indices.dm = dm;
  w.indices.di = cn - 1.0;
  a.waypoints = {w};
  a.reachedCount = status == IkStatus::Converged ? 1 : 0;
  for (std::size_t k = 0; k < 6; ++k) {
    const double v = w.indices.value(kAllIndices[k]);
    a.summary[k] = a.reachedCount && !std::isnan(v) ? IndexSummary{v, v, v, 1} : IndexSummary{};
  }
  return a;
}

} // namespace ms::test
