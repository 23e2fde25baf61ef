"""What the Python bindings cost, against the same work in C++ in one run (the C++ side is
centric._centric._bench, timed in C++ in the same process):
  - 1000 small commands (WaitCommand of 0 s, executed and waited for);
  - the paper's Listing 4 (building the cell included);
  - the stacking scene (scenes/stacking.yaml): loaded and run as `centric run` runs it, the
    outputs written (Scene.load(path).run(out)); and its task on the loaded cell
    (Scene.load(path).task() executed and waited for).
Python and C++ alternate (and which goes first), the commands in blocks of 50, and the headline
figures are medians of the paired differences: each Python measurement against the C++ one next
to it, so that a change of machine load, or of the idle vCPUs' wake-up cost, hits both alike.
Each side is timed in wall time and in CPU time of the process (all threads, the control's
included). Prints JSON (--summary: one line); bench/RESULTS.md records the figures.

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


def python_listing4():
    cell = paper_cell()
    cell.object("box1").frame("bottom").move(lin(cell.object("box2").frame("top")))


def python_scene_run(out):
    result = Scene.load(STACKING).run(out=out)
    if not result.succeeded:
        raise RuntimeError(f"{STACKING}: {result.error}")


def python_scene_task():
    Scene.load(STACKING).task().execute().get()


BLOCK = 50  # commands per timed block: a block of each side follows the other's


def python_wait_block(cell):
    for _ in range(BLOCK):
        WaitCommand(cell, 0.0).execute().get()


def measure(rounds, out):
    """Per pair of neighbouring measurements (one Python, one C++, the order alternating), the
    difference (commands: per command) or the extra in percent of C++. A command's round trip is
    dominated by two thread wake-ups whose cost swings by 10x with the vCPUs' idle states, so
    sides measured apart differ by more than the bindings cost; neighbours see the same state.
    Returns the medians and the fastest of each side and of the paired figures."""
    cell = paper_cell()
    blocks_per_round = N // BLOCK
    pairs = {
        "command": (lambda: python_wait_block(cell), lambda: cpp.wait_commands(cell, BLOCK)),
        "listing4": (python_listing4, cpp.listing4),
        "scene_run": (lambda: python_scene_run(os.path.join(out, "py")), lambda: cpp.scene_run(STACKING, os.path.join(out, "cpp"))),
        "scene_task": (python_scene_task, lambda: cpp.scene_task(STACKING)),
    }
    sides = {f"{name}_{side}_{clock}": [] for name in pairs for side in ("py", "cpp") for clock in ("wall", "cpu")}
    paired = {f"{name}_{clock}": [] for name in pairs for clock in ("wall", "cpu")}
    flip = False
    for _ in range(rounds):
        for name, (py_work, cpp_work) in pairs.items():
            for _ in range(blocks_per_round if name == "command" else 1):
                got = {}
                # Which side goes first alternates: the second of a pair finds warmer caches.
                for side in (("cpp", "py") if flip else ("py", "cpp")):
                    got[side] = timed(py_work) if side == "py" else cpp_work()  # C++ times itself
                flip = not flip
                for i, clock in enumerate(("wall", "cpu")):
                    py_t, cpp_t = got["py"][i], got["cpp"][i]
                    sides[f"{name}_py_{clock}"].append(py_t)
                    sides[f"{name}_cpp_{clock}"].append(cpp_t)
                    paired[f"{name}_{clock}"].append(
                        (py_t - cpp_t) / BLOCK if name == "command" else 100.0 * (py_t - cpp_t) / cpp_t)
    return ({k: statistics.median(v) for k, v in sides.items()}, {k: min(v) for k, v in sides.items()},
            {k: statistics.median(v) for k, v in paired.items()})


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=11)
    parser.add_argument("--summary", action="store_true", help="one JSON line")
    args = parser.parse_args()
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as out:
        medians, fastest, paired = measure(args.rounds, out)
    report = {
        "machine": f"{platform.machine()}, {os.cpu_count()} CPUs",
        "load_average": [round(load_before, 2), round(os.getloadavg()[0], 2)],  # before, after
        "commands": N, "block": BLOCK, "rounds": args.rounds,
    }
    # The headline figures: medians of the paired differences.
    for clock in ("wall", "cpu"):
        r = {"binding_overhead_per_command_us": 1e6 * paired[f"command_{clock}"]}
        for name in ("listing4", "scene_run", "scene_task"):
            r[f"{name}_extra_percent"] = paired[f"{name}_{clock}"]
        report[f"paired_median_{clock}"] = {k: round(v, 3) for k, v in r.items()}
    for label, all_clocks in (("median", medians), ("fastest", fastest)):
        for clock in ("wall", "cpu"):
            m = {k[:-len(clock) - 1]: v for k, v in all_clocks.items() if k.endswith("_" + clock)}
            r = {"command_python_us": 1e6 * m["command_py"] / BLOCK, "command_cpp_us": 1e6 * m["command_cpp"] / BLOCK}
            for name in ("listing4", "scene_run", "scene_task"):
                r[f"{name}_python_ms"] = 1e3 * m[f"{name}_py"]
                r[f"{name}_cpp_ms"] = 1e3 * m[f"{name}_cpp"]
            report[f"{label}_{clock}"] = {k: round(v, 3) for k, v in r.items()}
    print(json.dumps(report, indent=None if args.summary else 2))


if __name__ == "__main__":
    main()
