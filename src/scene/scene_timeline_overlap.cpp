#include "scene/scene_timeline_overlap.hpp"

#include "centric/error.hpp"

#include "centric/robot/robot.hpp"
#include "centric/world/world.hpp"
#include "internal/concat.hpp"
#include "scene/static_object.hpp"

#include <cstdio>
#include <set>

namespace centric::scene::detail {

namespace {

// The shapes an event's obstacle has: its own (add), or those of the obstacle it moves.
const FixtureDescription* shapes_of(const TimelineEvent& e, const SceneDescription& scene,
                                    const std::vector<Timeline::Event>& events) {
  if (e.kind == TimelineEvent::Kind::add_obstacle) return &e.obstacle;
  const FixtureDescription* found = nullptr;
  for (const FixtureDescription& f : scene.fixtures)
    if (f.name == e.name) found = &f;
  for (const Timeline::Event& other : events) {
    if (&other.description == &e) break;
    if (other.description.kind == TimelineEvent::Kind::add_obstacle && other.description.name == e.name)
      found = &other.description.obstacle;
  }
  return found;
}

}  // namespace

std::string inside_message(const TimelineEvent& e, const CollisionPair& pair, double t, double tolerance) {
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, " at %g s) would be %.1f mm deep inside ", e.at, -1e3 * pair.distance);
  char when[64];
  std::snprintf(when, sizeof when, " at %.3f s (touching is up to %.1f mm)", t, 1e3 * tolerance);
  return internal::cat("timeline obstacle '", e.name, "' (", to_string(e.kind), numbers, pair.b, when);
}

void check_timeline_placements(const std::vector<Timeline::Event>& events, const SceneDescription& scene,
                               World& world, std::vector<const Robot*> robots, std::vector<const Gripper*> grippers,
                               Problems& problems) {
  // What the timeline moves or takes away does not stand still; a robot's base does.
  std::set<std::string> touched, bases;
  for (const Timeline::Event& e : events) touched.insert(e.description.name);
  for (const Robot* r : robots) bases.insert(world.frames().name(r->link(0)));
  CollisionWorld collisions(world, robots);
  collisions.track_grippers(std::move(grippers));
  const double tolerance = CollisionOptions{}.contact_tolerance;
  for (const Timeline::Event& e : events) {
    const TimelineEvent& d = e.description;
    if (d.kind == TimelineEvent::Kind::remove_obstacle) continue;
    const FixtureDescription* shapes = shapes_of(d, scene, events);
    if (!shapes || world.find_object(d.name)) continue;  // a scene obstacle moved: checked when it is
    const Placement& at = d.kind == TimelineEvent::Kind::add_obstacle ? d.obstacle.pose : d.pose;
    FixtureDescription placed = *shapes;
    placed.name = d.name;
    try {
      world.add_object(static_object(placed), e.parent, at.pose);
    } catch (const Error& error) {
      // What the world refuses (a name it cannot hold) is said at the event; nothing was added.
      problems.add(d.where, internal::cat("timeline obstacle '", d.name, "': ", error.what()));
      continue;
    }
    collisions.update();
    const auto stands_still = [&](const std::string& body) {
      if (d.at == 0.0) return true;  // nothing has moved yet
      const PhysicalObject* o = world.find_object(body);
      return bases.count(body) || (o && o->kind() == ObjectKind::Fixture && !touched.count(body));
    };
    if (const auto pair = deepest_inside(collisions, d.name, stands_still))
      problems.add(d.where, inside_message(d, *pair, d.at, tolerance));
    world.remove_object(d.name);
  }
}

}  // namespace centric::scene::detail
