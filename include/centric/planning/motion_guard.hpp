// MotionGuard: no trajectory reaches RobotControl without a collision check. The cell's robot
// strategy hands it every trajectory it made; the guard reads the world again (who holds what,
// where the other robots and the obstacles are now), checks the trajectory densely (no point of
// the robot moves more than max_move between two checks) and, where the policy allows, plans a
// joint-space path around what blocks a PTP move (plan_joint_path, then plan_waypoint_motion).
//
// While motions run it keeps an eye on them (watch): a trajectory about to start is checked in
// time against the other robots' running ones (the robot waits at its start until they have
// passed, admit), and when the world changes while they run (an obstacle appears or moves,
// world_changed) every running motion is checked again from the next cycle on; one whose path
// is now blocked is stopped within limits (RobotControl::stop) and reports why (take_block), so
// that its command can plan again from where it stopped. Planning itself treats the other
// robots as obstacles where they are when the trajectory is planned.
//
// Thread-safe: commands of robots working in parallel are checked one after the other (one
// CollisionWorld, read again for every check).
#pragma once

#include "centric/control/robot_control.hpp"
#include "centric/error.hpp"
#include "centric/motion/trajectory.hpp"
#include "centric/planning/collision_policy.hpp"
#include "centric/planning/collision_world.hpp"
#include "centric/planning/joint_path_planner.hpp"

#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace centric {

class Gripper;
class Robot;
class World;

struct MotionGuardOptions {
  CollisionPolicy policy = CollisionPolicy::plan;
  bool line_detours = false;     // a blocked LIN may become a planned path to its last stretch
  double detour_approach = 0.1;  // [m] that last stretch, driven straight
  double max_move = 0.005;       // [m] the most any point of a robot moves between two checks
  double cycle = 1e-3;           // [s] the control cycle (knots of planned motions)
  CollisionOptions collision;
  PathPlanningOptions planning;
};

/// A trajectory that would collide: the robot, what it was doing, the two bodies and when.
class CollisionError : public Error {
 public:
  CollisionError(const std::string& message, std::string robot, CollisionPair pair, double time)
      : Error(message), robot_(std::move(robot)), pair_(std::move(pair)), time_(time) {}
  const std::string& robot() const { return robot_; }
  const CollisionPair& pair() const { return pair_; }
  double time() const { return time_; }  // [s] into the trajectory

 private:
  std::string robot_;
  CollisionPair pair_;
  double time_;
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

/// Why the guard stopped a running motion (world_changed).
struct MotionBlock {
  CollisionPair pair;        // what would have collided
  double control_time = 0;   // [s] when the path was found blocked
  double time = 0;           // [s] into the motion where it would have collided
  bool unavoidable = false;  // the stop itself could not keep clear of it
};

class MotionGuard {
 public:
  /// `obstacles`: the bodies planned paths keep options.collision.clearance from (with the
  /// other robots); see CollisionWorld::set_obstacles.
  MotionGuard(const World& world, std::vector<const Robot*> robots, std::vector<const Gripper*> grippers,
              MotionGuardOptions options = {}, std::vector<std::string> obstacles = {});
  ~MotionGuard();
  MotionGuard(const MotionGuard&) = delete;
  MotionGuard& operator=(const MotionGuard&) = delete;

  const MotionGuardOptions& options() const { return options_; }

  /// CollisionError if `trajectory` of `robot` collides (policy off: never). `what` names the
  /// motion in the message ("lin to box2/top").
  void check(const Robot& robot, const Trajectory& trajectory, std::string_view what);

  /// The same for robots moving at once (holders of one piece): robots[r] along trajectories[r].
  /// The message names `what` and the first robot.
  void check(std::span<const Robot* const> robots, std::span<const Trajectory> trajectories, std::string_view what);

  /// The PTP move `direct` (from q0 to its goal) when it is free, else (policy plan) a
  /// collision-free path through waypoints, timed within `limits`; policy check:
  /// CollisionError; no path: PathPlanningError naming what blocks. `planned` tells which.
  Trajectory ptp(const Robot& robot, Trajectory direct, std::span<const JointLimits> limits, std::string_view what,
                 bool* planned = nullptr);

  /// A collision-free waypoint path from q0 to q1 (policy plan), timed within `limits`; the
  /// first piece of a detour. PathPlanningError if there is none (not counted as refused: the
  /// caller may try another way, and counts its refusal).
  Trajectory path(const Robot& robot, const JointVector& q0, const JointVector& q1, std::span<const JointLimits> limits,
                  std::string_view what);

  /// The error check() would throw, without throwing it or counting a refusal (none: free;
  /// policy off: always none).
  std::optional<CollisionError> find_collision(const Robot& robot, const Trajectory& trajectory, std::string_view what);

  /// The index of the first of `candidates` where `robot` collides with nothing (read now), or
  /// -1 if every one collides. Policy off: 0.
  int first_free(const Robot& robot, std::span<const JointVector> candidates);

  /// Of the joint configurations that put the point X_FP (on the flange) at X_BG (in the base),
  /// the nearest to `seed` where `robot` collides with nothing (read now): every closed-form
  /// solution where the arm has them, else the numeric solution from the seed. None free (or
  /// none at all): nullopt, and *blocking (if given) what the nearest one collides with. Policy
  /// off: the nearest solution, free or not.
  std::optional<JointVector> free_configuration(const Robot& robot, const Pose& X_BG, const JointVector& seed,
                                                const Pose& X_FP, std::vector<CollisionPair>* blocking = nullptr);

  /// What `robot` collides with at q (read now): every pair.
  std::vector<CollisionPair> collisions_at(const Robot& robot, const JointVector& q);

  // --- motions while they run ----------------------------------------------------------------

  /// `trajectories` of `robots`, about to start at `control`'s next cycle, checked in time
  /// against the watched motions of the other robots that still run: returned as they are if
  /// they keep clear, else delayed (at rest at their start) by the shortest wait, in steps of
  /// 0.1 s, after which they do (*waited: the wait [s]). CollisionError if no wait helps (a
  /// robot comes to rest in the way). Policy off, or nothing else running: unchanged.
  std::vector<Trajectory> admit(std::span<const Robot* const> robots, std::vector<Trajectory> trajectories,
                                std::string_view what, const RobotControl& control, double* waited = nullptr);
  Trajectory admit(const Robot& robot, Trajectory trajectory, std::string_view what, const RobotControl& control,
                   double* waited = nullptr);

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
  int world_changed(std::span<const std::string> new_obstacles = {});

  /// Why the guard stopped the watched motion `id`, told once (none: it did not).
  std::optional<MotionBlock> take_block(WatchId id);

  /// Counts a line replaced by a detour, or a refusal the caller decided on.
  void count_detour();
  void count_refusal();
  GuardTotals totals() const;

  struct Watched;  // defined in the library's sources
  struct Tails;

 private:
  Trajectory plan_around(const Robot& robot, const JointVector& q0, const JointVector& q1,
                         std::span<const JointLimits> limits, std::string_view what);
  std::optional<CollisionWorld::TrajectoryCollision> hit_locked(const Robot& robot, const Trajectory& trajectory);
  Tails tails_locked(double next_cycle, const Watched* except, std::span<const Robot* const> busy) const;
  void prune_locked();

  MotionGuardOptions options_;
  mutable std::mutex mutex_;
  std::unique_ptr<CollisionWorld> world_;
  GuardTotals totals_;
  unsigned searches_ = 0;
  std::vector<std::string> obstacles_;
  std::vector<std::unique_ptr<Watched>> watched_;
  std::vector<std::pair<WatchId, MotionBlock>> blocks_;
  WatchId next_watch_ = 1;
};

}  // namespace centric
