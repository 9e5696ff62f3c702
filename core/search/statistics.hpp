#pragma once
/// \file
/// Statistics of one generation's fitness values, as every search reports them.

#include <limits>
#include <span>

namespace ms {

struct FitnessStatistics {
  int best = -1; ///< index of the lowest value (the first of equal ones); -1 for no values
  double mean = std::numeric_limits<double>::quiet_NaN();   ///< of the finite values
  double spread = std::numeric_limits<double>::quiet_NaN(); ///< their standard deviation (1/n)
  int finite = 0;                                           ///< how many values are finite
};

/// The lowest value (NaN counts as worse than anything, +inf included) and the mean and
/// spread of the finite values; mean and spread are NaN when no value is finite.
FitnessStatistics fitnessStatistics(std::span<const double> values);

} // namespace ms
