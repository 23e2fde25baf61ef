"""Scenes from Python: load, program the loaded cell, run as `centric run` does."""

import csv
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


def test_a_scene_runs_recording_matches_trace_csv_and_the_world_at_every_cycle(tmp_path):
    # The same task on the loaded cell, box1's world pose taken by a cycle observer at every cycle.
    scene = Scene.load(STACKING)
    box1 = scene.world.object("box1")
    seen = {}
    observer = scene.control.on_cycle(lambda t: seen.__setitem__(round(t, 9), scene.world.pose(box1).translation))
    scene.task().execute().get()
    scene.control.remove_cycle_observer(observer)
    result = scene.run(out=tmp_path, trace_every=1)
    assert result.succeeded, result.error
    rec = result.recording
    with open(tmp_path / "trace.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    header, rows = rows[0], rows[1:]
    joints = header.index("body")
    assert len(rows) > 1000 and len(rec.t) == len(rows)
    np.testing.assert_array_equal(rec.t, [float(r[0]) for r in rows])
    for j, name in enumerate(header[1:joints], start=1):
        np.testing.assert_array_equal(rec.columns[name], [float(r[j]) for r in rows])
    np.testing.assert_array_equal(rec.joints("ur10e"), [[float(v) for v in r[1:joints]] for r in rows])
    pose = rec.pose("box1")
    written = 0
    for i, r in enumerate(rows):
        groups = {r[g]: r[g + 1:g + 8] for g in range(joints, len(r), 9)}
        if "box1" in groups:
            written += 1
            np.testing.assert_array_equal(pose[i], [float(v) for v in groups["box1"]])
        elif i > 0:
            np.testing.assert_array_equal(pose[i], pose[i - 1])  # a row leaves out what did not move
    assert written > 100
    # The run on its fresh cell moved box1 as the loaded cell did, cycle for cycle.
    matched = [i for i, t in enumerate(rec.t) if round(t, 9) in seen]
    assert len(matched) >= len(rec.t) - 2
    for i in matched:
        np.testing.assert_allclose(pose[i, :3], seen[round(rec.t[i], 9)], rtol=0, atol=1e-9)
