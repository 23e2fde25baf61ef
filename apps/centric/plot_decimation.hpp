// Fewer points for long signals without losing their extremes: a 100k-sample run drawn with
// every sample would make a multi-megabyte SVG, and plain subsampling could skip the one
// sample where a joint touched its limit.
#pragma once

#include <cstddef>
#include <vector>

namespace centric::app {

/// Indices (ascending) of the samples of `values` to draw, at most `budget` (>= 4) of them.
/// All finite samples when they fit; otherwise the first and last sample and, of each of
/// (budget - 2) / 2 consecutive runs of samples, the smallest and the largest — so the global
/// minimum and maximum are always drawn. Non-finite samples are never drawn.
std::vector<std::size_t> decimate_min_max(const std::vector<double>& values, std::size_t budget);

}  // namespace centric::app
