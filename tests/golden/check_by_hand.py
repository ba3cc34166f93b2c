#!/usr/bin/env python3
"""Checks the lap_plates golden joints against numbers worked out by hand from the golden
database (tests/golden/database, 1 mm spacing) and jointgen's documented rules, not from
jointgen's output:

  - ids (jointgen/README.md): joint 1's nodes and elements start right above the user deck's
    largest, each joint's range follows the one before, and a range holds exactly the joint's
    nodes and elements;
  - node and element counts of the bolt and the screw from the ring formula: a sheet's ring has
    N = 4 max(2, round(pi/2 r_round / h)) nodes round every circle (r_round the SPG radius),
    round((r_out - r_in) / h) elements across each ring and round(t / h) through the thickness;
    the rigid shank is a ring too (radii 0.4, 0.7 and 1 of the shank's, r_round 0.7 of it);
  - the sheets' contact (jointgen/README.md): one *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE per joint
    between the part sets of its two sheets' meso parts (a weld's nugget in neither), with the
    entry's friction 0.2;
  - volumes and masses from the geometry: each meso part's volume is its annulus (or the weld's
    nugget disc through both sheets) times t, times N sin(2 pi / N) / (2 pi): the ring's
    circles are N-gons through nodes on the circle; the rigid bolt's mass is its density times
    its shank's ring.

Usage: check_by_hand.py GOLDEN_DIR   (tests/golden; exit 1 naming what differs)
"""
import math
import sys

H, T = 1.0, 1.0  # the golden database's spacing; the lap plates' thickness (make_decks.py)
DENSITY = 7.85e-3


def lround(x):
    """C's lround (halves away from zero), as jointgen rounds."""
    return int(math.floor(x + 0.5))


def read(path):
    """Nodes {id: xyz}, solids [(eid, pid, [8 node ids])], shells [eid], parts {title: pid} of a keyword file."""
    nodes, solids, shells, parts = {}, [], [], {}
    block, lines = None, open(path).read().splitlines()
    for i, text in enumerate(lines):
        if text.startswith("*"):
            block = text[1:].strip().upper()
            if block == "PART":
                parts[lines[i + 1].strip()] = int(lines[i + 2][:10])
            continue
        if text.startswith("$") or not text.strip():
            continue
        if block == "NODE":
            nodes[int(text[:8])] = tuple(float(text[8 + 16 * k:24 + 16 * k]) for k in range(3))
        elif block == "ELEMENT_SOLID":
            f = [int(text[8 * k:8 * k + 8]) for k in range(10)]
            solids.append((f[0], f[1], f[2:]))
        elif block == "ELEMENT_SHELL":
            shells.append(int(text[:8]))
    return nodes, solids, shells, parts


def hex_volume(x):
    """Volume of a hexahedron with planar faces: six tetrahedra about its 1-7 diagonal."""
    def tet(a, b, c, d):
        u, v, w = ([x[k][j] - x[a][j] for j in range(3)] for k in (b, c, d))
        return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0
    return sum(tet(0, b, c, 6) for b, c in ((1, 2), (2, 3), (3, 7), (7, 4), (4, 5), (5, 1)))


def polygon(n):
    """Area of an n-gon inscribed in a circle over the circle's."""
    return n * math.sin(2.0 * math.pi / n) / (2.0 * math.pi)


def ring(r_in, r_mid, r_out, r_round, thickness):
    """(nodes, hexahedra, N) of a hole-and-two-rings mesh by the formula."""
    n = 4 * max(2, lround(0.5 * math.pi * r_round / H))
    across = lround((r_mid - r_in) / H) + lround((r_out - r_mid) / H)
    through = max(1, lround(thickness / H))
    return n * (across + 1) * (through + 1), n * across * through, n


def main():
    golden = sys.argv[1]
    problems = []

    def expect(what, got, want, rel=0.0):
        if abs(got - want) > rel * abs(want):
            problems.append(f"{what}: {got:.9g}, by hand {want:.9g}")

    user_nodes, _, user_shells, _ = read(f"{golden}/lap_plates/lap_plates.k")
    joints = [read(f"{golden}/lap_plates/expected/lap_plates_joined.joints/joint_{k}.k") for k in (1, 2, 3)]
    # Ids: contiguous blocks from the first free ones above the user deck's.
    next_node, next_element = max(user_nodes) + 1, max(user_shells) + 1
    for k, (nodes, solids, _, _) in enumerate(joints, start=1):
        expect(f"joint {k}: first node id", min(nodes), next_node)
        expect(f"joint {k}: first element id", min(e for e, _, _ in solids), next_element)
        expect(f"joint {k}: node ids contiguous", max(nodes) - min(nodes) + 1, len(nodes))
        next_node, next_element = max(nodes) + 1, max(e for e, _, _ in solids) + 1

    def volumes(joint):
        nodes, solids, _, parts = joint
        by_pid = {}
        for _, pid, corners in solids:
            by_pid[pid] = by_pid.get(pid, 0.0) + hex_volume([nodes[c] for c in corners])
        return {title: by_pid.get(pid, 0.0) for title, pid in parts.items()}

    # Joint 1, bolt-M6: hole 6.6, SPG 6.5, solid 9.5; shank 6.0 from the head's outer face (4 mm
    # below the lower sheet's face at -0.5) to the nut's (5.2 mm above the upper face at 1.5).
    sheet_nodes, sheet_hexes, n = ring(3.3, 6.5, 9.5, 6.5, T)
    shank_length = (1.5 + 5.2) - (-0.5 - 4.0)
    shank_nodes, shank_hexes, n_shank = ring(1.2, 2.1, 3.0, 2.1, shank_length)
    expect("bolt: nodes", len(joints[0][0]), 2 * sheet_nodes + shank_nodes)
    expect("bolt: hexahedra", len(joints[0][1]), 2 * sheet_hexes + shank_hexes)
    v = volumes(joints[0])
    for sheet in (1, 2):
        expect(f"bolt: sheet {sheet} SPG ring volume", v[f"bolt-M6 joint 1, sheet {sheet} (part {sheet}), MC-SPG ring"],
               polygon(n) * math.pi * (6.5**2 - 3.3**2) * T, 1e-6)
        expect(f"bolt: sheet {sheet} solid ring volume", v[f"bolt-M6 joint 1, sheet {sheet} (part {sheet}), solid ring"],
               polygon(n) * math.pi * (9.5**2 - 6.5**2) * T, 1e-6)
    expect("bolt: rigid bolt mass", DENSITY * v["bolt-M6 joint 1, rigid bolt"],
           DENSITY * polygon(n_shank) * math.pi * (3.0**2 - 1.2**2) * shank_length, 1e-6)

    # Joint 2, screw-M5: the first sheet (under the head) in its 5.5 mm clearance hole, the
    # second threaded in its 4.5 mm hole; SPG 5.0, solid 7.5; shank 5.0 from the head's outer face
    # (3 mm below -0.5) to a shank radius beyond the upper face (1.5).
    top_nodes, top_hexes, n = ring(2.75, 5.0, 7.5, 5.0, T)
    threaded_nodes, threaded_hexes, _ = ring(2.25, 5.0, 7.5, 5.0, T)
    shank_length = (1.5 + 2.5) - (-0.5 - 3.0)
    shank_nodes, shank_hexes, _ = ring(1.0, 1.75, 2.5, 1.75, shank_length)
    expect("screw: nodes", len(joints[1][0]), top_nodes + threaded_nodes + shank_nodes)
    expect("screw: hexahedra", len(joints[1][1]), top_hexes + threaded_hexes + shank_hexes)
    v = volumes(joints[1])
    for sheet, hole in ((1, 2.75), (2, 2.25)):
        expect(f"screw: sheet {sheet} SPG ring volume", v[f"screw-M5 joint 2, sheet {sheet} (part {sheet}), MC-SPG ring"],
               polygon(n) * math.pi * (5.0**2 - hole**2) * T, 1e-6)

    # Joint 3, weld-5: nugget 5.0 through both sheets (they touch: shared nodes, no bridge), HAZ
    # ring to 3.5, SPG to 4.5, solid to 7.0; every circle an N-gon with N from the SPG radius.
    n = 4 * max(2, lround(0.5 * math.pi * 4.5 / H))
    v = volumes(joints[2])
    expect("weld: nugget volume", v["weld-5 joint 3, nugget (MC-SPG)"], polygon(n) * math.pi * 2.5**2 * 2 * T, 1e-6)
    for sheet in (1, 2):
        name = f"weld-5 joint 3, sheet {sheet} (part {sheet})"
        expect(f"weld: sheet {sheet} heat-affected ring volume", v[f"{name}, heat-affected ring (MC-SPG)"],
               polygon(n) * math.pi * (3.5**2 - 2.5**2) * T, 1e-6)
        expect(f"weld: sheet {sheet} SPG ring volume", v[f"{name}, MC-SPG ring"], polygon(n) * math.pi * (4.5**2 - 3.5**2) * T, 1e-6)
        expect(f"weld: sheet {sheet} solid ring volume", v[f"{name}, solid ring"], polygon(n) * math.pi * (7.0**2 - 4.5**2) * T, 1e-6)
    # The sheets' contact: its two part sets are the two sheets' meso parts, by their titles.
    for k in (1, 2, 3):
        lines = open(f"{golden}/lap_plates/expected/lap_plates_joined.joints/joint_{k}.k").read().splitlines()
        sets, contacts = {}, []
        for i, text in enumerate(lines):
            if text.strip() == "*SET_PART_LIST":
                sets[int(lines[i + 1][:10])] = {int(lines[i + 2][c:c + 10]) for c in range(0, len(lines[i + 2].rstrip()), 10)}
            if text.strip() == "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE":
                data = [t for t in lines[i + 1:i + 7] if not t.startswith("$")]
                contacts.append((int(data[0][:10]), int(data[0][10:20]), float(data[1][:10])))
        parts = joints[k - 1][3]
        sheet = lambda n: {pid for title, pid in parts.items() if f"sheet {n} (part {n})" in title}
        if len(contacts) != 1:
            problems.append(f"joint {k}: {len(contacts)} sheet contacts, by hand 1")
            continue
        first, second, friction = contacts[0]
        if sets.get(first) != sheet(1) or sets.get(second) != sheet(2) or friction != 0.2:
            problems.append(f"joint {k}: sheet contact between parts {sets.get(first)} and {sets.get(second)} (friction {friction}), "
                            f"by hand {sheet(1)} and {sheet(2)} (0.2)")
    if problems:
        sys.exit("check_by_hand.py: " + "; ".join(problems))
    print("check_by_hand.py: ids, the bolt's and the screw's node and element counts, every meso part's volume and the sheets' "
          "contacts agree with the hand-worked numbers")


if __name__ == "__main__":
    main()
