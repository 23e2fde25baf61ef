"""What the Python bindings cost, against the same work in C++ in one run:
1000 small commands (WaitCommand of 0 s, executed and waited for) and the paper's Listing 4
(building the cell included). Prints JSON; docs/python.md records the figures.

    PYTHONPATH=build/python python3 python/bench/overhead.py
"""

import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python"))

import centric  # noqa: E402
from centric import WaitCommand, lin  # noqa: E402
from listing4 import paper_cell  # noqa: E402

N = 1000
ROUNDS = 11


def python_wait_commands(cell, n):
    start = time.perf_counter()
    for _ in range(n):
        WaitCommand(cell, 0.0).execute().get()
    return time.perf_counter() - start


def python_listing4():
    start = time.perf_counter()
    cell = paper_cell()
    cell.object("box1").frame("bottom").move(lin(cell.object("box2").frame("top")))
    return time.perf_counter() - start


def main():
    cell = paper_cell()
    # Rounds alternate Python and C++, so that a change of machine load hits both alike.
    times = {"py_cmd": [], "cpp_cmd": [], "py_l4": [], "cpp_l4": []}
    for _ in range(ROUNDS):
        times["py_cmd"].append(python_wait_commands(cell, N))
        times["cpp_cmd"].append(centric._centric._bench.wait_commands(cell, N))
        times["py_l4"].append(python_listing4())
        times["cpp_l4"].append(centric._centric._bench.listing4())
    py_cmd, cpp_cmd, py_l4, cpp_l4 = (statistics.median(times[k]) for k in ("py_cmd", "cpp_cmd", "py_l4", "cpp_l4"))
    print(json.dumps({
        "commands": N, "rounds": ROUNDS,
        "command_python_us": 1e6 * py_cmd / N, "command_cpp_us": 1e6 * cpp_cmd / N,
        "binding_overhead_per_command_us": 1e6 * (py_cmd - cpp_cmd) / N,
        "listing4_python_ms": 1e3 * py_l4, "listing4_cpp_ms": 1e3 * cpp_l4,
        "listing4_extra_percent": 100.0 * (py_l4 - cpp_l4) / cpp_l4,
    }, indent=2))


if __name__ == "__main__":
    main()
