// PlanningTally: what a cell's commands spent processing (selection, IK, trajectory planning):
// how many were executed and their wall time. Shared between the Cell and the commands that
// add to it, so that a command still finishing its processing on the control's thread when the
// cell is taken down (its issuer told already) adds to a tally that still exists.
#pragma once

#include <atomic>
#include <cstdint>

namespace centric {

struct PlanningTotals {
  std::uint64_t commands = 0;
  double wall_s = 0.0;
};

class PlanningTally {
 public:
  void add(double wall_s) {
    commands_.fetch_add(1);
    ns_.fetch_add(static_cast<std::int64_t>(wall_s * 1e9));
  }
  PlanningTotals totals() const { return {commands_.load(), 1e-9 * static_cast<double>(ns_.load())}; }

 private:
  std::atomic<std::uint64_t> commands_{0};
  std::atomic<std::int64_t> ns_{0};
};

}  // namespace centric
