#!/usr/bin/env python3
"""Writes tube_mesh.k: the square tube of this example, meshed in Belytschko-Lin-Tsay shells.

Mid-surface 40 x 40 mm, 150 mm long, 2 mm shells (20 per side, 75 along), node ids row by row
from the fixed end (z = 0) to the driven end (z = 150). A crush trigger near the driven end: the
walls are displaced along their normals by A sin(pi s / c) sin(pi d / H) for d = 150 - z < 2 H,
inwards on the walls normal to y and outwards on those normal to x (the symmetric folding mode),
with H = 0.99 t^(1/3) c^(2/3), the fold half-length of Wierzbicki and Abramowicz.

Run it from this folder: python3 make_tube.py   (plain Python 3, no packages)
"""
import math

SIDE, LENGTH, WALL, SIZE = 40.0, 150.0, 1.0, 2.0
AMPLITUDE = 0.1  # mm, a tenth of the wall
HALF_WAVE = 0.99 * WALL ** (1.0 / 3.0) * SIDE ** (2.0 / 3.0)


def ring_points(per_side):
    """Points around the square, counter-clockwise from (-c/2, -c/2): (x, y, s, wall, outward normal)."""
    h = SIDE / 2.0
    walls = [((-h, -h), (1, 0), (0, -1)), ((h, -h), (0, 1), (1, 0)),
             ((h, h), (-1, 0), (0, 1)), ((-h, h), (0, -1), (-1, 0))]
    points = []
    for wall, (start, along, normal) in enumerate(walls):
        for k in range(per_side):
            s = SIDE * k / per_side
            points.append((start[0] + along[0] * s, start[1] + along[1] * s, s, wall, normal))
    return points


def main():
    per_side = round(SIDE / SIZE)
    rows = round(LENGTH / SIZE)
    ring = ring_points(per_side)
    around = len(ring)
    lines = ["*KEYWORD", "$ Square tube mesh written by make_tube.py: do not edit, rerun the script.",
             f"$ {around * (rows + 1)} nodes, {around * rows} shells, trigger amplitude {AMPLITUDE} mm over "
             f"{2 * HALF_WAVE:.2f} mm at the driven end", "*NODE",
             "$#   nid               x               y               z      tc      rc"]
    for row in range(rows + 1):
        z = LENGTH * row / rows
        d = LENGTH - z
        for k, (x, y, s, wall, normal) in enumerate(ring):
            w = 0.0
            if d < 2.0 * HALF_WAVE:
                sign = -1.0 if wall % 2 == 0 else 1.0  # walls 0, 2 are normal to y
                w = sign * AMPLITUDE * math.sin(math.pi * s / SIDE) * math.sin(math.pi * d / HALF_WAVE)
            nid = row * around + k + 1
            lines.append(f"{nid:8d}{x + w * normal[0]:16.8f}{y + w * normal[1]:16.8f}{z:16.8f}       0       0")
    lines += ["*ELEMENT_SHELL", "$#   eid     pid      n1      n2      n3      n4"]
    for row in range(rows):
        for k in range(around):
            n1 = row * around + k + 1
            n2 = row * around + (k + 1) % around + 1
            lines.append(f"{row * around + k + 1:8d}{1:8d}{n1:8d}{n2:8d}{n2 + around:8d}{n1 + around:8d}")
    lines += ["*SET_NODE_LIST_TITLE", "fixed end (z = 0)", f"{1:10d}"]
    lines += node_list(range(1, around + 1))
    lines += ["*SET_NODE_LIST_TITLE", "driven end (z = 150)", f"{2:10d}"]
    lines += node_list(range(rows * around + 1, (rows + 1) * around + 1))
    lines.append("*END")
    with open("tube_mesh.k", "w") as out:
        out.write("\n".join(lines) + "\n")


def node_list(ids):
    ids = list(ids)
    return ["".join(f"{i:10d}" for i in ids[k:k + 8]) for k in range(0, len(ids), 8)]


if __name__ == "__main__":
    main()
