// What the cell's MotionGuard and its MotionMonitor share: one CollisionWorld (read again for
// every check), the lock that makes its checks one after the other, and the totals.
#pragma once

#include "centric/command/motion_guard.hpp"
#include "centric/planning/trajectory_check.hpp"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace centric::detail {

struct GuardedWorld {
  MotionGuardOptions options;
  std::unique_ptr<CollisionWorld> world;  // none when the policy is off
  std::vector<std::string> obstacles;
  std::mutex mutex;
  GuardTotals totals;
  unsigned searches = 0;  // planned paths so far (each search its own seed)

  bool off() const { return options.policy == CollisionPolicy::off; }
  TrajectoryCheckOptions check() const { return {options.max_move, options.cycle}; }
};

}  // namespace centric::detail
