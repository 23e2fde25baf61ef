"""Blends from Python: a Sequence of two lines through a corner passes it without stopping."""

import numpy as np

from centric import CommandStatus, MotionCommand, Pose, Sequence, lin
from conftest import bottom_in_top, make_paper_cell


def run_corner(blend):
    """box1's bottom 0.2 m above box2's top (the corner), then onto it; the control time taken."""
    paper = make_paper_cell()
    bottom = paper.cell.object("box1").frame("bottom")
    top = paper.cell.object("box2").frame("top")
    above = lin(top, Pose.from_translation(0, 0, 0.2)).with_blend(blend)
    assert above.blend == blend
    seq = Sequence([MotionCommand(bottom, above), MotionCommand(bottom, lin(top))]).execute()
    assert seq.wait() == CommandStatus.succeeded, seq.reason
    assert np.linalg.norm(bottom_in_top(paper.world).translation) <= 1e-6
    return paper.control.now


def test_a_blended_corner_is_faster_than_an_exact_stop_and_lands_the_same():
    exact = run_corner(0.0)
    blended = run_corner(0.05)
    assert blended < exact - 0.05
