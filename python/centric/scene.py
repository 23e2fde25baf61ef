"""Scenes from Python: load a scene file into a cell, or run it as `centric run` does."""

import csv
import html
import json
import os

import numpy as np

from . import _centric


class RunResult:
    """What a scene run left: success, summary.json as a dict, trace.csv as numpy arrays."""

    def __init__(self, raw):
        self.succeeded = raw["succeeded"]
        self.exit_code = raw["exit_code"]
        self.error = raw["error"]
        self.out = raw["out"]
        self.log = raw["log"]
        self.sim_duration_s = raw["sim_duration_s"]
        self.wall_s = raw["wall_s"]
        self._summary = None
        self._recording = None

    @property
    def summary(self):
        """summary.json, read back (None if the run wrote none)."""
        if self._summary is None and os.path.exists(self._path("summary.json")):
            with open(self._path("summary.json"), encoding="utf-8") as f:
                self._summary = json.load(f)
        return self._summary

    @property
    def selection(self):
        """The service directory's selection log: a line per piece picked, in the order of the
        task's steps ("box1: selected ... rejected: right+right_cup: payload ..."), as summary.json's
        commands have it."""
        summary = self.summary or {}
        return [line for c in summary.get("commands", []) for line in c.get("selection", [])]

    @property
    def recording(self):
        """trace.csv as numpy arrays (a Recording: t, joints(robot), pose(body))."""
        if self._recording is None:
            self._recording = read_trace_csv(self._path("trace.csv"))
        return self._recording

    def replay_html(self):
        """Path of replay.html, the run in a browser."""
        return self._path("replay.html")

    def _repr_html_(self):
        """A notebook shows the replay inline: replay.html is self-contained (three.js included)."""
        with open(self.replay_html(), encoding="utf-8") as f:
            page = f.read()
        return f'<iframe srcdoc="{html.escape(page, quote=True)}" width="100%" height="480"></iframe>'

    def _path(self, name):
        return os.path.join(self.out, name)

    def __repr__(self):
        return f"RunResult(succeeded={self.succeeded}, out={self.out!r})"


class Recording:
    """trace.csv as numpy arrays: t [s], each robot's joints, each moving body's pose."""

    _POSE = ("x", "y", "z", "qw", "qx", "qy", "qz")

    def __init__(self, columns):
        self.columns = columns  # column name ("t", "ur10e.elbow", "box1.qw") -> numpy array
        self.t = columns["t"]

    def joints(self, robot):
        """An (N, dof) array of the robot's joint values, columns in joint order."""
        names = [n for n in self.columns if n.startswith(robot + ".") and n[len(robot) + 1:] not in self._POSE]
        return np.column_stack([self.columns[n] for n in names])

    def pose(self, body):
        """An (N, 7) array of the body's world pose: x y z [m], qw qx qy qz."""
        return np.column_stack([self.columns[f"{body}.{c}"] for c in self._POSE])


_PASSING = "# bodies that come and go (the timeline's): "


def read_trace_csv(path):
    """A trace.csv as a Recording, one value per sample in every column.

    A row holds the time, every robot's joints, then a group of nine fields (body, x, y, z, qw,
    qx, qy, qz, present) for each body that moved since the row before: a body a row leaves out
    is where it was (docs/scene-format.md). "<body>.present" columns only for the timeline's
    bodies, as the comment line lists them."""
    passing = []
    with open(path, newline="", encoding="utf-8") as f:
        lines = []
        for line in f:
            if line.startswith(_PASSING):
                names = line[len(_PASSING):].rstrip("\r\n")
                passing = [] if names == "none" else names.split("; ")
            if not line.startswith("#"):
                lines.append(line)
    rows = csv.reader(lines)
    header = next(rows)
    joints = header.index("body")
    names = header[:joints]
    columns = {name: [] for name in names}
    for n, row in enumerate(rows):
        for name, value in zip(names, row[:joints]):
            columns[name].append(float(value))
        for g in range(joints, len(row), 9):
            body, values = row[g], row[g + 1:g + 9]
            if f"{body}.x" not in columns:
                if n > 0:
                    raise ValueError(f"{path}: body '{body}' first appears after the first row")
                for c in Recording._POSE + (("present",) if body in passing else ()):
                    columns[f"{body}.{c}"] = []
            for c, value in zip(Recording._POSE, values):
                columns[f"{body}.{c}"].append(float(value))
            if body in passing:
                columns[f"{body}.present"].append(float(values[7]))
        for values in columns.values():
            if len(values) == n:
                values.append(values[-1])
    return Recording({name: np.array(values, dtype=float) for name, values in columns.items()})


class Scene:
    """A scene file and the cell built from it (world, control, cell, task)."""

    def __init__(self, native):
        self._native = native

    @staticmethod
    def load(path):
        """Parses and builds the scene; centric.SceneError lists every problem with its place."""
        return Scene(_centric._Scene.load(os.fspath(path)))

    path = property(lambda self: self._native.path)
    name = property(lambda self: self._native.name)
    world = property(lambda self: self._native.world)
    cell = property(lambda self: self._native.cell)
    control = property(lambda self: self._native.control)
    robot_names = property(lambda self: self._native.robot_names)

    def task(self):
        """The task as a new Command (a Sequence of the steps) on this scene's cell."""
        return self._native.task()

    def run(self, out="", physics=False, trace_every=0, replay_hz=50.0):
        """Runs the file as `centric run` does, on a fresh cell; outputs go to `out`
        (default out/<scene name>); trace.csv gets a row every `trace_every` control cycles
        (0: every 5 ms of control time). Returns a RunResult."""
        return RunResult(self._native._run(os.fspath(out), physics, trace_every, replay_hz))
