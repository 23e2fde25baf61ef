#include "centric/planning/trajectory_check.hpp"

#include "centric/robot/robot.hpp"

#include <cstdio>
#include <string>

namespace centric {

std::optional<CollisionError> find_collision(const CollisionWorld& world, const Robot& robot,
                                             const Trajectory& trajectory, std::string_view what,
                                             const TrajectoryCheckOptions& options) {
  const auto hit = world.first_collision_within(robot, trajectory, options.max_move, options.cycle);
  if (!hit) return std::nullopt;
  char buf[96];
  std::snprintf(buf, sizeof buf, " would collide %.3f s into its %.3f s: ", hit->time, trajectory.duration());
  return CollisionError(robot.name() + ": " + std::string(what) + buf + hit->pair.describe(), robot.name(), hit->pair,
                        hit->time);
}

std::optional<CollisionError> find_collision(const CollisionWorld& world, std::span<const Robot* const> robots,
                                             std::span<const Trajectory> trajectories, std::string_view what,
                                             const TrajectoryCheckOptions& options) {
  if (robots.empty()) return std::nullopt;
  const auto hit = world.first_collision_within(robots, trajectories, options.max_move, options.cycle);
  if (!hit) return std::nullopt;
  char buf[64];
  std::snprintf(buf, sizeof buf, " would collide %.3f s into it: ", hit->time);
  return CollisionError(robot_names(robots) + ": " + std::string(what) + buf + hit->pair.describe(), robots[0]->name(),
                        hit->pair, hit->time);
}

std::string robot_names(std::span<const Robot* const> robots) {
  std::string names;
  for (const Robot* r : robots) names += (names.empty() ? "" : " and ") + r->name();
  return names;
}

}  // namespace centric
