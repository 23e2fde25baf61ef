// BlendTally: what a cell's hand-overs between motions came to (hand_over.hpp): corners the
// robots passed without stopping, corners where a blend was asked for and the robot stopped
// exactly instead (a collision, a limit, a control that cannot hand over), and the control time
// the blends saved against stopping at every corner, as planned.
#pragma once

#include <atomic>
#include <cstdint>

namespace centric {

struct BlendTotals {
  std::uint64_t blended = 0;      // corners passed without a stop
  std::uint64_t exact_stops = 0;  // corners with a blend asked for where the robot stopped
  double saved_s = 0.0;           // [s] planned saving of the blended ones
  /// The farthest the moved point strayed from a corner while off the programmed path, as a
  /// share of that corner's radius (into a line or arc: the whole transition; into a PTP,
  /// whose path is its own: where it left). <= 1 when every blend kept within its radius.
  double max_deviation_share = 0.0;
};

class BlendTally {
 public:
  void add_blend(double saved_s, double deviation_share) {
    blended_.fetch_add(1);
    saved_ns_.fetch_add(static_cast<std::int64_t>(saved_s * 1e9));
    double seen = deviation_.load();
    while (deviation_share > seen && !deviation_.compare_exchange_weak(seen, deviation_share)) {
    }
  }
  void add_exact_stop() { exact_.fetch_add(1); }
  BlendTotals totals() const {
    return {blended_.load(), exact_.load(), 1e-9 * static_cast<double>(saved_ns_.load()), deviation_.load()};
  }

 private:
  std::atomic<std::uint64_t> blended_{0}, exact_{0};
  std::atomic<std::int64_t> saved_ns_{0};
  std::atomic<double> deviation_{0.0};
};

}  // namespace centric
