"""Python may drop the world, control, cell and handles in any order: what a command still
uses stays alive, and a command dropped while it runs is cancelled first."""

import gc
import time

import numpy as np

import centric
from centric import CommandStatus, MotionCommand, lin
from conftest import make_paper_cell


def handles_only():
    paper = make_paper_cell()
    return paper.cell.object("box1").frame("bottom"), paper.cell.object("box2").frame("top")


def test_handles_outlive_the_python_world_control_and_cell():
    bottom, top = handles_only()
    gc.collect()
    cmd = bottom.move(lin(top))
    assert cmd.status == CommandStatus.succeeded
    assert np.linalg.norm(bottom.pose().translation - top.pose().translation) <= 1e-6


def test_a_command_outlives_everything_else():
    bottom, top = handles_only()
    cmd = MotionCommand(bottom, lin(top))
    del bottom, top
    gc.collect()
    cmd.execute()
    assert cmd.wait() == CommandStatus.succeeded
    assert [s["object"] for s in cmd.trace] == ["box1/bottom", "box1", "gripper", "ur10e"]


def test_dropping_a_running_command_cancels_it_before_its_cell_goes():
    paper = make_paper_cell(centric.Pacing.wall_time)  # 4.8 s of wall time for the whole line
    world, robot = paper.world, paper.ur10e
    cmd = MotionCommand(paper.cell.object("box1").frame("bottom"), lin(paper.cell.object("box2").frame("top")))
    cmd.execute()
    time.sleep(0.05)
    began = time.monotonic()
    del cmd, paper
    gc.collect()  # cancels and waits, then frees the cell and the control
    assert time.monotonic() - began < 1.0
    assert world.time < 1.0  # the world clock stopped where the line was cancelled
    assert robot.joint_positions[0] != 0.3  # it had moved, and its state is still readable


def test_objects_and_frames_keep_their_world():
    paper = make_paper_cell()
    box2, gripper = paper.box2, paper.gripper
    del paper
    gc.collect()
    assert box2.name == "box2"
    assert gripper.held.name == "box1"
    assert box2.frame_names[:3] == ["center", "top", "bottom"]


def test_a_cell_dropped_before_its_control_leaves_the_control_usable():
    paper = make_paper_cell()
    world, control, ur10e, gripper = paper.world, paper.control, paper.ur10e, paper.gripper
    paper.cell.object("box1").frame("bottom").move(centric.ptp(paper.cell.object("box2").frame("top"),
                                                               centric.Pose.from_translation(0, 0, 0.1)))
    del paper
    gc.collect()
    cell = centric.Cell(world, control)  # a new cell on the same control and world
    cell.add(ur10e)
    cell.add(gripper)
    before = control.now
    cmd = cell.object("box1").frame("bottom").move(lin(cell.object("box2").frame("top")))
    assert cmd.status == CommandStatus.succeeded and control.now > before
    assert np.linalg.norm(world.lookup("box2/top", "box1/bottom").translation) <= 1e-6
