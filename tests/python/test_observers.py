"""Python observers of commands: called with the GIL on the thread that changes the status."""

import sys
import threading

from centric import CommandStatus, MotionCommand, lin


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


def test_an_observer_that_raises_is_reported_and_the_command_still_succeeds(paper, monkeypatch):
    reported = []
    monkeypatch.setattr(sys, "unraisablehook", lambda u: reported.append(str(u.exc_value)))
    cmd = stacking_command(paper)
    cmd.observe(lambda status, progress: (_ for _ in ()).throw(ValueError(f"observer saw {status.name}")))
    cmd.execute()
    assert cmd.wait() == CommandStatus.succeeded
    assert reported == ["observer saw running", "observer saw succeeded"]
