// A UR10e at the origin with a vacuum cup on its flange holding a box by its top, the tool
// pointing down: the arm of the planning tests and of the collision and planning benches.
#pragma once

#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include <memory>
#include <string>

namespace centric::test_support {

struct UrHoldingBox {
  World world;
  Robot robot{world, "ur10e", RobotModel::builtin("ur10e"), Pose::identity()};
  std::unique_ptr<Gripper> cup;
  const PhysicalObject* box = nullptr;

  UrHoldingBox(const std::string& box_name, const Eigen::Vector3d& box_size, double box_mass) {
    GripperSpec s;
    s.name = "cup";
    s.X_BT = Pose::from_translation(0, 0, 0.12);
    s.mass = MassProperties::solid_box(0.8, {0.1, 0.1, 0.12});
    s.max_payload = 10;
    s.geometry = {Geometry{Box{{0.1, 0.1, 0.12}}, Pose::from_translation(0, 0, 0.06)}};
    cup = std::make_unique<Gripper>(world, s, robot.flange());
    JointVector q(6);
    q << 0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0;
    robot.set_joint_positions(q);
    box = &world.add_object(Workpiece::box(box_name, box_size, box_mass), Pose::identity());
    world.place(*box, cup->tcp(), world.frames().lookup(box->frame("grip_top"), box->base()));
    cup->grip(*box, "grip_top");
  }
};

}  // namespace centric::test_support
