// MotionGuard: no trajectory reaches RobotControl without a collision check. Every cell has one
// (policy off: it checks nothing and every trajectory goes as it is). The robot strategy and
// load sharing hand it every trajectory they made; the guard reads the world again (who holds
// what, where the other robots and the obstacles are now), checks the trajectory
// (trajectory_check.hpp) and, where the policy allows, plans a PTP move around what blocks it
// (plan_around.hpp). Its monitor (motion_monitor.hpp) admits a motion against the running ones
// and watches them while they run.
//
// Thread-safe: commands of robots working in parallel are checked one after the other (one
// CollisionWorld, read again for every check).
#pragma once

#include "centric/motion/trajectory.hpp"
#include "centric/planning/collision_error.hpp"
#include "centric/planning/collision_policy.hpp"
#include "centric/planning/collision_world.hpp"
#include "centric/planning/free_configuration.hpp"
#include "centric/planning/joint_path_planner.hpp"
#include "centric/robot/joint_limits.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace centric {

class Gripper;
class MotionMonitor;
class Robot;
class World;

namespace detail {
struct GuardedWorld;
}

struct MotionGuardOptions {
  CollisionPolicy policy = CollisionPolicy::plan;
  bool line_detours = false;     // a blocked LIN may become a planned path to its last stretch
  double detour_approach = 0.1;  // [m] that last stretch, driven straight
  double max_move = 0.005;       // [m] the most any point of a robot moves between two checks
  double cycle = 1e-3;           // [s] the control cycle (knots of planned motions)
  CollisionOptions collision;
  PathPlanningOptions planning;
};

/// What the guard did, for traces and summaries.
struct GuardTotals {
  long checked = 0;    // trajectories checked
  long planned = 0;    // PTP moves planned around an obstacle
  long detours = 0;    // lines replaced by a detour
  long refused = 0;    // trajectories refused (CollisionError, PathPlanningError)
  long waits = 0;      // motions that waited at their start for another robot to pass
  long stops = 0;      // running motions stopped because the world changed in their way
  double wall_s = 0.0; // time spent checking and planning
};

class MotionGuard {
 public:
  /// A guard with policy off: it checks nothing.
  MotionGuard();
  /// `obstacles`: the bodies planned paths keep options.collision.clearance from (with the
  /// other robots); see CollisionWorld::set_obstacles.
  MotionGuard(const World& world, std::vector<const Robot*> robots, std::vector<const Gripper*> grippers,
              MotionGuardOptions options = {}, std::vector<std::string> obstacles = {});
  ~MotionGuard();
  MotionGuard(const MotionGuard&) = delete;
  MotionGuard& operator=(const MotionGuard&) = delete;

  const MotionGuardOptions& options() const;
  /// Whether it checks anything (policy check or plan).
  bool checks() const { return options().policy != CollisionPolicy::off; }

  /// The error a command fails with if `trajectory` of `robot` collides, or none (policy off:
  /// none). `what` names the motion ("lin to box2/top"). Not counted as refused: the caller
  /// decides (count_refusal).
  /// With `assumed`, the check takes those pieces and robots as it says (assumed_state.hpp): a
  /// motion that comes later, checked now.
  std::optional<CollisionError> find_collision(const Robot& robot, const Trajectory& trajectory, std::string_view what,
                                               const AssumedState& assumed = {});

  /// Robots moving at once (holders of one piece), robots[r] along trajectories[r]:
  /// CollisionError (counted as refused) if they collide.
  void check(std::span<const Robot* const> robots, std::span<const Trajectory> trajectories, std::string_view what);

  struct Ptp {
    Trajectory trajectory;
    bool planned = false;  // planned around what blocked the direct move
  };
  /// The PTP move `direct` (from q0 to its goal) when it is free, else (policy plan) a
  /// collision-free path through waypoints, timed within `limits`; policy check:
  /// CollisionError; no path: PathPlanningError naming what blocks.
  Ptp ptp(const Robot& robot, Trajectory direct, std::span<const JointLimits> limits, std::string_view what);

  /// A collision-free waypoint path from q0 to q1, timed within `limits`; the first piece of a
  /// detour. PathPlanningError if there is none (not counted as refused: the caller may try
  /// another way, and counts its refusal); InvalidState with policy off.
  Trajectory path(const Robot& robot, const JointVector& q0, const JointVector& q1, std::span<const JointLimits> limits,
                  std::string_view what, const AssumedState& assumed = {});

  /// The index of the first of `candidates` where `robot` collides with nothing (read now);
  /// none: every one collides. Policy off: the first.
  std::optional<std::size_t> first_free(const Robot& robot, std::span<const JointVector> candidates,
                                        const AssumedState& assumed = {});

  /// free_configuration.hpp against the world read now. Policy off: the nearest solution, free
  /// or not. Its goal() is where a joint move to X_BG goes: the robot strategy's PTP and the
  /// pick's own check of its transfer take it from here, so they cannot disagree.
  FreeConfiguration free_configuration(const Robot& robot, const Pose& X_BG, const JointVector& seed, const Pose& X_FP,
                                       const AssumedState& assumed = {});

  /// What `robot` collides with at q (read now): every pair. Policy off: none.
  std::vector<CollisionPair> collisions_at(const Robot& robot, const JointVector& q, const AssumedState& assumed = {});

  /// Admission against the running motions, and watching them (motion_monitor.hpp).
  MotionMonitor& monitor() const { return *monitor_; }

  /// Counts a line replaced by a detour, or a refusal the caller decided on.
  void count_detour();
  void count_refusal();
  GuardTotals totals() const;

 private:
  std::shared_ptr<detail::GuardedWorld> shared_;
  std::unique_ptr<MotionMonitor> monitor_;
};

}  // namespace centric
