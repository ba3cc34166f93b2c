#!/usr/bin/env python3
"""Writes single_joint_shells.k, the shell deck of the paper's single joint (Section 4.2, Fig. 9):
two 1 mm steel sheets (2 mm Belytschko-Tsay shells, five integration points) overlapping by
30 mm, mid-surfaces 1 mm apart, 30 mm wide; the lower sheet's far edge (x = 0) pulled at
-10 mm/ms and the upper sheet's far edge (x = 90) at +10 mm/ms, the other directions of both
edges held; density 7.85e-3 g/mm^3, E = 210 GPa, yield 0.2 GPa, Et = 20 GPa (MAT_PLASTIC_KINEMATIC).
No joint: `jointgen add-bolt` puts the paper's rigid bolt at (45, 15, 0.5) (see README.md).
Units mm, ms, g, N, MPa.

Usage: make_shells.py > single_joint_shells.k
"""
H, T, W = 2.0, 1.0, 30.0
END, SPEED = 0.4, 10.0


def cards(ids):
    return ["".join(f"{n:10d}" for n in ids[r:r + 8]) for r in range(0, len(ids), 8)]


def deck():
    out = ["*KEYWORD", "*TITLE", "single joint: two 1 mm sheets for one rigid bolt (paper Section 4.2)",
           "*CONTROL_TERMINATION", f"{END:10.4g}", "*CONTROL_SHELL", f"{20.0:10.4g}{0:10d}{-1:10d}{1:10d}",
           "*CONTROL_TWOSCALE", "$#   tssfm     nsmax     nsfix      dist     msfac     msmax", f"{0.0:10.4g}{1000:10d}{0:10d}{0:10d}{0.5:10.4g}{0.05:10.4g}",
           "*DATABASE_GLSTAT", f"{0.005:10.4g}", "*DATABASE_BNDOUT", f"{0.005:10.4g}",
           "*DATABASE_BINARY_D3PLOT", f"{0.025:10.4g}", "*NODE"]
    sheets = [(1, 0.0, 0.0), (2, 30.0, T)]  # part, x0, z
    nx, ny = round(60 / H), round(W / H)
    node = lambda s, i, j: 1 + s * 10000 + j * (nx + 1) + i
    for s, (part, x0, z) in enumerate(sheets):
        for j in range(ny + 1):
            for i in range(nx + 1):
                out.append(f"{node(s, i, j):8d}{x0 + i * H:16.8g}{j * H:16.8g}{z:16.8g}")
    out.append("*ELEMENT_SHELL")
    for s, (part, x0, z) in enumerate(sheets):
        for j in range(ny):
            for i in range(nx):
                out.append(f"{1 + s * 10000 + j * nx + i:8d}{part:8d}{node(s, i, j):8d}{node(s, i + 1, j):8d}"
                           f"{node(s, i + 1, j + 1):8d}{node(s, i, j + 1):8d}")
    for part, title in ((1, "lower sheet"), (2, "upper sheet")):
        out += ["*PART", title, f"{part:10d}{1:10d}{1:10d}"]
    out += ["*SECTION_SHELL", f"{1:10d}{2:10d}{1.0:10.4g}{5:10d}", f"{T:10.4g}" * 4,
            "*MAT_PLASTIC_KINEMATIC", f"{1:10d}{7.85e-3:10.4g}{210000.0:10.6g}{0.3:10.4g}{200.0:10.6g}{20000.0:10.6g}{0.0:10.4g}"]
    for sid, s, i in ((1, 0, 0), (2, 1, nx)):
        out += ["*SET_NODE_LIST", f"{sid:10d}"] + cards([node(s, i, j) for j in range(ny + 1)])
    # Both far edges driven along x, held in y, z and the rotations (a grip).
    out += ["*BOUNDARY_SPC_SET", f"{1:10d}{0:10d}{0:10d}{1:10d}{1:10d}{1:10d}{1:10d}{1:10d}",
            "*BOUNDARY_SPC_SET", f"{2:10d}{0:10d}{0:10d}{1:10d}{1:10d}{1:10d}{1:10d}{1:10d}",
            "*BOUNDARY_PRESCRIBED_MOTION_SET", f"{1:10d}{1:10d}{0:10d}{1:10d}{-SPEED:10.4g}",
            "*BOUNDARY_PRESCRIBED_MOTION_SET", f"{2:10d}{1:10d}{0:10d}{1:10d}{SPEED:10.4g}",
            "*DEFINE_CURVE", f"{1:10d}", f"{0.0:20.6g}{0.0:20.6g}", f"{0.01:20.6g}{1.0:20.6g}", f"{10.0:20.6g}{1.0:20.6g}", "*END"]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    print(deck(), end="")
