#!/usr/bin/env python3
"""Writes the shell decks of the three coupon tests connection engineers run on a joint, each
two 1 mm steel sheets (2 mm Belytschko-Tsay shells, five integration points) with no joint yet:
`jointgen add-bolt|add-screw|add-weld DECK --at SITE` puts one at the coupon's site (README.md).

  lap_shear.k      the single joint's lap (examples/single_joint): strips 60 x 30 mm overlapping
                   by 30 mm, mid-surfaces 1 mm apart; the far edges pulled apart along the lap
                   (x), site (45, 15, 0.5);
  cross_tension.k  two 50 x 40 mm strips crossed at right angles (ISO 14272 style, gripped
                   25 mm from the joint), the upper along x, the lower along y; the upper's two
                   ends pulled up (+z), the lower's two ends down (-z), site (0, 0, 0.5);
  coach_peel.k     two L-shaped strips 30 mm wide (ISO 14270 style), flanges 30 mm long lying
                   on each other, legs 25 mm long bent at a right angle away from each other;
                   the legs' ends pulled apart (+z and -z), site (15, 15, 0.5).

Each gripped edge moves at 10 mm/ms in the pull direction (20 mm/ms between the grips), its other
translations and its rotations held; the speed ramps up over the first 0.05 ms (a quarter of the
cross-tension strips' first bending period, so that the start does not ring). Material as the
single joint: density 7.85e-3 g/mm^3, E = 210 GPa, yield 0.2 GPa, Et = 20 GPa
(MAT_PLASTIC_KINEMATIC). Units mm, ms, g, N, MPa.

Usage: make_coupons.py COUPON > COUPON.k   (COUPON: lap_shear, cross_tension or coach_peel)
"""
import sys

H, T, SPEED, RAMP = 2.0, 1.0, 10.0, 0.05
# Termination times: each coupon runs well past the failure of all three joint families (lap
# shear to 7.5 mm of separation: the single joint's bolt, the same lap, fails by 5.4 mm at coarse).
END = {"lap_shear": 0.4, "cross_tension": 0.6, "coach_peel": 0.6}


def line(a, b):
    """Points from a to b (both included) at the element size H."""
    n = round(max(abs(b[k] - a[k]) for k in range(3)) / H)
    return [tuple(a[k] + (b[k] - a[k]) * i / n for k in range(3)) for i in range(n + 1)]


def path(*corners):
    points = [corners[0]]
    for a, b in zip(corners, corners[1:]):
        points += line(a, b)[1:]
    return points


def coupon(name):
    """(sheets, site): each sheet (the lower first) a path of points along its length, the unit
    vector across its width, its width, and the pull direction of each of its two ends (None at a
    free end)."""
    if name == "lap_shear":
        return [(path((0, 0, 0), (60, 0, 0)), (0, 1, 0), 30.0, ((-1, 0, 0), None)),
                (path((30, 0, T), (90, 0, T)), (0, 1, 0), 30.0, (None, (1, 0, 0)))], (45, 15, 0.5)
    if name == "cross_tension":
        return [(path((0, -25, 0), (0, 25, 0)), (1, 0, 0), 40.0, ((0, 0, -1), (0, 0, -1))),
                (path((-25, 0, T), (25, 0, T)), (0, 1, 0), 40.0, ((0, 0, 1), (0, 0, 1)))], (0, 0, 0.5)
    if name == "coach_peel":
        return [(path((0, 0, -25), (0, 0, 0), (30, 0, 0)), (0, 1, 0), 30.0, ((0, 0, -1), None)),
                (path((0, 0, 26), (0, 0, T), (30, 0, T)), (0, 1, 0), 30.0, ((0, 0, 1), None))], (15, 15, 0.5)
    sys.exit(f"make_coupons.py: unknown coupon '{name}' (lap_shear, cross_tension or coach_peel)")


def grips(name):
    """The gripped ends in set-id order: (set id, sheet index (0 the lower), end (0 or 1), pull)."""
    found = []
    for s, (_, _, _, ends) in enumerate(coupon(name)[0]):
        found += [(s, end, pull) for end, pull in enumerate(ends) if pull]
    return [(sid, *g) for sid, g in enumerate(found, start=1)]


def cards(ids):
    return ["".join(f"{n:10d}" for n in ids[r:r + 8]) for r in range(0, len(ids), 8)]


def deck(name):
    sheets, _ = coupon(name)
    out = ["*KEYWORD", "*TITLE", f"{name.replace('_', ' ')} coupon: two 1 mm sheets for one joint",
           "*CONTROL_TERMINATION", f"{END[name]:10.4g}", "*CONTROL_SHELL", f"{20.0:10.4g}{0:10d}{-1:10d}{1:10d}",
           "*CONTROL_TWOSCALE", "$#   tssfm     nsmax     nsfix      dist     msfac     msmax", f"{0.0:10.4g}{1000:10d}{0:10d}{0:10d}{0.5:10.4g}{0.05:10.4g}",
           "*DATABASE_GLSTAT", f"{0.005:10.4g}", "*DATABASE_BNDOUT", f"{0.005:10.4g}",
           "*DATABASE_BINARY_D3PLOT", f"{0.025:10.4g}", "*NODE"]
    node = lambda s, i, j, n: 1 + s * 10000 + j * n + i
    shells, edges = [], {}
    for s, (points, across, width, _) in enumerate(sheets):
        n, m = len(points), round(width / H)
        for j in range(m + 1):
            for i, p in enumerate(points):
                xyz = [p[k] + (j * H - 0.5 * width * (name == "cross_tension")) * across[k] for k in range(3)]
                out.append(f"{node(s, i, j, n):8d}" + "".join(f"{c:16.8g}" for c in xyz))
        for j in range(m):
            for i in range(n - 1):
                shells.append(f"{1 + s * 10000 + j * (n - 1) + i:8d}{s + 1:8d}{node(s, i, j, n):8d}{node(s, i + 1, j, n):8d}"
                              f"{node(s, i + 1, j + 1, n):8d}{node(s, i, j + 1, n):8d}")
        for end, i in ((0, 0), (1, n - 1)):
            edges[s, end] = [node(s, i, j, n) for j in range(m + 1)]
    out += ["*ELEMENT_SHELL"] + shells
    for part, title in ((1, "lower sheet"), (2, "upper sheet")):
        out += ["*PART", title, f"{part:10d}{1:10d}{1:10d}"]
    out += ["*SECTION_SHELL", f"{1:10d}{2:10d}{1.0:10.4g}{5:10d}", f"{T:10.4g}" * 4,
            "*MAT_PLASTIC_KINEMATIC", f"{1:10d}{7.85e-3:10.4g}{210000.0:10.6g}{0.3:10.4g}{200.0:10.6g}{20000.0:10.6g}{0.0:10.4g}"]
    # Each grip: its set driven along the pull, every other translation and the rotations held.
    for sid, s, end, pull in grips(name):
        dof = [k for k in range(3) if pull[k]][0]
        held = [0 if k == dof else 1 for k in range(3)] + [1, 1, 1]
        out += ["*SET_NODE_LIST", f"{sid:10d}"] + cards(edges[s, end])
        out += ["*BOUNDARY_SPC_SET", f"{sid:10d}{0:10d}" + "".join(f"{h:10d}" for h in held),
                "*BOUNDARY_PRESCRIBED_MOTION_SET", f"{sid:10d}{dof + 1:10d}{0:10d}{1:10d}{SPEED * pull[dof]:10.4g}"]
    out += ["*DEFINE_CURVE", f"{1:10d}", f"{0.0:20.6g}{0.0:20.6g}", f"{RAMP:20.6g}{1.0:20.6g}", f"{10.0:20.6g}{1.0:20.6g}", "*END"]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    print(deck(sys.argv[1]), end="")
