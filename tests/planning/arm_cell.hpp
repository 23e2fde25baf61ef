// Test cells of the planning tests: a fixture block, and a UR10e holding a box in its cup with a
// wall behind it.
#pragma once

#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/world/workpiece.hpp"
#include "centric/world/world.hpp"

#include <memory>
#include <string>

namespace centric {

inline ObjectDescription block(const std::string& name, const Eigen::Vector3d& size) {
  ObjectDescription d;
  d.name = name;
  d.kind = ObjectKind::Fixture;
  d.geometry = {Geometry{Box{size}, Pose::identity()}};
  return d;
}

// A UR10e (its tool towards -x at the start), a cup on its flange holding a box, and a wall
// 0.6 m behind it.
struct ArmCell {
  World world;
  Robot robot{world, "ur10e", RobotModel::builtin("ur10e"), Pose::identity()};
  std::unique_ptr<Gripper> cup;
  const PhysicalObject* box = nullptr;
  const PhysicalObject* wall = nullptr;
  ArmCell() {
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
    box = &world.add_object(Workpiece::box("box", {0.2, 0.2, 0.2}, 2.0), Pose::identity());
    world.place(*box, cup->tcp(), world.frames().lookup(box->frame("grip_top"), box->base()));
    cup->grip(*box, "grip_top");
    wall = &world.add_object(block("wall", {0.05, 2.0, 2.0}), Pose::from_translation(0.6, 0, 1.0));
  }
};

}  // namespace centric
