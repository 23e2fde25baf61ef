"""PhysicsControl from Python, built around a SimControl as in C++: Listing 4 then a release,
and MuJoCo has box1 resting on box2 where the kinematic model put it (the C++ physics tests'
tolerances: 5 mm, 2 degrees)."""

import math

import numpy as np
import pytest

import centric
from conftest import make_paper_cell

TWO_DEGREES = math.radians(2.0)


def angle_between(a, b):
    w = abs(float(np.dot(a.quaternion, b.quaternion)))
    return 2.0 * math.acos(min(1.0, w))


def test_listing4_on_physics_lands_box1_on_box2():
    paper = make_paper_cell(physics=True)
    assert isinstance(paper.control, centric.PhysicsControl)
    box1, box2 = paper.cell.object("box1"), paper.cell.object("box2")
    box1.frame("bottom").move(centric.lin(box2.frame("top")))
    box1.release()
    paper.sim.wait_idle()
    world = paper.world
    # The kinematic claim: box1's bottom on box2's top; physics has box1 there, on box2 as it lies.
    X_box2_box1 = world.lookup("box2", "box2/top") * world.lookup("box1/bottom", "box1")
    released = paper.control.physics_pose(paper.box1)
    claimed = paper.control.physics_pose(paper.box2) * X_box2_box1
    assert np.linalg.norm(released.translation - claimed.translation) <= 5e-3
    assert angle_between(released, claimed) <= TWO_DEGREES
    report = paper.control.report()
    assert report.failures == []
    box1_report = next(o for o in report.objects if o.name == "box1")
    assert box1_report.placements == 1
    assert box1_report.position_error <= 5e-3 and box1_report.orientation_error <= TWO_DEGREES
    assert 0.0 < report.max_tracking_error < 0.01  # the servo lags a little, within the drive's limit
    assert report.simulated_time == pytest.approx(paper.sim.now, abs=0.01)  # physics ran all the way
    # The world model took box1's pose from physics at the release.
    assert np.linalg.norm(world.pose(paper.box1).translation - released.translation) <= 1e-4
    assert "<freejoint/>" in paper.control.model_xml


def test_physics_options_are_checked_by_name():
    options = centric.PhysicsOptions(settle_time=0.5, position_tolerance=2e-3)
    assert options.settle_time == 0.5 and options.position_tolerance == 2e-3 and options.timestep == 2e-3
    with pytest.raises(TypeError):
        centric.PhysicsOptions(settle=0.5)
