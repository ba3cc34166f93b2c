#!/usr/bin/env python3
"""Writes tube_mesh.k: the crash tube of this example, two hat sections whose flanges overlap,
meshed in 2.5 mm Belytschko-Lin-Tsay shells.

Cross-section (x across, y up, the tube along z from the fixed end z = 0 to the driven end
z = 150): the upper hat (part 1) has its flanges at y = 0 (|x| from 20 to 40), its walls at
x = +-20 up to its top at y = 20; the lower hat (part 2) is its mirror with the flanges at
y = -1 (mid-surfaces 1 mm apart: the two 1 mm sheets touch) and its bottom at y = -21. The joints
go in the flange pairs at x = -30 (joints 1-5) and x = +30 (1'-5'), z = 25, 50, 75, 100, 125
(joints.csv). A crush trigger at the driven end: the hats' tops and bottoms dented inwards and
their walls outwards by A sin(pi s / b) sin(pi d / H) over d = 150 - z < 2 H (s along the face of
width b, H = 0.99 t^(1/3) b^(2/3), the fold half-length of Wierzbicki and Abramowicz), so that the
folds start there.

Run it from this folder: python3 make_tube.py   (plain Python 3, no packages)
"""
import math

LENGTH, SIZE, WALL, AMPLITUDE = 150.0, 2.5, 1.0, 0.1
HALF, DEPTH, FLANGE = 20.0, 20.0, 20.0  # half width of the hat, its depth, its flange width


def profile(sign, base):
    """The hat's mid-line as segments (start, end, dented face?): flange, wall, top, wall, flange."""
    y0, y1 = base, base + sign * DEPTH
    points = [(-HALF - FLANGE, y0), (-HALF, y0), (-HALF, y1), (HALF, y1), (HALF, y0), (HALF + FLANGE, y0)]
    faces = [None, "wall", "top", "wall", None]
    return list(zip(points, points[1:], faces))


def dent(face, s, width, z):
    d = LENGTH - z
    half_wave = 0.99 * WALL ** (1.0 / 3.0) * width ** (2.0 / 3.0)
    if face is None or d >= 2.0 * half_wave:
        return 0.0
    return AMPLITUDE * math.sin(math.pi * s / width) * math.sin(math.pi * d / half_wave)


def main():
    rows = round(LENGTH / SIZE)
    lines = ["*KEYWORD", "$ Crash tube mesh written by make_tube.py: do not edit, rerun the script.", "*NODE",
             "$#   nid               x               y               z      tc      rc"]
    shells, node_at, next_node, ends = [], {}, 1, {0: [], rows: []}
    for part, sign, base in ((1, 1.0, 0.0), (2, -1.0, -WALL)):
        for (a, b, face) in profile(sign, base):
            length = math.hypot(b[0] - a[0], b[1] - a[1])
            n = round(length / SIZE)
            # The dent: tops inwards (towards the tube's axis), walls outwards.
            inward = (0.0, -sign) if face == "top" else ((1.0 if a[0] > 0 else -1.0), 0.0)
            grid = {}
            for row in range(rows + 1):
                z = LENGTH * row / rows
                for k in range(n + 1):
                    u = k / n
                    x, y = a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])
                    w = dent(face, u * length, length, z) if 0 < k < n else 0.0
                    key = (round(x, 6), round(y, 6), row)
                    if key not in node_at:
                        node_at[key] = next_node
                        lines.append(f"{next_node:8d}{x + w * inward[0]:16.8f}{y + w * inward[1]:16.8f}{z:16.8f}       0       0")
                        if row in ends:
                            ends[row].append(next_node)
                        next_node += 1
                    grid[k, row] = node_at[key]
            for row in range(rows):
                for k in range(n):
                    shells.append((part, grid[k, row], grid[k + 1, row], grid[k + 1, row + 1], grid[k, row + 1]))
    lines += ["*ELEMENT_SHELL", "$#   eid     pid      n1      n2      n3      n4"]
    lines += [f"{e + 1:8d}{p:8d}{n1:8d}{n2:8d}{n3:8d}{n4:8d}" for e, (p, n1, n2, n3, n4) in enumerate(shells)]
    lines += ["*SET_NODE_LIST_TITLE", "fixed end (z = 0)", f"{1:10d}"] + node_list(ends[0])
    lines += ["*SET_NODE_LIST_TITLE", f"driven end (z = {LENGTH:g})", f"{2:10d}"] + node_list(ends[rows])
    lines.append("*END")
    with open("tube_mesh.k", "w") as out:
        out.write("\n".join(lines) + "\n")


def node_list(ids):
    return ["".join(f"{i:10d}" for i in ids[k:k + 8]) for k in range(0, len(ids), 8)]


if __name__ == "__main__":
    main()
