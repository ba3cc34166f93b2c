#!/usr/bin/env python3
"""Writes four_joints.k: a 24 x 24 mm plate of 1 mm shells (2 mm elements) with four blocks of
0.5 mm hexahedra (5 x 5 x 1 mm, 200 each) immersed in it, each its own meso domain coupled to the
plate; held at x = 0, pulled at x = 24 at 2 mm/ms (ramped over 2 microseconds) for 0.02 ms.
MAT_PLASTIC_KINEMATIC steel. The deck of the MPI tests: one process and two ranks must agree.

Usage: make_four_joints.py [--fine] [--fail] > four_joints.k
  --fine   blocks of 0.25 mm hexahedra (20 x 20 x 4, 1,600 each) and 0.1 ms: the speed-up study
  --fail   block 1's top starts down at 100 km/s: its hexahedra invert in the first steps
           (a meso domain that fails must stop every rank with its message)
"""
import argparse

N, CELL, T = 12, 2.0, 1.0           # plate cells per side, their size, thickness
CORNERS = [(3.3, 3.3), (15.7, 3.3), (3.3, 15.7), (15.7, 15.7)]


def deck(fine=False, fail=False):
    B, H = (20, 0.25) if fine else (10, 0.5)  # block cells per side and their size
    layers = round(T / H)
    out = ["*KEYWORD", "*TITLE", "four immersed blocks in a pulled plate (two-scale MPI test)",
           "*CONTROL_TERMINATION", f"{0.1 if fine else 0.02:10.4g}", "*CONTROL_SHELL", f"{20.0:10.4g}{0:10d}{-1:10d}{1:10d}",
           "*DATABASE_GLSTAT", f"{0.001:10.4g}", "*DATABASE_BNDOUT", f"{0.001:10.4g}", "*DATABASE_BINARY_D3PLOT", f"{0.01:10.4g}",
           "*NODE"]
    plate = lambda i, j: j * (N + 1) + i + 1
    for j in range(N + 1):
        for i in range(N + 1):
            out.append(f"{plate(i, j):8d}{i * CELL:16.8g}{j * CELL:16.8g}{0.0:16.8g}")
    block = lambda b, i, j, k: 10001 + 10000 * b + (k * (B + 1) + j) * (B + 1) + i
    for b, (x0, y0) in enumerate(CORNERS):
        for k in range(layers + 1):
            for j in range(B + 1):
                for i in range(B + 1):
                    out.append(f"{block(b, i, j, k):8d}{x0 + i * H:16.8g}{y0 + j * H:16.8g}{k * H - T / 2:16.8g}")
    out.append("*ELEMENT_SHELL")
    for j in range(N):
        for i in range(N):
            out.append(f"{j * N + i + 1:8d}{1:8d}{plate(i, j):8d}{plate(i + 1, j):8d}{plate(i + 1, j + 1):8d}{plate(i, j + 1):8d}")
    out.append("*ELEMENT_SOLID")
    eid = 1
    for b in range(len(CORNERS)):
        for k in range(layers):
            for j in range(B):
                for i in range(B):
                    c = [block(b, i, j, k), block(b, i + 1, j, k), block(b, i + 1, j + 1, k), block(b, i, j + 1, k)]
                    c += [block(b, i, j, k + 1), block(b, i + 1, j, k + 1), block(b, i + 1, j + 1, k + 1), block(b, i, j + 1, k + 1)]
                    out.append(f"{eid:8d}{b + 2:8d}" + "".join(f"{n:8d}" for n in c))
                    eid += 1
    if fail:
        out.append("*INITIAL_VELOCITY_NODE")
        out += [f"{block(0, i, j, layers):10d}{0.0:10.4g}{0.0:10.4g}{-1e5:10.4g}" for j in range(B + 1) for i in range(B + 1)]
    out += ["*PART", "plate", f"{1:10d}{1:10d}{1:10d}", "*SECTION_SHELL", f"{1:10d}{2:10d}{1.0:10.4g}{3:10d}", f"{T:10.4g}" * 4]
    out += ["*SECTION_SOLID", f"{2:10d}{1:10d}"]
    for b in range(len(CORNERS)):
        out += ["*PART", f"block {b + 1}", f"{b + 2:10d}{2:10d}{1:10d}"]
    out += ["*MAT_PLASTIC_KINEMATIC", f"{1:10d}{7.85e-3:10.4g}{210000.0:10.6g}{0.3:10.4g}{300.0:10.6g}{1000.0:10.6g}{0.0:10.4g}"]
    out += ["*SET_PART_LIST", f"{100:10d}", f"{1:10d}"]
    for b in range(len(CORNERS)):
        out += ["*SET_PART_LIST", f"{b + 1:10d}", f"{b + 2:10d}", "*TWOSCALE_MESO_DOMAIN", f"{b + 1:10d}{b + 1:10d}",
                "*TWOSCALE_COUPLING_SHELL", f"{b + 1:10d}{b + 1:10d}{100:10d}{0:10d}"]
    for sid, i in ((1, 0), (2, N)):
        ids = [plate(i, j) for j in range(N + 1)]
        out += ["*SET_NODE_LIST", f"{sid:10d}"] + ["".join(f"{n:10d}" for n in ids[r:r + 8]) for r in range(0, len(ids), 8)]
    out += ["*BOUNDARY_SPC_SET", f"{1:10d}{0:10d}{1:10d}{1:10d}{1:10d}{1:10d}{1:10d}{1:10d}",
            "*BOUNDARY_PRESCRIBED_MOTION_SET", f"{2:10d}{1:10d}{0:10d}{1:10d}{2.0:10.4g}",
            "*DEFINE_CURVE", f"{1:10d}", f"{0.0:20.6g}{0.0:20.6g}", f"{0.002:20.6g}{1.0:20.6g}", f"{1.0:20.6g}{1.0:20.6g}", "*END"]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fine", action="store_true", help="0.25 mm blocks, 0.1 ms (the speed-up study)")
    parser.add_argument("--fail", action="store_true", help="block 1 thrown apart at the start")
    args = parser.parse_args()
    print(deck(args.fine, args.fail), end="")
