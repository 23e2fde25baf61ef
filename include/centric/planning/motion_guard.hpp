// MotionGuard: no trajectory reaches RobotControl without a collision check. The cell's robot
// strategy hands it every trajectory it made; the guard reads the world again (who holds what,
// where the other robots and the obstacles are now), checks the trajectory densely (no point of
// the robot moves more than max_move between two checks) and, where the policy allows, plans a
// joint-space path around what blocks a PTP move (plan_joint_path, then plan_waypoint_motion).
//
// What it does not know yet: where the other robots will be. They are obstacles at the poses
// they have when the trajectory is checked (a robot moving in parallel is checked against where
// it is now, not where it goes).
//
// Thread-safe: commands of robots working in parallel are checked one after the other (one
// CollisionWorld, read again for every check).
#pragma once

#include "centric/error.hpp"
#include "centric/motion/trajectory.hpp"
#include "centric/planning/collision_policy.hpp"
#include "centric/planning/collision_world.hpp"
#include "centric/planning/joint_path_planner.hpp"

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
  double wall_s = 0.0; // time spent checking and planning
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

  /// What `robot` collides with at q (read now): every pair.
  std::vector<CollisionPair> collisions_at(const Robot& robot, const JointVector& q);

  /// Counts a line replaced by a detour, or a refusal the caller decided on.
  void count_detour();
  void count_refusal();
  GuardTotals totals() const;

 private:
  Trajectory plan_around(const Robot& robot, const JointVector& q0, const JointVector& q1,
                         std::span<const JointLimits> limits, std::string_view what);
  std::optional<CollisionWorld::TrajectoryCollision> hit_locked(const Robot& robot, const Trajectory& trajectory);

  MotionGuardOptions options_;
  mutable std::mutex mutex_;
  std::unique_ptr<CollisionWorld> world_;
  GuardTotals totals_;
  unsigned searches_ = 0;
};

}  // namespace centric
