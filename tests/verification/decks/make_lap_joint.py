#!/usr/bin/env python3
"""Writes lap_joint.k: two 1 mm steel sheets (2 mm shells) overlapping by 24 mm, mid-surfaces 1 mm
apart, the lower held at x = 0, the upper pulled at x = 60 at 10 mm/ms (ramped over 0.01 ms);
no joint yet: jointgen adds it at (30, 12, 0.5). MAT_PLASTIC_KINEMATIC with the paper's joint
material (Section 4.2: yield 200 MPa, Et 20 GPa). Units mm, ms, g, N, MPa.

Usage: make_lap_joint.py > lap_joint.k
"""
H, T = 2.0, 1.0


def deck():
    out = ["*KEYWORD", "*TITLE", "lap joint of two sheets, for jointgen", "*CONTROL_TERMINATION", f"{0.05:10.4g}",
           "*CONTROL_SHELL", f"{20.0:10.4g}{0:10d}{-1:10d}{1:10d}",
           "*DATABASE_GLSTAT", f"{0.005:10.4g}", "*DATABASE_BNDOUT", f"{0.005:10.4g}", "*NODE"]
    sheets = [(1, 0.0, 0.0), (2, 18.0, T)]  # part, x0, z
    nx, ny = round(42 / H), round(24 / H)
    node = lambda s, i, j: 1 + s * 10000 + j * (nx + 1) + i
    for s, (part, x0, z) in enumerate(sheets):
        for j in range(ny + 1):
            for i in range(nx + 1):
                out.append(f"{node(s, i, j):8d}{x0 + i * H:16.8g}{j * H:16.8g}{z:16.8g}")
    out.append("*ELEMENT_SHELL")
    for s, (part, x0, z) in enumerate(sheets):
        for j in range(ny):
            for i in range(nx):
                eid = 1 + s * 10000 + j * nx + i
                out.append(f"{eid:8d}{part:8d}{node(s, i, j):8d}{node(s, i + 1, j):8d}{node(s, i + 1, j + 1):8d}{node(s, i, j + 1):8d}")
    for part in (1, 2):
        out += ["*PART", f"sheet {part}", f"{part:10d}{1:10d}{1:10d}"]
    out += ["*SECTION_SHELL", f"{1:10d}{2:10d}{1.0:10.4g}{5:10d}", f"{T:10.4g}" * 4,
            "*MAT_PLASTIC_KINEMATIC", f"{1:10d}{7.85e-3:10.4g}{210000.0:10.6g}{0.3:10.4g}{200.0:10.6g}{20000.0:10.6g}{0.0:10.4g}"]
    for sid, s, i in ((1, 0, 0), (2, 1, nx)):
        ids = [node(s, i, j) for j in range(ny + 1)]
        out += ["*SET_NODE_LIST", f"{sid:10d}"] + ["".join(f"{n:10d}" for n in ids[r:r + 8]) for r in range(0, len(ids), 8)]
    out += ["*BOUNDARY_SPC_SET", f"{1:10d}{0:10d}{1:10d}{1:10d}{1:10d}{1:10d}{1:10d}{1:10d}",
            "*BOUNDARY_PRESCRIBED_MOTION_SET", f"{2:10d}{1:10d}{0:10d}{1:10d}{10.0:10.4g}",
            "*DEFINE_CURVE", f"{1:10d}", f"{0.0:20.6g}{0.0:20.6g}", f"{0.01:20.6g}{1.0:20.6g}", f"{1.0:20.6g}{1.0:20.6g}", "*END"]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    print(deck(), end="")
