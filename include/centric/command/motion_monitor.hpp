// MotionMonitor: the cell's eye on motions while they run (MotionGuard::monitor()). A motion
// about to start is checked in time against the other robots' running ones; the robot waits at
// its start until they have passed (admit). When the world changes while motions run (an
// obstacle appears or moves, world_changed), every running motion is checked again from the
// next cycle on; one whose path is now blocked is stopped within limits (RobotControl::stop) and
// says why (take_block), so that its command can plan again from where it stopped.
//
// It sits above control/ because it keeps executions; its checks are the guard's
// (trajectory_check.hpp), under the guard's lock. Policy off: it admits everything unchanged and
// watches nothing.
#pragma once

#include "centric/control/robot_control.hpp"
#include "centric/motion/trajectory.hpp"
#include "centric/planning/collision_world.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace centric {

class Robot;

namespace detail {
struct GuardedWorld;
}

/// Why the monitor stopped a running motion (world_changed).
struct MotionBlock {
  CollisionPair pair;        // what would have collided
  double control_time = 0;   // [s] when the path was found blocked
  double time = 0;           // [s] into the motion where it would have collided
  bool unavoidable = false;  // the stop itself could not keep clear of it
};

class MotionMonitor {
 public:
  explicit MotionMonitor(std::shared_ptr<detail::GuardedWorld> guarded);
  ~MotionMonitor();
  MotionMonitor(const MotionMonitor&) = delete;
  MotionMonitor& operator=(const MotionMonitor&) = delete;

  struct Admitted {
    std::vector<Trajectory> trajectories;  // as given, or delayed at rest at their start
    double waited = 0.0;                   // [s] the delay
  };
  /// `trajectories` of `robots`, about to start at `control`'s next cycle, checked in time
  /// against the watched motions of the other robots that still run: as they are if they keep
  /// clear, else delayed by the shortest wait, in steps of 0.1 s, after which they do.
  /// CollisionError if no wait helps (a robot comes to rest in the way).
  Admitted admit(std::span<const Robot* const> robots, std::vector<Trajectory> trajectories, std::string_view what,
                 const RobotControl& control);

  using WatchId = std::uint64_t;
  /// Keeps an eye on `execution` (of `control`), running `trajectories` of `robots`, until it
  /// ends: later admits check against it, world_changed may stop it. Policy off: nothing (0).
  WatchId watch(std::span<const Robot* const> robots, std::vector<Trajectory> trajectories, Execution execution,
                RobotControl& control);

  /// Call after obstacles were added, moved or removed while motions run (between two control
  /// cycles, as a cycle observer does; names: obstacles that appeared, kept clear like the
  /// others). Every watched running motion is checked again from the next cycle on, against the
  /// world and the other running motions in time; one that is now blocked is stopped (stops
  /// the way its control stops it; a stop that cannot keep clear is still made, marked
  /// unavoidable). Returns how many it stopped.
  /// `changed`: the bodies that appeared or moved, if the caller knows them: only the pairs with
  /// one of them are checked again (what else was free stays free, and a change costs what its
  /// bodies' pairs cost, however many bodies the cell has); empty: only bodies went, nothing is
  /// checked.
  int world_changed(std::span<const std::string> new_obstacles = {},
                    std::optional<std::span<const std::string>> changed = std::nullopt);

  /// Why the monitor stopped the watched motion `id`, told once (none: it did not).
  std::optional<MotionBlock> take_block(WatchId id);

 private:
  struct Running;  // the watched motions and the blocks not yet taken
  std::shared_ptr<detail::GuardedWorld> guarded_;
  std::unique_ptr<Running> running_;
};

}  // namespace centric
