"""Shared set-up of the Python tests: the paper's cell (examples/python/listing4.py builds it
the same way) and where the repository is."""

import math
import os
from types import SimpleNamespace

import pytest

import centric
from centric import (Cell, Gripper, GripperKind, GripperSpec, MassProperties, PhysicsControl, Pose, Robot, RobotModel,
                     SimControl, SimControlOptions, World, Workpiece)

SOURCE_DIR = os.environ.get("CENTRIC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL_DOWN = [0.3, -1.9, 1.9, -1.57, -math.pi / 2, 0.0]


def make_paper_cell(pacing=centric.Pacing.as_fast_as_possible, physics=False):
    """A UR10e whose vacuum gripper holds box1 at its top, box2 on the floor (paper, Fig. 1);
    with physics, the cell's control is a PhysicsControl around the SimControl (`sim`)."""
    world = World()
    ur10e = Robot(world, "ur10e", RobotModel.builtin("ur10e"), Pose.identity())
    ur10e.joint_positions = TOOL_DOWN
    spec = GripperSpec(name="gripper", kind=GripperKind.Vacuum, X_BT=Pose.from_translation(0, 0, 0.12),
                       mass=MassProperties.solid_box(0.8, [0.1, 0.1, 0.12]), grip_force=300.0, max_payload=8.0)
    gripper = Gripper(world, spec, ur10e.flange)
    box1 = world.add_object(Workpiece.box("box1", [0.3, 0.3, 0.2], 2.5), Pose.identity())
    world.place(box1, gripper.tcp, world.lookup(box1.frame("grip_top"), box1.base))
    gripper.grip(box1, "grip_top")
    box2 = world.add_object(Workpiece.box("box2", [0.4, 0.3, 0.3], 4.0), Pose.from_xyz_rpy(0.7, -0.35, 0.15, 0, 0, 0.4))
    sim = SimControl(world, SimControlOptions(pacing=pacing))
    sim.add(ur10e)
    sim.add(gripper)
    control = PhysicsControl(world, sim, [ur10e], [gripper]) if physics else sim
    cell = Cell(world, control)
    cell.add(ur10e)
    cell.add(gripper)
    return SimpleNamespace(world=world, ur10e=ur10e, gripper=gripper, box1=box1, box2=box2, sim=sim, control=control,
                           cell=cell)


@pytest.fixture
def paper():
    return make_paper_cell()


def bottom_in_top(world):
    """X_box2/top,box1/bottom: identity when box1 stands on box2."""
    return world.lookup("box2/top", "box1/bottom")
