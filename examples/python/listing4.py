"""The paper's Listing 4 in Python: a UR10e with a vacuum gripper already holds box1; box2
stands on the floor. The task is one line that names no robot:

    box1.frame("bottom").move(lin(box2.frame("top")))

The same cell as examples/01_stack_two_boxes.cpp; exits 0 when box1/bottom is on box2/top
within 1e-6 m and 1e-6 rad.
"""

import math
import sys

from centric import (Cell, Gripper, GripperKind, GripperSpec, MassProperties, Pose, Robot, RobotModel,
                     SimControl, World, Workpiece, angular_distance, lin)


def vacuum_gripper():
    return GripperSpec(name="gripper", kind=GripperKind.Vacuum, X_BT=Pose.from_translation(0, 0, 0.12),
                       mass=MassProperties.solid_box(0.8, [0.1, 0.1, 0.12]), grip_force=300.0, max_payload=8.0)


def paper_cell():
    """World, robot, gripper holding box1, box2 on the floor, control and cell."""
    world = World()
    ur10e = Robot(world, "ur10e", RobotModel.builtin("ur10e"), Pose.identity())
    ur10e.joint_positions = [0.3, -1.9, 1.9, -1.57, -math.pi / 2, 0.0]  # tool pointing down
    gripper = Gripper(world, vacuum_gripper(), ur10e.flange)
    box1 = world.add_object(Workpiece.box("box1", [0.3, 0.3, 0.2], 2.5), Pose.identity())
    world.place(box1, gripper.tcp, world.lookup(box1.frame("grip_top"), box1.base))
    gripper.grip(box1, "grip_top")
    world.add_object(Workpiece.box("box2", [0.4, 0.3, 0.3], 4.0), Pose.from_xyz_rpy(0.7, -0.35, 0.15, 0, 0, 0.4))
    control = SimControl(world)
    control.add(ur10e)
    control.add(gripper)
    cell = Cell(world, control)
    cell.add(ur10e)
    cell.add(gripper)
    return cell


def main():
    cell = paper_cell()
    box1 = cell.object("box1")
    box2 = cell.object("box2")

    # --- the task ---------------------------------------------------------------------------
    cmd = box1.frame("bottom").move(lin(box2.frame("top")))
    # ------------------------------------------------------------------------------------------

    print(f"command: {cmd.text} -> {cmd.status.name}")
    print("chain of delegation:\n" + cmd.trace_text, end="")
    print(f"motion ended at t = {cell.control.now:.3f} s of simulated time")
    world = cell.world
    error = world.lookup("box2/top", "box1/bottom")
    position, orientation = math.hypot(*error.translation), angular_distance(error, Pose.identity())
    print(f"box1/bottom to box2/top: position error {position:.3g} m, orientation error {orientation:.3g} rad")
    return 0 if position <= 1e-6 and orientation <= 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main())
