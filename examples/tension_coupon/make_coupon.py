#!/usr/bin/env python3
"""Writes the paper's tension coupon (Section 4.1): single_scale.k or, with --two-scale, two_scale.k.

24 x 8 x 4 mm steel coupon (density 7.85e-3 g/mm^3, E = 210 GPa, yield 1 GPa, Et = 1 GPa),
pulled at 20 mm/ms at both ends. The centre 8 mm are MC-SPG particles (FS = 0.5), the rest
one-point hexahedra; both share the nodes of one 0.5 mm mesh. The width narrows by 1 % towards
the middle of the SPG zone, the neck's trigger. Units: mm, ms, g, N, MPa.

Two-scale: the same solid and SPG mesh for the centre 12 mm only, a meso domain
(*TWOSCALE_MESO_DOMAIN), and 4 mm thick shells of 1 mm (BT, 5 points through the thickness)
for the outer 6 mm at each end, pulled the same way; the meso model's cut ends are coupled to
the shells' edges (*TWOSCALE_COUPLING_SHELL, points found automatically).

Usage: make_coupon.py [--spacing H] [--perturb F] [--two-scale] > single_scale.k
(--perturb F moves every node of the SPG zone by up to F times the spacing in each direction,
from a fixed seed: the stability check of a disordered particle cloud)
"""
import argparse
import math
import random

LENGTH, WIDTH, THICKNESS, SPG_LENGTH = 24.0, 8.0, 4.0, 8.0
# The neck's trigger: the width reduced by this fraction at x = 0, smoothly (cos^2) to nothing at
# the SPG zone's ends. A perfect bar localises wherever round-off or a discretisation boundary
# weakens it first; a tension test's gauge section is where a coupon is meant to neck.
TRIGGER = 0.01
MESO_LENGTH, SHELL_SIZE = 12.0, 1.0  # two-scale: the meso model's length, the shells' element size


def deck(h, perturb=0.0, two_scale=False):
    solid_length = MESO_LENGTH if two_scale else LENGTH
    nx, ny, nz = round(solid_length / h), round(WIDTH / h), round(THICKNESS / h)
    shift = random.Random(2024)
    node = lambda i, j, k: (k * (ny + 1) + j) * (nx + 1) + i + 1
    title = ("two-scale tension coupon: meso solids and MC-SPG in the centre, shells outside" if two_scale
             else "single-scale tension coupon: MC-SPG centre, hexahedra outside")
    out = ["*KEYWORD", "*TITLE", title,
           "*CONTROL_TERMINATION", f"{0.3:10.4g}", "*CONTROL_TIMESTEP", f"{0.0:10.4g}{0.9:10.4g}",
           "*DATABASE_GLSTAT", f"{0.002:10.4g}", "*DATABASE_BNDOUT", f"{0.002:10.4g}",
           "*DATABASE_BINARY_D3PLOT", f"{0.02:10.4g}", "*NODE"]
    for k in range(nz + 1):
        for j in range(ny + 1):
            for i in range(nx + 1):
                x, y, z = i * h - solid_length / 2, j * h - WIDTH / 2, k * h - THICKNESS / 2
                if abs(x) < SPG_LENGTH / 2:
                    y *= 1.0 - TRIGGER * math.cos(math.pi * x / SPG_LENGTH) ** 2
                if perturb > 0.0 and abs(x) <= SPG_LENGTH / 2:
                    x, y, z = (c + perturb * h * shift.uniform(-1.0, 1.0) for c in (x, y, z))
                out.append(f"{node(i, j, k):8d}{x:16.8g}{y:16.8g}{z:16.8g}")
    if two_scale:  # the shells' nodes: two strips at z = 0 from the ends to the meso model's ends
        ms, my = round((LENGTH - MESO_LENGTH) / 2 / SHELL_SIZE), round(WIDTH / SHELL_SIZE)
        shell_node = lambda side, i, j: 100001 + side * (ms + 1) * (my + 1) + j * (ms + 1) + i
        for side, x0 in ((0, -LENGTH / 2), (1, MESO_LENGTH / 2)):
            for j in range(my + 1):
                for i in range(ms + 1):
                    out.append(f"{shell_node(side, i, j):8d}{x0 + i * SHELL_SIZE:16.8g}{j * SHELL_SIZE - WIDTH / 2:16.8g}{0.0:16.8g}")
        out.append("*ELEMENT_SHELL")
        eid = 100001
        for side in (0, 1):
            for j in range(my):
                for i in range(ms):
                    corners = [shell_node(side, i, j), shell_node(side, i + 1, j), shell_node(side, i + 1, j + 1), shell_node(side, i, j + 1)]
                    out.append(f"{eid:8d}{3:8d}" + "".join(f"{c:8d}" for c in corners))
                    eid += 1
    out.append("*ELEMENT_SOLID")
    eid = 1
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                centre = (i + 0.5) * h - solid_length / 2
                pid = 2 if abs(centre) < SPG_LENGTH / 2 else 1
                corners = [node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k)]
                corners += [node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)]
                out.append(f"{eid:8d}{pid:8d}" + "".join(f"{c:8d}" for c in corners))
                eid += 1
    out += ["*PART", "hexahedra outside", f"{1:10d}{1:10d}{1:10d}",
            "*PART", "MC-SPG centre", f"{2:10d}{2:10d}{1:10d}",
            "*SECTION_SOLID", f"{1:10d}{1:10d}",
            "*SECTION_SOLID_SPG", f"{2:10d}{47:10d}",
            "$       DX        DY        DZ   ISPLINE    KERNEL       -      SMSTEP",
            f"{1.5:10.4g}{1.5:10.4g}{1.5:10.4g}{0:10d}{0:10d}{0.0:10.4g}{15:10d}",
            "$     IDAM        FS   STRETCH       ITB",
            f"{1:10d}{0.5:10.4g}{0.0:10.4g}{3:10d}",
            "*MAT_PLASTIC_KINEMATIC", f"{1:10d}{7.85e-3:10.4g}{210000.0:10.6g}{0.3:10.4g}{1000.0:10.6g}{1000.0:10.6g}{1.0:10.4g}"]
    for sid, i in ((1, 0), (2, nx)):  # the driven ends: the end faces, or the shells' end edges
        out += ["*SET_NODE_LIST", f"{sid:10d}"]
        if two_scale:
            ids = [shell_node(sid - 1, 0 if sid == 1 else ms, j) for j in range(my + 1)]
        else:
            ids = [node(i, j, k) for k in range(nz + 1) for j in range(ny + 1)]
        out += ["".join(f"{n:10d}" for n in ids[r:r + 8]) for r in range(0, len(ids), 8)]
    if two_scale:
        out += ["*PART", "shells outside", f"{3:10d}{3:10d}{1:10d}",
                "*SECTION_SHELL", f"{3:10d}{2:10d}{1.0:10.4g}{5:10d}", f"{THICKNESS:10.4g}" * 4,
                "$   WRPANG     ESORT     IRNXX    ISTUPD",
                "*CONTROL_SHELL", f"{20.0:10.4g}{0:10d}{-1:10d}{1:10d}",
                "*SET_PART_LIST", f"{1:10d}", f"{1:10d}{2:10d}",
                "*SET_PART_LIST", f"{3:10d}", f"{3:10d}",
                "$      DID      PSID",
                "*TWOSCALE_MESO_DOMAIN", f"{1:10d}{1:10d}",
                "$      CID       DID      SSID      NSID       TOL      IROT      ITHK",
                "*TWOSCALE_COUPLING_SHELL", f"{1:10d}{1:10d}{3:10d}{0:10d}{0.0:10.4g}{1:10d}{1:10d}"]
    out += ["*BOUNDARY_PRESCRIBED_MOTION_SET", f"{1:10d}{1:10d}{0:10d}{1:10d}{-1.0:10.4g}",
            "*BOUNDARY_PRESCRIBED_MOTION_SET", f"{2:10d}{1:10d}{0:10d}{1:10d}{1.0:10.4g}",
            # 20 mm/ms at each end, reached over the first 0.01 ms: a sudden start from rest costs
            # an O(dt) energy error that the still small external work does not dilute.
            "*DEFINE_CURVE", f"{1:10d}", f"{0.0:20.6g}{0.0:20.6g}", f"{0.01:20.6g}{20.0:20.6g}", f"{1.0:20.6g}{20.0:20.6g}",
            "*END"]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--spacing", type=float, default=0.5, help="mesh spacing in mm (default 0.5)")
    parser.add_argument("--perturb", type=float, default=0.0, help="SPG nodes moved by up to this times the spacing")
    parser.add_argument("--two-scale", action="store_true", help="shells outside, the centre a meso domain (two_scale.k)")
    args = parser.parse_args()
    print(deck(args.spacing, args.perturb, args.two_scale), end="")
