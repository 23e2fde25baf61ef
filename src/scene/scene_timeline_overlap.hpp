// Where a timeline obstacle appears must be free: an obstacle put down (or moved) inside a
// robot, a tool, a piece or a fixture makes a cell that cannot exist. Refused when the cell is
// built against what stands still where it appears (fixtures and scene obstacles the timeline
// leaves alone, the robots' bases; at 0 s, when nothing has moved yet, everything), and when it
// is applied against the robots, tools and pieces, wherever they are then. Touching is not
// inside: the collision world's contact tolerance.
#pragma once

#include "centric/planning/collision_world.hpp"
#include "scene/scene_timeline.hpp"

#include <optional>
#include <string>
#include <vector>

namespace centric::scene::detail {

/// The deepest pair of `obstacle` (a body of `collisions`, read by update()) with a body
/// `counts` accepts (by name), if any penetrates beyond the tolerance.
template <class Counts>
std::optional<CollisionPair> deepest_inside(const CollisionWorld& collisions, const std::string& obstacle, Counts counts) {
  std::optional<CollisionPair> deepest;
  for (CollisionPair& p : collisions.collisions_with(obstacle)) {
    if (p.a != obstacle) std::swap(p.a, p.b);
    if (counts(p.b) && (!deepest || p.distance < deepest->distance)) deepest = std::move(p);
  }
  return deepest;
}

/// "timeline obstacle 'wall' (add_obstacle at 0.3 s) would be 12.0 mm deep inside ur10e/link3
/// at 0.300 s (touching is up to 0.1 mm)": `pair` with the obstacle first, t the control time.
std::string inside_message(const TimelineEvent& e, const CollisionPair& pair, double t, double tolerance);

/// When the cell is built (robots at their start, the timeline's obstacles not yet there): a
/// problem at each add or move event whose obstacle would be inside what stands still there.
/// The world is left as it was.
void check_timeline_placements(const std::vector<Timeline::Event>& events, const SceneDescription& scene,
                               World& world, std::vector<const Robot*> robots, std::vector<const Gripper*> grippers,
                               Problems& problems);

}  // namespace centric::scene::detail
