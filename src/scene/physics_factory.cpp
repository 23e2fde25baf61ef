#include "centric/scene/physics_factory.hpp"

namespace centric::scene {

ControlFactory physics_factory(PhysicsControl*& made) {
  return [&made](SceneCell& cell) -> std::unique_ptr<RobotControl> {
    std::vector<const Robot*> robots;
    for (const auto& r : cell.robots()) robots.push_back(r.get());
    std::vector<Gripper*> grippers;
    for (const auto& g : cell.grippers()) grippers.push_back(g.get());
    PhysicsOptions options;
    options.tracking_error_limit = cell.description().control.following_error_limit;
    auto control =
        std::make_unique<PhysicsControl>(cell.world(), cell.control(), std::move(robots), std::move(grippers), options);
    made = control.get();
    return control;
  };
}

}  // namespace centric::scene
