// plan_joint_path: a collision-free path in joint space for one robot, everything else where the
// CollisionWorld last read it (held pieces move with the robot). OMPL's RRTConnect searches the
// joint box of the model's position limits; every edge is checked densely enough that no point
// of the robot's bodies moves more than max_move between two checks (CollisionWorld::
// motion_radii; by conservative advancement, a stretch the distance bounds at its ends cover needs
// no check at all), then the path is shortcut and its waypoints are kept as they are (straight
// segments in joint space: the motion layer times them, see waypoint_motion.hpp).
//
// With a clearance (CollisionOptions::clearance), every configuration checked keeps it from
// obstacles and other robots, when start and goal do.
//
// The straight segment from start to goal is tried first: a free one is the path, and most
// motions in an open cell need no search at all.
#pragma once

#include "centric/error.hpp"
#include "centric/planning/collision_world.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace centric {

struct PathPlanningOptions {
  /// The search ends after max_checks configuration checks or time_limit of wall time,
  /// whichever comes first. The budget of checks is what makes a plan repeatable: the same
  /// problem is solved, or not, on a fast machine and under a sanitizer alike (the time limit is
  /// a cap for slow checks). max_checks 0: no budget of checks.
  double time_limit = 10.0;  // [s] of wall time for the search
  long max_checks = 60000;
  double max_move = 0.005;  // [m] the most any point of the robot moves between two checks
  double range = 3.0;       // [rad] the longest edge the search adds in one step
  unsigned seed = 1;        // the sampler's seed (OMPL's other draws follow one sequence per
                            // process: a program that plans the same problems in the same order
                            // gets the same paths every run)
  // Edges checked by conservative advancement (CollisionWorld::free_span: a stretch that the
  // spans at its ends cover needs no check; a piece of at most max_move none either); false: a
  // check at every max_move.
  bool conservative_advancement = true;
  // Asked while searching (from the searching thread): true ends the search at once, refused
  // as `stopped` (the task it plans for was cancelled). None: the search runs its course.
  std::function<bool()> stop;
};

struct JointPath {
  std::vector<JointVector> waypoints;  // start first, goal last
  bool searched = false;               // false: the straight segment was free
  bool kept_clearance = false;         // every check kept CollisionWorld::clearance() (start and
                                       // goal keep it; else the path is only free)
  double planning_s = 0.0;             // wall time [s]
  long checks = 0;                     // configurations checked
};

/// Why no path was planned. `blocking` names the pair that collides: at the start, at the goal,
/// or (no path found in the time) the first one on the straight segment.
class PathPlanningError : public Error {
 public:
  enum class Reason { start_in_collision, goal_in_collision, outside_limits, no_path, stopped };
  PathPlanningError(const std::string& message, Reason reason, std::optional<CollisionPair> blocking)
      : Error(message), reason_(reason), blocking_(std::move(blocking)) {}
  Reason reason() const { return reason_; }
  const std::optional<CollisionPair>& blocking() const { return blocking_; }

 private:
  Reason reason_;
  std::optional<CollisionPair> blocking_;
};

/// PathPlanningError as above; InvalidArgument for sizes that are not the robot's or options
/// that are not > 0.
JointPath plan_joint_path(const CollisionWorld& world, const Robot& robot, const JointVector& start,
                          const JointVector& goal, const PathPlanningOptions& options = {});

/// Whether the straight segment from a to b is free, checked at max_move; counts the checks.
bool segment_is_free(const CollisionWorld& world, const Robot& robot, const std::vector<double>& radii,
                     const JointVector& a, const JointVector& b, double max_move, long* checks = nullptr);

}  // namespace centric
