"""Scenes from Python: load, program the loaded cell, run as `centric run` does."""

import os

import numpy as np
import pytest

import centric
from centric import CommandStatus, Scene
from conftest import SOURCE_DIR

STACKING = os.path.join(SOURCE_DIR, "scenes", "stacking.yaml")


def test_load_builds_the_cell_and_its_task_runs_on_it():
    scene = Scene.load(STACKING)
    assert scene.name == "stacking"
    assert scene.robot_names == ["ur10e"]
    task = scene.task()
    task.execute()
    assert task.wait() == CommandStatus.succeeded
    assert len(task.children) == 3
    X = scene.world.lookup("box2/top", "box1/bottom")
    assert np.linalg.norm(X.translation) <= 1e-6


def test_run_returns_the_summary_and_the_recording(tmp_path):
    result = Scene.load(STACKING).run(out=tmp_path)
    assert result.succeeded and result.exit_code == 0
    summary = result.summary
    assert summary["status"] == "succeeded"
    assert summary["commands"][0]["chain"] == "box1/bottom -> box1 -> gripper -> ur10e"
    np.testing.assert_allclose(summary["final_poses"]["box1"]["xyz"], [0.7, -0.35, 0.4], rtol=0, atol=1e-9)
    rec = result.recording
    assert rec.t[0] == 0.0 and rec.t[-1] == pytest.approx(summary["sim_duration_s"], abs=1e-9)
    assert np.all(np.diff(rec.t) > 0)
    assert rec.joints("ur10e").shape == (len(rec.t), 6)
    np.testing.assert_allclose(rec.pose("box1")[-1, :3], [0.7, -0.35, 0.4], rtol=0, atol=1e-9)
    assert os.path.getsize(result.replay_html()) > 1000
    shown = result._repr_html_()
    assert shown.startswith('<iframe srcdoc="&lt;!doctype html&gt;')
    assert '"' not in shown[len('<iframe srcdoc="'):shown.index('" width=')]  # the page is escaped whole


def test_a_bad_scene_raises_scene_error_at_its_place(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("scene: bad\nrobots:\n  - name: r1\n    model: no_such_robot\n")
    with pytest.raises(centric.SceneError) as raised:
        Scene.load(path)
    assert str(raised.value).startswith(f"{path}:4:12: error: robot 'r1': no built-in robot model 'no_such_robot' in ")


def test_run_on_physics_judges_the_pieces(tmp_path):
    result = Scene.load(STACKING).run(out=tmp_path, physics=True)
    assert result.succeeded
    physics = result.summary["physics"]
    assert physics["failures"] == []
    assert physics["final_pose_error_m"]["box1"] < 1e-3  # MuJoCo's contact settles box1 within a millimetre
    assert os.path.exists(tmp_path / "physics.xml")
