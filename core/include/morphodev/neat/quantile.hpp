#pragma once

/// @file
/// The one quantile of morphodev: linear interpolation between the closest ranks (Hyndman and
/// Fan's definition 7, the default of numpy.percentile / numpy.quantile and of pandas'
/// Series.quantile, which the Python analysis uses). numpy evaluates the interpolation from the
/// upper neighbour when the fraction is 0.5 or more, so a figure may differ in its last bit.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace morphodev::neat {

/// The q-quantile (0 <= q <= 1) of values sorted ascending: with p = q (n - 1) and k = floor(p),
/// sorted[k] + (p - k) (sorted[k + 1] - sorted[k]). 0 for no values.
inline double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

/// The q-quantile of values in any order (see quantile_of_sorted).
inline double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return quantile_of_sorted(values, q);
}

}  // namespace morphodev::neat
