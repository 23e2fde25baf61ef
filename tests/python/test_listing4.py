"""The paper's Listing 4 from Python: the command, its trace, and what a failing one raises."""

import math

import numpy as np
import pytest

import centric
from centric import CommandStatus, MotionCommand, Pose, angular_distance, lin
from conftest import bottom_in_top


def test_listing4_lands_box1_on_box2_within_1e_6(paper):
    box1 = paper.cell.object("box1")
    box2 = paper.cell.object("box2")
    cmd = box1.frame("bottom").move(lin(box2.frame("top")))
    assert cmd.status == CommandStatus.succeeded
    assert cmd.reason == ""
    assert cmd.text == "lin box1/bottom -> box2/top"
    error = bottom_in_top(paper.world)
    assert np.linalg.norm(error.translation) <= 1e-6
    assert angular_distance(error, Pose.identity()) <= 1e-6
    assert paper.control.now == pytest.approx(4.833, abs=1e-9)  # as 01_stack_two_boxes prints


def test_trace_lists_the_chain_of_delegation(paper):
    cmd = paper.cell.object("box1").frame("bottom").move(lin(paper.cell.object("box2").frame("top")))
    steps = cmd.trace
    assert [s["object"] for s in steps] == ["box1/bottom", "box1", "gripper", "ur10e"]
    assert [s["strategy"] for s in steps] == ["Delegation", "Delegation", "Gripper", "RobotMotion"]
    assert steps[0]["action"].startswith("delegated to box1 via GeometricTransformation")
    assert cmd.trace_text.count("\n") == 4


def test_a_resting_box_raises_no_handler_error_with_the_cpp_reason(paper):
    box1, box2 = paper.cell.object("box1"), paper.cell.object("box2")
    with pytest.raises(centric.NoHandlerError) as raised:
        box2.frame("top").move(lin(box1.frame("bottom")))
    assert type(raised.value) is centric.NoHandlerError
    # The same command run asynchronously fails with the same reason: the message is C++'s.
    cmd = MotionCommand(box2.frame("top"), lin(box1.frame("bottom"))).execute()
    assert cmd.wait() == CommandStatus.failed
    assert str(raised.value) == cmd.reason
    assert cmd.reason.startswith("no object could handle 'lin box2/top -> box1/bottom'; tried: ")
    assert cmd.reason.endswith("box2 (Resting): refused: resting, no manipulator holds it")


def test_an_unreachable_goal_raises_motion_error_with_its_failure(paper):
    box1, box2 = paper.cell.object("box1"), paper.cell.object("box2")
    with pytest.raises(centric.MotionError) as raised:
        box1.frame("bottom").move(lin(box2.frame("top"), Pose.from_translation(5, 0, 0)))
    assert str(raised.value).startswith("LIN for ur10e: the target xyz(5.30530497, 1.59709171, 0.3)")
    assert raised.value.failure_reason == "unreachable"
    assert raised.value.robot == "ur10e"
    assert np.linalg.norm(bottom_in_top(paper.world).translation) > 0.1  # nothing moved onto box2


def test_unknown_names_raise_their_classes(paper):
    with pytest.raises(centric.UnknownFrame) as frame:
        paper.cell.object("box1").frame("nope")
    assert str(frame.value).startswith("object 'box1' has no frame 'nope'; did you mean 'top'?")
    assert isinstance(frame.value, centric.FrameError)
    with pytest.raises(centric.UnknownObject) as obj:
        paper.cell.object("box3")
    assert str(obj.value) == "unknown object 'box3'; did you mean 'box1'?"


def test_a_command_runs_once(paper):
    cmd = paper.cell.object("box1").frame("bottom").move(lin(paper.cell.object("box2").frame("top")))
    with pytest.raises(centric.CommandStateError):
        cmd.execute()


def test_cancel_stops_a_running_motion():
    from conftest import make_paper_cell
    paper = make_paper_cell(centric.Pacing.wall_time)  # 4.8 s of wall time: still running when cancelled
    cmd = MotionCommand(paper.cell.object("box1").frame("bottom"), lin(paper.cell.object("box2").frame("top")))
    cmd.execute()
    assert cmd.wait(timeout=0.05) is None
    cmd.cancel()
    assert cmd.wait() == CommandStatus.cancelled
    assert cmd.reason != ""
    with pytest.raises(centric.CommandCancelled):
        cmd.get()
    assert paper.control.now < 1.0
    assert np.linalg.norm(bottom_in_top(paper.world).translation) > 0.1
