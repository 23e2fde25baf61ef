"""The service directory's selection log from Python: who was chosen for a piece and why not the
others, from a scene run's result and from the command on a loaded cell."""

import re

from centric import CommandStatus, Scene

# Two UR10e next to box1 (2.5 kg): the right one's cup carries 1 kg, so only the left can take it.
SCENE = """scene: selection
robots:
  - name: left
    model: ur10e
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
  - name: right
    model: ur10e
    base: {xyz: [1.4, 0, 0], rpy: [0, 0, 3.141592653589793]}
    joints: [0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0]
grippers:
  - {name: left_cup, kind: vacuum, mount: left, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 12}
  - {name: right_cup, kind: vacuum, mount: right, tcp: {xyz: [0, 0, 0.12]}, mass: 0.8, size: [0.1, 0.1, 0.12], max_payload: 1}
workpieces:
  - {name: box1, size: [0.3, 0.3, 0.2], mass: 2.5, pose: {xyz: [0.7, -0.4, 0.1]}}
  - {name: box2, size: [0.4, 0.3, 0.3], mass: 4.0, pose: {xyz: [0.7, 0.4, 0.15]}}
task:
  - move: {frame: box1/bottom, onto: box2/top}
"""


def write_scene(tmp_path):
    path = tmp_path / "selection.yaml"
    path.write_text(SCENE)
    return path


def assert_left_chosen_right_rejected_for_payload(log):
    assert len(log) == 2, log
    assert re.fullmatch(r"box1: selected left\+left_cup at grip_top: left\+left_cup at grip_top \(est\. \d+\.\d\d s\); "
                        r"rejected: right\+right_cup: payload 1 kg < 2\.5 kg", log[0]), log[0]
    assert re.fullmatch(r"left: chosen for box1 \(est\. \d+\.\d\d s\)", log[1]), log[1]


def test_a_scene_run_has_the_selection_log_with_the_rejected_robot_and_why(tmp_path):
    result = Scene.load(write_scene(tmp_path)).run(out=tmp_path / "out")
    assert result.succeeded, result.error
    assert result.summary["robots_used"] == ["left"]
    assert_left_chosen_right_rejected_for_payload(result.selection)
    assert result.selection == result.summary["commands"][0]["selection"]


def test_a_command_on_the_loaded_cell_has_the_same_selection_log(tmp_path):
    scene = Scene.load(write_scene(tmp_path))
    task = scene.task()
    task.execute()
    assert task.wait() == CommandStatus.succeeded, task.reason
    assert_left_chosen_right_rejected_for_payload(task.selection)
    assert task.children[0].selection == task.selection
