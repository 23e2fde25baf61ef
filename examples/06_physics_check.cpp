// The paper's stacking line again, this time with physics behind the control: PhysicsControl
// keeps SimControl as the controller and steps a MuJoCo model of the cell under it (the UR10e's
// joints driven by a torque servo, box1 and box2 free bodies with their masses, the vacuum
// holding box1 by a weld, gravity). The program is the same two lines; afterwards physics says
// whether box1 really rests on box2 where the kinematic model put it, and for how long.
#include "centric/command/cell.hpp"
#include "centric/command/device_commands.hpp"
#include "centric/command/macro_commands.hpp"
#include "centric/command/motion_command.hpp"
#include "centric/control/physics_control.hpp"
#include "centric/control/sim_control.hpp"
#include "paper_cell.hpp"

#include <cstdio>
#include <exception>
#include <iostream>

using namespace centric;

int main() try {
  World world;
  Robot ur10e(world, "ur10e", RobotModel::builtin("ur10e"), Pose::identity());
  ur10e.set_joint_positions(paper::tool_down());
  Gripper gripper(world, paper::vacuum_gripper(), ur10e.flange());
  auto& box1_object = world.add_object(Workpiece::box("box1", {0.3, 0.3, 0.2}, 2.5), Pose::identity());
  world.place(box1_object, gripper.tcp(), world.frames().lookup(box1_object.frame("grip_top"), box1_object.base()));
  gripper.grip(box1_object, "grip_top");
  const auto& box2_object =
      world.add_object(Workpiece::box("box2", {0.4, 0.3, 0.3}, 4.0), Pose::from_xyz_rpy(0.7, -0.35, 0.15, 0, 0, 0.4));

  SimControl controller(world);
  controller.add(ur10e);
  controller.add(gripper);
  PhysicsControl physics(world, controller, {&ur10e}, {&gripper});  // the commands run on this
  Cell cell(world, physics);
  cell.add(ur10e);
  cell.add(gripper);

  auto box1 = cell.object("box1");
  auto box2 = cell.object("box2");
  // --- the task -------------------------------------------------------------------------
  auto task = Sequence::make({MotionCommand::make(box1.frame("bottom"), lin(box2.frame("top"))),
                              ReleaseCommand::make(box1, box2_object.base())});
  // ----------------------------------------------------------------------------------------
  task->execute();
  task->wait();
  std::cout << "task: " << to_string(task->status()) << (task->reason().empty() ? "" : ": " + task->reason()) << "\n";

  physics.wait(2.0).wait();  // two seconds more, the robot at rest: does the stack stand?
  const PhysicsReport r = physics.report();
  std::printf("physics: %.2f s simulated in %.3f s of stepping; drives tracked within %.2g rad (worst: %s), "
              "at most %.0f %% of a drive's torque\n",
              r.simulated_time, r.wall_time, r.max_tracking_error, r.worst_axis.c_str(), 100 * r.max_torque_ratio);
  bool ok = task->status() == CommandStatus::succeeded && r.failures.empty();
  for (const PhysicsObjectReport& o : r.objects) {
    std::printf("  %s lies %.2g m and %.2g deg from where the program put it (slipped %.2g m while held)\n", o.name.c_str(),
                o.position_error, o.orientation_error * 57.29577951308232, o.max_slip);
    ok = ok && o.position_error <= 5e-3;
  }
  for (const std::string& f : r.failures) std::cout << "  physics failed: " << f << "\n";
  return ok ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "06_physics_check: " << e.what() << '\n';
  return 1;
}
