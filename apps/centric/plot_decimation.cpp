#include "centric/plot_decimation.hpp"

#include <algorithm>
#include <cmath>

namespace centric::app {

std::vector<std::size_t> decimate_min_max(const std::vector<double>& values, std::size_t budget) {
  budget = std::max<std::size_t>(budget, 4);
  const std::size_t n = values.size();
  std::vector<std::size_t> kept;
  auto keep = [&](std::size_t i) {
    if (std::isfinite(values[i])) kept.push_back(i);
  };
  if (n <= budget) {
    kept.reserve(n);
    for (std::size_t i = 0; i < n; ++i) keep(i);
    return kept;
  }
  kept.reserve(budget);
  keep(0);
  // The inner samples 1 .. n-2 in `buckets` runs of (almost) equal length.
  const std::size_t inner = n - 2;
  const std::size_t buckets = (budget - 2) / 2;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = 1 + b * inner / buckets;
    const std::size_t end = 1 + (b + 1) * inner / buckets;
    std::size_t lowest = n, highest = n;
    for (std::size_t i = begin; i < end; ++i) {
      if (!std::isfinite(values[i])) continue;
      if (lowest == n || values[i] < values[lowest]) lowest = i;
      if (highest == n || values[i] > values[highest]) highest = i;
    }
    if (lowest == n) continue;
    // In time order, so the line runs through both.
    kept.push_back(std::min(lowest, highest));
    if (lowest != highest) kept.push_back(std::max(lowest, highest));
  }
  keep(n - 1);
  return kept;
}

}  // namespace centric::app
