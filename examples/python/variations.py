"""The variation matrix from Python: one task file (scenes/variations/task.yaml) run unchanged
on every cell of scenes/variations/; each prints its outcome and the robots that did it. Exits 0
when every cell is done by the robots expected and no-capable-robot fails saying why.

    PYTHONPATH=build/python python3 examples/python/variations.py [OUT]
"""

import os
import sys
import tempfile

import centric

HERE = os.path.dirname(os.path.abspath(__file__))
VARIATIONS = os.path.normpath(os.path.join(HERE, "..", "..", "scenes", "variations"))
# Each cell and the robots that do the task there (none: it fails).
CELLS = {"base": ["ur10e"], "moved": ["ur10e"], "resized": ["ur10e"], "heavy": ["left", "right"],
         "two-robots": ["left", "right"], "no-capable-robot": []}


def main(out):
    ok = True
    for cell, expected_robots in CELLS.items():
        result = centric.Scene.load(os.path.join(VARIATIONS, cell + ".yaml")).run(out=os.path.join(out, cell))
        robots = ", ".join(result.summary["robots_used"])
        print(f"{cell:17} {result.summary['status']:9} by {robots or '-'}  ({result.sim_duration_s:.3f} s)")
        ok = ok and result.succeeded == bool(expected_robots) and result.summary["robots_used"] == expected_robots
        if not expected_robots:
            ok = ok and "no manipulator can carry box1" in result.error
            print(f"{'':17} {result.error.strip()[:110]}")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) > 1:
        sys.exit(main(sys.argv[1]))
    with tempfile.TemporaryDirectory() as folder:
        sys.exit(main(folder))
