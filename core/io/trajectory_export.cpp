#include "io/trajectory_export.hpp"

#include <cmath>
#include <sstream>

namespace ms {

std::string trajectoryCsv(const Robot& robot, const TrajectoryResult& r) {
  const int n = robot.dof();
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(12);
  s << "t,segment,reached,x,y,z";
  for (const char* what : {"q", "qd", "qdd", "tau"})
    for (int j = 1; j <= n; ++j)
      s << ',' << what << j;
  for (Index k : kAllIndices)
    s << ',' << indexName(k);
  s << '\n';
  const auto number = [&s](double v) {
    if (std::isnan(v))
      s << "nan";
    else if (std::isinf(v))
      s << (v > 0 ? "inf" : "-inf");
    else
      s << v;
  };
  for (const TrajectorySample& x : r.samples) {
    s << x.time << ',' << x.segment + 1 << ',' << (x.reached ? 1 : 0);
    for (int c = 0; c < 3; ++c)
      s << ',' << x.target(c);
    for (const JointVector* v : {&x.q, &x.qd, &x.qdd, &x.tau})
      for (int j = 0; j < n; ++j) {
        s << ',';
        number((*v)(j));
      }
    for (Index k : kAllIndices) {
      s << ',';
      number(x.indices.value(k));
    }
    s << '\n';
  }
  return s.str();
}

} // namespace ms
