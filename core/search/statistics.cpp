#include "search/statistics.hpp"

#include <algorithm>
#include <cmath>

namespace ms {

FitnessStatistics fitnessStatistics(std::span<const double> values) {
  FitnessStatistics s;
  double sum = 0.0, sumSq = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double f = values[i];
    if (s.best < 0) {
      s.best = static_cast<int>(i);
    } else {
      const double b = values[static_cast<std::size_t>(s.best)];
      if (!std::isnan(f) && (std::isnan(b) || f < b)) s.best = static_cast<int>(i);
    }
    if (std::isfinite(f)) {
      sum += f;
      sumSq += f * f;
      ++s.finite;
    }
  }
  if (s.finite > 0) {
    s.mean = sum / s.finite;
    s.spread = std::sqrt(std::max(0.0, sumSq / s.finite - s.mean * s.mean));
  }
  return s;
}

} // namespace ms
