"""What the Python bindings cost, against the same work in C++ in one run (the C++ side is
centric._centric._bench, timed in C++ in the same process):
  - 1000 small commands (WaitCommand of 0 s, executed and waited for);
  - the paper's Listing 4 (building the cell included);
  - the stacking scene (scenes/stacking.yaml): loaded and run as `centric run` runs it, the
    outputs written (Scene.load(path).run(out)); and its task on the loaded cell
    (Scene.load(path).task() executed and waited for).
Rounds alternate Python and C++ (and which goes first), so that a change of machine load hits
both alike. Each side is timed in wall time and in CPU time of the process (all threads, the
control's included): on a shared, loaded machine the CPU time is the steadier measure of the
work the bindings add. Prints JSON
(--summary: one line); bench/RESULTS.md records the figures.

    PYTHONPATH=build/python python3 python/bench/overhead.py [--rounds N] [--summary]
"""

import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "python"))

import centric  # noqa: E402
from centric import Scene, WaitCommand, lin  # noqa: E402
from listing4 import paper_cell  # noqa: E402

N = 1000
STACKING = os.path.normpath(os.path.join(HERE, "..", "..", "scenes", "stacking.yaml"))
cpp = centric._centric._bench


def timed(work):
    """(wall time, CPU time of the process, all threads) [s], as the C++ side measures."""
    wall, cpu = time.perf_counter(), time.process_time()
    work()
    return time.perf_counter() - wall, time.process_time() - cpu


def python_wait_commands(cell):
    for _ in range(N):
        WaitCommand(cell, 0.0).execute().get()


def python_listing4():
    cell = paper_cell()
    cell.object("box1").frame("bottom").move(lin(cell.object("box2").frame("top")))


def python_scene_run(out):
    result = Scene.load(STACKING).run(out=out)
    if not result.succeeded:
        raise RuntimeError(f"{STACKING}: {result.error}")


def python_scene_task():
    Scene.load(STACKING).task().execute().get()


def measure(rounds, out):
    cell = paper_cell()
    pairs = {
        "command": (lambda: python_wait_commands(cell), lambda: cpp.wait_commands(cell, N)),
        "listing4": (python_listing4, cpp.listing4),
        "scene_run": (lambda: python_scene_run(os.path.join(out, "py")), lambda: cpp.scene_run(STACKING, os.path.join(out, "cpp"))),
        "scene_task": (python_scene_task, lambda: cpp.scene_task(STACKING)),
    }
    times = {f"{name}_{side}_{clock}": [] for name in pairs for side in ("py", "cpp") for clock in ("wall", "cpu")}
    for r in range(rounds):
        for name, (py_work, cpp_work) in pairs.items():
            # Which side goes first alternates too: the second of a pair finds warmer caches.
            for side in (("py", "cpp") if r % 2 == 0 else ("cpp", "py")):
                wall, cpu = timed(py_work) if side == "py" else cpp_work()  # C++ times itself
                times[f"{name}_{side}_wall"].append(wall)
                times[f"{name}_{side}_cpu"].append(cpu)
    # The median, and the fastest round: on a shared machine the load comes and goes, and the
    # fastest of many rounds is the least disturbed measurement of each side.
    return ({k: statistics.median(v) for k, v in times.items()}, {k: min(v) for k, v in times.items()})


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=11)
    parser.add_argument("--summary", action="store_true", help="one JSON line")
    args = parser.parse_args()
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as out:
        medians, fastest = measure(args.rounds, out)
    report = {
        "machine": f"{platform.machine()}, {os.cpu_count()} CPUs",
        "load_average": [round(load_before, 2), round(os.getloadavg()[0], 2)],  # before, after
        "commands": N, "rounds": args.rounds,
    }
    for label, all_clocks in (("median", medians), ("fastest", fastest)):
        for clock in ("wall", "cpu"):
            m = {k[:-len(clock) - 1]: v for k, v in all_clocks.items() if k.endswith("_" + clock)}
            r = {"command_python_us": 1e6 * m["command_py"] / N, "command_cpp_us": 1e6 * m["command_cpp"] / N,
                 "binding_overhead_per_command_us": 1e6 * (m["command_py"] - m["command_cpp"]) / N}
            for name in ("listing4", "scene_run", "scene_task"):
                r[f"{name}_python_ms"] = 1e3 * m[f"{name}_py"]
                r[f"{name}_cpp_ms"] = 1e3 * m[f"{name}_cpp"]
                r[f"{name}_extra_percent"] = 100.0 * (m[f"{name}_py"] - m[f"{name}_cpp"]) / m[f"{name}_cpp"]
            report[f"{label}_{clock}"] = {k: round(v, 3) for k, v in r.items()}
    print(json.dumps(report, indent=None if args.summary else 2))


if __name__ == "__main__":
    main()
