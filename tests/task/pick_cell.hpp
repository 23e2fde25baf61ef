// A cell for the pick tests: robots with their tools at a home pose (tool pointing down),
// workpieces resting on the floor, run by a SimControl, with a ServiceDirectory offering every
// robot + tool and a PickStrategy as the strategy of resting pieces.
#pragma once

#include "centric/command/cell.hpp"
#include "centric/control/sim_control.hpp"
#include "centric/robot/gripper.hpp"
#include "centric/robot/robot.hpp"
#include "centric/task/pick_strategy.hpp"
#include "centric/task/service_directory.hpp"
#include "centric/world/workpiece.hpp"

#include "command/stacking_cell.hpp"

#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace centric::test_support {

inline GripperSpec small_cup() {
  GripperSpec s = stacking_vacuum();
  s.name = "cup";
  s.X_BT = Pose::from_translation(0, 0, 0.08);
  s.mass = MassProperties::solid_box(0.4, {0.06, 0.06, 0.08});
  s.max_payload = 3.0;
  return s;
}

struct PickCell {
  World world;
  std::vector<std::unique_ptr<Robot>> robots;
  std::vector<std::unique_ptr<Gripper>> grippers;
  std::unique_ptr<SimControl> control;
  std::unique_ptr<Cell> cell;
  std::shared_ptr<ServiceDirectory> directory;

  /// A robot at X_WB at a home pose with the tool pointing down, the tool on its flange.
  Robot& add_manipulator(const std::string& name, const Pose& X_WB, GripperSpec tool) {
    auto& r = *robots.emplace_back(std::make_unique<Robot>(world, name, RobotModel::builtin(name), X_WB));
    JointVector q(6);
    q << 0.3, -1.9, 1.9, -1.57, -std::numbers::pi / 2, 0.0;
    r.set_joint_positions(q);
    grippers.push_back(std::make_unique<Gripper>(world, std::move(tool), r.flange()));
    return r;
  }
  const PhysicalObject& add_box(const std::string& name, const Eigen::Vector3d& size, double mass, double x, double y,
                                double yaw = 0.0) {
    return world.add_object(Workpiece::box(name, size, mass), Pose::from_xyz_rpy(x, y, size.z() / 2, 0, 0, yaw));
  }
  /// After the robots and boxes: the control, the cell, the directory and the pick strategy.
  void start(PickOptions options = {}) {
    control = std::make_unique<SimControl>(world);
    cell = std::make_unique<Cell>(world, *control);
    directory = std::make_shared<ServiceDirectory>(world, *control);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      control->add(*robots[i]);
      control->add(*grippers[i]);
      cell->add(*robots[i]);
      cell->add(*grippers[i]);
      directory->add(*robots[i], *grippers[i]);
    }
    cell->set_resting_strategy(std::make_shared<PickStrategy>(directory, options));
  }
  ~PickCell() {
    cell.reset();
    directory.reset();
    control.reset();
  }
};

/// The UR10e with the vacuum gripper of the stacking cell at the origin; box1 (0.3 x 0.3 x
/// 0.2 m, `box1_kg`) and box2 (0.4 x 0.3 x 0.3 m, 4 kg) on the floor in front of it.
struct OneRobotPickCell : PickCell {
  Robot* ur10e;
  Gripper* gripper;
  const PhysicalObject* box1;
  const PhysicalObject* box2;
  explicit OneRobotPickCell(double box1_kg = 2.5, double box2_x = 0.7) {
    ur10e = &add_manipulator("ur10e", Pose::identity(), stacking_vacuum());
    gripper = grippers.back().get();
    box1 = &add_box("box1", {0.3, 0.3, 0.2}, box1_kg, 0.6, 0.35);
    box2 = &add_box("box2", {0.4, 0.3, 0.3}, 4.0, box2_x, -0.35, 0.4);
  }
};

}  // namespace centric::test_support
