"""Robots from built-in models and URDF files, grippers, and the commands built for later."""

import math
import os

import numpy as np
import pytest

import centric
from centric import (CommandStatus, GripCommand, Pose, ReleaseCommand, Robot, RobotModel, Sequence, WaitCommand,
                     World)
from conftest import SOURCE_DIR, TOOL_DOWN

DEMO_URDF = os.path.join(SOURCE_DIR, "models", "demo_arm_description", "urdf", "demo_arm.urdf")


def test_builtin_models_and_joint_values():
    assert {"ur10e", "ur5e", "panda"} <= set(RobotModel.builtin_names())
    world = World()
    robot = Robot(world, "ur10e", RobotModel.builtin("ur10e"))
    assert robot.dof == 6 and robot.model.payload == 12.5
    robot.joint_positions = TOOL_DOWN
    np.testing.assert_array_equal(robot.joint_positions, TOOL_DOWN)
    np.testing.assert_allclose(robot.flange_pose().matrix(), world.world_pose("ur10e/flange").matrix(), rtol=0,
                               atol=1e-15)
    with pytest.raises(centric.InvalidArgument):
        robot.joint_positions = [10.0, 0, 0, 0, 0, 0]  # beyond the shoulder's range


def test_a_urdf_robot_with_its_tip_link():
    model = RobotModel.from_urdf(DEMO_URDF, tip_link="tool0")
    assert model.dof == 6
    robot = Robot(World(), "arm", model, Pose.from_translation(1, 0, 0))
    assert robot.flange_pose().translation[0] != 0.0
    with pytest.raises(centric.ModelError) as raised:
        RobotModel.from_urdf(DEMO_URDF)
    assert "name the link at the end of the arm with tip_link" in str(raised.value)


def test_release_wait_and_grip_again_as_a_sequence(paper):
    box1 = paper.cell.object("box1")
    seq = Sequence([ReleaseCommand(box1), WaitCommand(paper.cell, 0.5), GripCommand(box1)])
    seq.execute()
    assert seq.wait() == CommandStatus.succeeded
    assert paper.gripper.holding and paper.gripper.held_site == "grip_top"
    # Vacuum: 0.2 s to let go, 0.5 s of waiting, 0.2 s to hold again, each step starting at the
    # next 1 ms control cycle: deterministic on simulated time.
    assert paper.control.now == pytest.approx(0.903, abs=1e-9)
