// The arm of the collision and planning benches: a UR10e at the origin with a vacuum cup on its
// flange holding a 0.3 x 0.2 x 0.2 m box ("held"), tool pointing down at the start.
#pragma once

#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include <memory>

namespace centric::bench {

struct ArmWithBox {
  World world;
  Robot robot{world, "ur10e", RobotModel::builtin("ur10e"), Pose::identity()};
  std::unique_ptr<Gripper> cup;

  ArmWithBox() {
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
    const PhysicalObject& box = world.add_object(Workpiece::box("held", {0.3, 0.2, 0.2}, 3.0), Pose::identity());
    world.place(box, cup->tcp(), world.frames().lookup(box.frame("grip_top"), box.base()));
    cup->grip(box, "grip_top");
  }
};

}  // namespace centric::bench
