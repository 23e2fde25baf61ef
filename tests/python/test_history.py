"""A Sequence as one atomic step, undone and redone (examples/04_sequence_undo.cpp)."""

import numpy as np
import pytest

import centric
from centric import CommandHistory, CommandStatus, MotionCommand, Parallel, Pose, ReleaseCommand, Sequence, lin, ptp
from conftest import bottom_in_top


def place_box1(cell, world):
    bottom = cell.object("box1").frame("bottom")
    top = cell.object("box2").frame("top")
    return Sequence([MotionCommand(bottom, ptp(top, Pose.from_translation(0, 0, 0.1))),
                     MotionCommand(bottom, lin(top)),
                     ReleaseCommand(cell.object("box1"), world.frame("box2/top"))])


def test_sequence_undo_redo(paper):
    history = CommandHistory()
    start = paper.world.world_pose("box1/bottom")
    seq = place_box1(paper.cell, paper.world)
    history.execute(seq)
    assert seq.status == CommandStatus.succeeded
    assert [c.status for c in seq.children] == [CommandStatus.succeeded] * 3
    assert np.linalg.norm(bottom_in_top(paper.world).translation) <= 1e-6
    assert not paper.gripper.holding
    assert history.can_undo and not history.can_redo

    undo = history.undo()
    assert undo.status == CommandStatus.succeeded
    assert paper.gripper.holding and paper.gripper.held.name == "box1"
    assert paper.world.world_pose("box1/bottom").is_approx(start, 1e-6, 1e-6)
    assert history.can_redo and not history.can_undo

    redo = history.redo()
    assert redo.status == CommandStatus.succeeded
    assert np.linalg.norm(bottom_in_top(paper.world).translation) <= 1e-6
    assert not paper.gripper.holding


def test_undo_with_nothing_done_raises_command_state_error():
    with pytest.raises(centric.CommandStateError):
        CommandHistory().undo()


def test_a_failing_child_fails_the_macro_with_command_failed(paper):
    box1, box2 = paper.cell.object("box1"), paper.cell.object("box2")
    history = CommandHistory()
    par = Parallel([MotionCommand(box2.frame("top"), lin(box1.frame("bottom")))])
    with pytest.raises(centric.CommandFailed) as raised:
        history.execute(par)
    assert par.status == CommandStatus.failed
    assert str(raised.value) == par.reason
    assert par.children[0].status == CommandStatus.failed
    assert par.children[0].reason in par.reason
    assert not history.can_undo
