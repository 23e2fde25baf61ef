#include "robot_in_the_way.hpp"

#include <string_view>

namespace centric {
namespace {

// The robot a body belongs to or hangs from: its own object, or an ancestor of the object.
const Robot* owning_robot(const Cell& cell, std::string_view body) {
  const World& world = cell.world();
  const PhysicalObject* object = world.find_object(body.substr(0, body.find('/')));
  for (; object != nullptr; object = world.parent_object(*object))
    if (const Robot* robot = cell.robot(*object)) return robot;
  return nullptr;
}

bool at_work(const Cell& cell, const Robot& robot) {
  if (cell.control().state(robot).moving) return true;
  for (const Gripper* g : cell.grippers())
    if (g->holding() && owning_robot(cell, g->object().name()) == &robot) return true;
  return false;
}

}  // namespace

const Robot* robot_at_work_in_the_way(const Cell& cell, const Robot& self, const CollisionPair& pair) {
  for (const std::string* body : {&pair.a, &pair.b}) {
    const Robot* other = owning_robot(cell, *body);
    if (other != nullptr && other != &self && at_work(cell, *other)) return other;
  }
  return nullptr;
}

}  // namespace centric
