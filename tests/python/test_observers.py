"""Python observers of commands: called with the GIL on the thread that changes the status."""

import sys
import threading

import numpy as np
import pytest

import centric
from centric import CommandStatus, MotionCommand, Pose, Sequence, WaitCommand, lin
from conftest import bottom_in_top


def stacking_command(paper):
    return MotionCommand(paper.cell.object("box1").frame("bottom"), lin(paper.cell.object("box2").frame("top")))


def test_an_observer_hears_running_then_succeeded_from_the_control_thread(paper):
    cmd = stacking_command(paper)
    heard, threads = [], []

    def observer(status, progress):
        heard.append((status, progress))
        threads.append(threading.get_ident())

    cmd.observe(observer)
    cmd.execute()
    assert cmd.wait() == CommandStatus.succeeded
    assert [s for s, _ in heard] == [CommandStatus.running, CommandStatus.succeeded]
    assert heard[-1][1] == 1.0
    assert threads[-1] != threading.get_ident()  # the motion ended on the control's thread


def test_an_observer_of_a_final_command_is_called_at_once(paper):
    cmd = paper.cell.object("box1").frame("bottom").move(lin(paper.cell.object("box2").frame("top")))
    heard = []
    cmd.observe(lambda status, progress: heard.append(status))
    assert heard == [CommandStatus.succeeded]


def test_a_python_observer_that_raises_fails_its_command_with_the_traceback(paper, monkeypatch):
    reported = []
    monkeypatch.setattr(sys, "unraisablehook", lambda u: reported.append(str(u.exc_value)))
    before = bottom_in_top(paper.world).translation.copy()
    cmd = stacking_command(paper)

    def observer(status, progress):
        raise ValueError(f"observer saw {status.name}")

    cmd.observe(observer)
    cmd.execute()
    assert cmd.wait() == CommandStatus.failed
    first, traceback = cmd.reason.split("\n", 1)
    assert first == "a Python observer of 'lin box1/bottom -> box2/top' raised ValueError: observer saw running"
    assert traceback.startswith("Traceback (most recent call last):\n")
    assert 'test_observers.py", line' in traceback and "in observer" in traceback
    assert traceback.endswith("ValueError: observer saw running")
    with pytest.raises(ValueError, match="^observer saw running$"):
        cmd.get()
    # Stopped before its first cycle: box1 is where it was, the robot at rest.
    paper.control.wait_idle()
    np.testing.assert_allclose(bottom_in_top(paper.world).translation, before, rtol=0, atol=1e-9)
    # Told of the end it raised again: that can fail nothing, it is reported.
    assert reported == ["observer saw failed"]


def test_an_observer_that_raises_only_at_the_end_is_reported_and_the_command_succeeds(paper, monkeypatch):
    reported = []
    monkeypatch.setattr(sys, "unraisablehook", lambda u: reported.append(str(u.exc_value)))
    cmd = stacking_command(paper)

    def observer(status, progress):
        if status == CommandStatus.succeeded:
            raise ValueError("too late to fail")

    cmd.observe(observer)
    cmd.execute()
    assert cmd.wait() == CommandStatus.succeeded
    assert reported == ["too late to fail"]


def test_a_failing_child_observer_fails_the_sequence_with_the_python_exception_as_cause(paper):
    move = stacking_command(paper)
    never = WaitCommand(paper.cell, 0.1)
    move.observe(lambda status, progress: 1 / 0 if status == CommandStatus.running else None)
    seq = Sequence([move, never])
    seq.execute()
    assert seq.wait() == CommandStatus.failed
    assert never.status == CommandStatus.cancelled
    with pytest.raises(centric.CommandFailed) as raised:
        seq.get()
    assert isinstance(raised.value.cause, ZeroDivisionError)
    assert raised.value.__cause__ is raised.value.cause
    assert "child 1 of 2" in str(raised.value) and "ZeroDivisionError: division by zero" in str(raised.value)


def test_command_failed_carries_the_childs_own_error(paper):
    bottom = paper.cell.object("box1").frame("bottom")
    seq = Sequence([MotionCommand(bottom, lin(paper.cell.frame("world"), Pose.from_translation(0, 0, 5.0)))])
    seq.execute()
    with pytest.raises(centric.CommandFailed) as raised:
        seq.get()
    cause = raised.value.cause
    assert isinstance(cause, centric.MotionError)
    assert cause.robot == "ur10e" and cause.failure_reason != ""
    assert str(cause) in str(raised.value)


def test_a_cycle_observer_hears_every_cycle_on_the_control_thread_until_removed(paper):
    times, threads = [], []

    def observer(t):
        times.append(t)
        threads.append(threading.get_ident())

    start = paper.control.now
    id_ = paper.control.on_cycle(observer)
    WaitCommand(paper.cell, 0.1).execute().get()
    paper.control.wait_idle()
    paper.control.remove_cycle_observer(id_)
    heard = len(times)
    assert 100 <= heard <= 102
    np.testing.assert_allclose(np.diff(times), 1e-3, rtol=0, atol=1e-9)
    assert times[0] == pytest.approx(start + 1e-3, abs=1e-9)
    assert set(threads) != {threading.get_ident()} and len(set(threads)) == 1
    WaitCommand(paper.cell, 0.05).execute().get()
    assert len(times) == heard  # removed: not called again


def test_a_cycle_observer_that_raises_stops_and_fails_its_command_halfway(paper):
    cmd = stacking_command(paper)
    calls = []

    def observer(t):
        calls.append(t)
        if cmd.progress > 0.3:
            raise RuntimeError(f"force limit exceeded at t={t:.3f}")

    paper.control.on_cycle(observer, command=cmd)
    WaitCommand(paper.cell, 0.05).execute().get()
    assert calls == []  # tied to cmd: not called before it runs
    cmd.execute()
    assert cmd.wait() == CommandStatus.failed
    paper.control.wait_idle()
    first, traceback = cmd.reason.split("\n", 1)
    assert first.startswith("a Python cycle observer of 'lin box1/bottom -> box2/top' raised RuntimeError: "
                            "force limit exceeded at t=")
    assert 'test_observers.py", line' in traceback and "in observer" in traceback
    with pytest.raises(RuntimeError, match="^force limit exceeded"):
        cmd.get()
    called = len(calls)
    assert called > 10
    # Stopped within limits on the way: box1 short of box2's top, the robot at rest.
    assert np.linalg.norm(bottom_in_top(paper.world).translation) > 1e-2
    assert paper.control.idle
    WaitCommand(paper.cell, 0.05).execute().get()
    assert len(calls) == called  # it raised: removed
