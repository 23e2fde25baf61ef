#!/usr/bin/env python3
"""Writes flanged_hex.obj: a hexagonal boss on a square flange, a part for scenes/mesh_part.yaml.

The part's origin is the middle of the flange's underside, z up, in metres (as a CAD part's).
Flange 60 x 60 x 10 mm; boss a regular hexagonal prism of circumradius 22 mm (38.1 mm across
its flats, a corner along +x) from the flange's top to 40 mm. Every triangle is wound
counter-clockwise seen from outside, and every edge is shared by two triangles (a closed
surface, as centric's mass properties need). Run: python3 make_flanged_hex.py > flanged_hex.obj
"""
import math

FLANGE = 0.06     # [m] side of the square flange
THICK = 0.01      # [m] flange thickness
RADIUS = 0.022    # [m] the hexagon's circumradius
TOP = 0.04        # [m] height of the boss's top face

vertices = []
triangles = []


def vertex(x, y, z):
    vertices.append((x, y, z))
    return len(vertices) - 1


def facing(a, b, c, outward):
    """The triangle a-b-c wound so that its normal points along `outward`."""
    pa, pb, pc = vertices[a], vertices[b], vertices[c]
    u = [pb[i] - pa[i] for i in range(3)]
    v = [pc[i] - pa[i] for i in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    triangles.append((a, b, c) if sum(n[i] * outward[i] for i in range(3)) > 0 else (a, c, b))


h = FLANGE / 2
corners = [(h, h), (-h, h), (-h, -h), (h, -h)]  # counter-clockwise from +x+y
bottom = [vertex(x, y, 0.0) for x, y in corners]
flange_top = [vertex(x, y, THICK) for x, y in corners]
angles = [math.radians(60 * k) for k in range(6)]
ring_low = [vertex(RADIUS * math.cos(a), RADIUS * math.sin(a), THICK) for a in angles]
ring_high = [vertex(RADIUS * math.cos(a), RADIUS * math.sin(a), TOP) for a in angles]
centre_top = vertex(0.0, 0.0, TOP)

up, down = (0, 0, 1), (0, 0, -1)
facing(bottom[0], bottom[1], bottom[2], down)
facing(bottom[0], bottom[2], bottom[3], down)
for i in range(4):  # the flange's sides
    j = (i + 1) % 4
    mid = ((corners[i][0] + corners[j][0]) / 2, (corners[i][1] + corners[j][1]) / 2, 0)
    facing(bottom[i], bottom[j], flange_top[j], mid)
    facing(bottom[i], flange_top[j], flange_top[i], mid)
for i in range(6):  # the boss's sides and top
    j = (i + 1) % 6
    a = angles[i] + math.radians(30)  # the middle of the side
    out = (math.cos(a), math.sin(a), 0)
    facing(ring_low[i], ring_low[j], ring_high[j], out)
    facing(ring_low[i], ring_high[j], ring_high[i], out)
    facing(centre_top, ring_high[i], ring_high[j], up)

# The flange's top around the boss: the square's and the hexagon's corners zipped by angle.
def angle_of(index):
    x, y, _ = vertices[index]
    return math.atan2(y, x) % (2 * math.pi)

outer = sorted(flange_top, key=angle_of)
inner = sorted(ring_low, key=angle_of)
i = j = 0
while i < len(outer) or j < len(inner):
    o0, o1 = outer[i % 4], outer[(i + 1) % 4]
    n0, n1 = inner[j % 6], inner[(j + 1) % 6]
    next_outer = angle_of(o1) + (2 * math.pi if i + 1 >= 4 else 0)
    next_inner = angle_of(n1) + (2 * math.pi if j + 1 >= 6 else 0)
    if j >= len(inner) or (i < len(outer) and next_outer <= next_inner):
        facing(o0, o1, n0, up)
        i += 1
    else:
        facing(o0, n1, n0, up)
        j += 1

print("# flanged_hex.obj: written by make_flanged_hex.py (centric); metres, z up")
for x, y, z in vertices:
    print(f"v {x!r} {y!r} {z!r}")
for a, b, c in triangles:
    print(f"f {a + 1} {b + 1} {c + 1}")
