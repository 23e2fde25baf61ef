// Plot axes with "nice" tick steps (1, 2 or 5 times a power of ten) for the run's SVG plots.
#pragma once

#include <vector>

namespace centric::app {

struct PlotAxis {
  double lo = 0, hi = 1;  // the axis range, lo < hi
  double step = 0.2;      // distance between ticks, 1, 2 or 5 * 10^k
};

/// An axis showing [lo, hi] (finite, lo <= hi) widened by `pad` times its span on both sides,
/// with about `target_ticks` ticks. A zero span (constant data, one sample) is widened to a
/// non-zero one around the value; non-finite bounds give [0, 1].
PlotAxis nice_axis(double lo, double hi, double pad = 0.0, int target_ticks = 5);

/// The tick values of `axis`: the multiples of its step within [lo, hi].
std::vector<double> axis_ticks(const PlotAxis& axis);

/// Digits after the point that labels of ticks `step` apart need (0 for steps >= 1).
int tick_decimals(double step);

}  // namespace centric::app
