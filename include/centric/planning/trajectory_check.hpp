// Trajectory checks: is this trajectory of a robot (or of robots moving at once) free of
// collisions, against a CollisionWorld as it was last read (CollisionWorld::update)? Checked
// densely: no point of a robot moves more than max_move between two checks. Functions of their
// arguments; the cell's MotionGuard (command/) decides when they run and what a hit means.
#pragma once

#include "centric/motion/trajectory.hpp"
#include "centric/planning/collision_error.hpp"
#include "centric/planning/collision_world.hpp"

#include <optional>
#include <span>
#include <string_view>

namespace centric {

class Robot;

struct TrajectoryCheckOptions {
  double max_move = 0.005;  // [m] the most any point of a robot moves between two checks
  double cycle = 1e-3;      // [s] the control cycle (the finest step a check needs)
};

/// The collision `robot` would meet along `trajectory`, as the error a command fails with (its
/// message names the robot, `what` ("lin to box2/top"), the time and the two bodies), or none.
std::optional<CollisionError> find_collision(const CollisionWorld& world, const Robot& robot,
                                             const Trajectory& trajectory, std::string_view what,
                                             const TrajectoryCheckOptions& options);

/// The same for robots moving at once (the holders of one piece): robots[r] along
/// trajectories[r]; the message names all of them, the error the first.
std::optional<CollisionError> find_collision(const CollisionWorld& world, std::span<const Robot* const> robots,
                                             std::span<const Trajectory> trajectories, std::string_view what,
                                             const TrajectoryCheckOptions& options);

/// "ur10 and kr210": the robots' names, joined.
std::string robot_names(std::span<const Robot* const> robots);

}  // namespace centric
