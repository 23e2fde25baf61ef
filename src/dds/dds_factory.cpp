#include "centric/dds/dds_factory.hpp"

namespace centric::dds {

scene::ControlFactory dds_factory(DdsControlOptions options) {
  return [options](scene::SceneCell& cell) -> std::unique_ptr<RobotControl> {
    std::vector<const Robot*> robots;
    DdsControlOptions o = options;
    for (const auto& r : cell.robots()) {
      robots.push_back(r.get());
      if (!cell.joint_names(*r).empty()) o.joint_names[r->name()] = cell.joint_names(*r);
    }
    std::vector<Gripper*> grippers;
    for (const auto& g : cell.grippers()) grippers.push_back(g.get());
    return std::make_unique<DdsControl>(cell.world(), cell.control(), std::move(robots), std::move(grippers), o);
  };
}

}  // namespace centric::dds
