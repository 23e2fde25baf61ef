#include "centric/svg_axes.hpp"

#include <algorithm>
#include <cmath>

namespace centric::app {
namespace {

double nice_step(double raw) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  // The tolerance keeps 0.2 / 0.1 = 2.0000000000000004 a step of 2, not 5.
  constexpr double kSlack = 1e-9;
  if (fraction <= 1.0 + kSlack) return magnitude;
  if (fraction <= 2.0 + kSlack) return 2.0 * magnitude;
  if (fraction <= 5.0 + kSlack) return 5.0 * magnitude;
  return 10.0 * magnitude;
}

// Ticks beyond this many mean the step lost precision against the values (never for sane data).
constexpr int kMaxTicks = 100;

}  // namespace

PlotAxis nice_axis(double lo, double hi, double pad, int target_ticks) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return {};
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  // A span lost in the values' rounding is no span: widen around the value.
  if (hi - lo <= 1e-9 * magnitude || hi - lo < 1e-300) {
    const double half = magnitude > 0 ? 0.1 * magnitude : 1.0;
    lo -= half;
    hi += half;
  } else {
    const double margin = pad * (hi - lo);
    lo -= margin;
    hi += margin;
  }
  return {.lo = lo, .hi = hi, .step = nice_step((hi - lo) / std::max(1, target_ticks))};
}

std::vector<double> axis_ticks(const PlotAxis& axis) {
  std::vector<double> ticks;
  const double first = std::ceil(axis.lo / axis.step - 1e-9);
  const double last = std::floor(axis.hi / axis.step + 1e-9);
  for (double k = first; k <= last && ticks.size() < kMaxTicks; k += 1.0) ticks.push_back(k * axis.step);
  return ticks;
}

int tick_decimals(double step) {
  return std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 15);
}

}  // namespace centric::app
