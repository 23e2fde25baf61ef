"""shared_line_skew.py TRACE: while the piece two robots carry together moves, how far the distance
between their tools strays from what it was when the piece started to move [m] (0 for a rigid
hold; over DDS, two controllers started apart or sampled apart show as a change). Prints the
largest change and the piece's largest speed [m/s]."""
import math
import sys


def rows(path):
    """(t, {body: (x, y, z)}) per row, bodies left out of a row carried from the row before."""
    poses = {}
    with open(path) as f:
        header = None
        for line in f:
            if line.startswith("#"):
                continue
            if header is None:
                header = line.strip().split(",")
                joints = header.index("body")
                continue
            fields = line.strip().split(",")
            rest = fields[joints:]
            for k in range(0, len(rest) - 8, 9):
                poses[rest[k]] = tuple(float(v) for v in rest[k + 1:k + 4])
            yield float(fields[0]), dict(poses)


def main(path, piece, tool_a, tool_b):
    worst, fastest, start, last = 0.0, 0.0, None, None
    for t, poses in rows(path):
        if piece not in poses or tool_a not in poses or tool_b not in poses:
            continue
        d = math.dist(poses[tool_a], poses[tool_b])
        if last is not None and poses[piece] != last[1]:
            if start is None:
                start = d
            worst = max(worst, abs(d - start))
            fastest = max(fastest, math.dist(poses[piece], last[1]) / (t - last[0]))
        last = (t, poses[piece])
    if start is None:
        sys.exit(f"{path}: {piece} never moved")
    print(f"{worst:.6f} {fastest:.4f}")


if __name__ == "__main__":
    main(*sys.argv[1:5])
