#!/usr/bin/env python3
"""Writes the single-scale reference of the single joint: the two-scale deck's joint (jointgen's
joint file: MC-SPG rings, hexahedron rings, rigid bolt, contacts) with the rest of each sheet in
hexahedra instead of shells, so that no coupling is left and the model is one meso model.

Each sheet's hexahedra continue its hexahedron ring: an O-grid from the ring's outer circle
(radius R around the bolt) out to the square of half-width 15 mm around the bolt (the sheet's
width), whose sides get the circle's nodes in equal steps (the circle's nodes nearest to 45,
135, 225 and 315 degrees go to the corners), then a regular block from the square's far side to
the sheet's driven edge. The through-thickness layers are the ring's, so the mesh is conforming.
The new elements are a part of their own per sheet, with the ring's section and material and in
every part set the ring is in (its contacts, the meso domain), and a stiffness hourglass
(IHQ 4) whose QM gives the block's elements the beam's stiffness in their own bending: with the
default viscous form a sheet in n layers of one-point hexahedra bends with only 1 - 1/n^2 of it
(25 % soft in the coarse joint's two layers), where the shells it replaces bend as the beam. The
two driven edges get the shell deck's motion (x driven along its curve, y and z held at every
node of the edge: the grip's clamp of the rotations).

Usage: make_single_scale.py SHELL_DECK JOINT_FILE > single_scale.k
  (JOINT_FILE: the joint_1.k that `jointgen add-bolt ... --at 45,15,0.5` wrote beside its deck)
"""
import math
import sys

BOLT = (45.0, 15.0)
HALF = 15.0  # half the sheets' width: the square around the bolt reaches the sheets' long edges
SHEETS = {5: (0.0, -1.0), 7: (90.0, +1.0)}  # hexahedron ring part: its sheet's driven edge x, direction


def blocks(text):
    """The deck as (keyword, data lines) in order; comment lines dropped."""
    out = []
    for line in text.split("\n"):
        if line.startswith("*"):
            out.append((line.strip(), []))
        elif out and line.strip() and not line.startswith("$"):
            out[-1][1].append(line)
    return out


def ring_outer_layers(joint, part):
    """The joint's nodes, and the part's nodes on its outer circle per z level (sorted), each by
    angle from 0 degrees."""
    nodes = {int(l[:8]): tuple(float(l[k:k + 16]) for k in (8, 24, 40)) for kw, d in joint if kw == "*NODE" for l in d}
    used = {int(l[k:k + 8]) for kw, d in joint if kw == "*ELEMENT_SOLID" for l in d if int(l[8:16]) == part
            for k in range(16, 80, 8)}
    radius = {n: math.hypot(nodes[n][0] - BOLT[0], nodes[n][1] - BOLT[1]) for n in used}
    outer = max(radius.values())
    layers = {}
    for n in used:
        if abs(radius[n] - outer) < 1e-6:
            layers.setdefault(round(nodes[n][2], 6), []).append(n)
    # From angle 0 (a node of the circle sits there; the shift keeps it first despite round-off).
    angle = lambda n: (math.atan2(nodes[n][1] - BOLT[1], nodes[n][0] - BOLT[0]) + 1e-6) % (2 * math.pi)
    return nodes, [sorted(layers[z], key=angle) for z in sorted(layers)]


def square_point(k, count):
    """The k-th of `count` (a multiple of 4) points around the square, the same parameter as the
    k-th node of the circle from angle 0: equal steps on each side, the corners at the circle's
    nodes nearest to 45, 135, 225 and 315 degrees (half a step off where a side's count is odd)."""
    per_side = count // 4
    s = (k + per_side // 2) % count  # from the corner at 315 degrees, counter-clockwise
    side, step = divmod(s, per_side)
    t = -HALF + 2 * HALF * step / per_side
    x, y = ((HALF, t), (-t, HALF), (-HALF, -t), (t, -HALF))[side]
    return BOLT[0] + x, BOLT[1] + y


def hexa(ids, coords):
    """Orders a hexahedron's nodes (bottom face then top, counter-clockwise seen from +z)."""
    (a, b, c, d), top = ids[:4], ids[4:]
    p = [coords[n] for n in (a, b, c)]
    cross = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0])
    if cross > 0:
        return ids
    return [a, d, c, b, top[0], top[3], top[2], top[1]]


def sheet_mesh(part, new_part, joint, first_node, first_element):
    """Nodes and hexahedra (of part `new_part`) of one sheet outside its ring, the node ids of its
    driven edge, and the block's element size (along the pull, across it, through the sheet)."""
    nodes, layers = ring_outer_layers(joint, part)
    count = len(layers[0])
    # Radial steps from the circle's spacing at the circle to about twice it at the square's sides.
    radial_layers = round(0.1 * count)
    if count % 4:
        sys.exit(f"make_single_scale.py: part {part}'s outer circle has {count} nodes, not a multiple of 4")
    edge_x, direction = SHEETS[part]
    coords, grid, next_id = {}, {}, first_node
    per_side = count // 4
    far = BOLT[0] + direction * HALF  # the square's side towards the driven edge
    block_columns = max(1, round(abs(edge_x - far) / (2 * HALF / per_side)))
    square = [square_point(k, count) for k in range(count)]
    # The block's column 0 is the square's far side (y rising for -x, falling for +x, as the
    # circle's parameter runs there), so its nodes are the O-grid's outer ones.
    far_side = sorted((k for k in range(count) if abs(square[k][0] - far) < 1e-9), key=lambda k: square[k][1])
    for level, ring in enumerate(layers):
        z = nodes[ring[0]][2]
        for k, n in enumerate(ring):
            grid[level, "o", k, 0] = n
            coords[n] = nodes[n]
            sx, sy = square[k]
            for r in range(1, radial_layers + 1):
                f = r / radial_layers
                coords[next_id] = (nodes[n][0] + f * (sx - nodes[n][0]), nodes[n][1] + f * (sy - nodes[n][1]), z)
                grid[level, "o", k, r] = next_id
                next_id += 1
        for j, k in enumerate(far_side):
            grid[level, "b", 0, j] = grid[level, "o", k, radial_layers]
            for c in range(1, block_columns + 1):
                x = far + (edge_x - far) * c / block_columns
                coords[next_id] = (x, square[k][1], z)
                grid[level, "b", c, j] = next_id
                next_id += 1
    elements = []
    for level in range(len(layers) - 1):
        for k in range(count):
            for r in range(radial_layers):
                q = [(k, r), ((k + 1) % count, r), ((k + 1) % count, r + 1), (k, r + 1)]
                elements.append([grid[level, "o", a, b] for a, b in q] + [grid[level + 1, "o", a, b] for a, b in q])
        for c in range(block_columns):
            for j in range(per_side):
                q = [(c, j), (c + 1, j), (c + 1, j + 1), (c, j + 1)]
                elements.append([grid[level, "b", a, b] for a, b in q] + [grid[level + 1, "b", a, b] for a, b in q])
    new_nodes = {n: xyz for n, xyz in coords.items() if n >= first_node}
    edge = sorted(grid[level, "b", block_columns, j] for level in range(len(layers)) for j in range(per_side + 1))
    cards = [f"{first_element + i:8d}{new_part:8d}" + "".join(f"{n:8d}" for n in hexa(e, coords)) for i, e in enumerate(elements)]
    shape = (abs(edge_x - far) / block_columns, 2 * HALF / per_side, abs(nodes[layers[1][0]][2] - nodes[layers[0][0]][2]))
    return new_nodes, cards, edge, shape


def bending_qm(shape, modulus, poisson):
    """The stiffness hourglass coefficient (IHQ 4) at which a hexahedron of this shape stores the
    beam's energy in its own bending along its first side: the Flanagan-Belytschko stiffness
    QM (lambda + 2 mu) sum b.b / (8 V) set to the mode's E V / (192 a^2), a the half side
    (test: SolidHex.LayeredStripBendsWithOneLessOneOverLayersSquaredOfTheBeamOrAllOfItAtTheBendingQm)."""
    lx, ly, lz = shape
    volume, bb = lx * ly * lz, 0.5 * ((ly * lz) ** 2 + (lx * lz) ** 2 + (lx * ly) ** 2)
    dilatational = modulus * (1 - poisson) / ((1 + poisson) * (1 - 2 * poisson))
    return modulus * volume ** 2 / (6 * lx * lx * dilatational * bb)


def add_to_part_sets(lines, new_parts):
    """Each *SET_PART_LIST that holds a ring part gets its sheet's new part too."""
    out, keyword, card = [], None, 0
    for line in lines:
        if line.startswith("*"):
            keyword, card = line, 0
        elif keyword == "*SET_PART_LIST":
            card += 1
            if card == 2:
                ids = [int(line[k:k + 10]) for k in range(0, len(line), 10) if line[k:k + 10].strip()]
                line += "".join(f"{new_parts[p]:10d}" for p in ids if p in new_parts)
        out.append(line)
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    shell = blocks(open(sys.argv[1]).read())
    joint = blocks(open(sys.argv[2]).read())
    kept_shell = ("*CONTROL_", "*DATABASE_", "*MAT_", "*DEFINE_CURVE")
    out = ["*KEYWORD", "*TITLE", "single joint, single scale: both sheets in hexahedra and MC-SPG (make_single_scale.py)"]
    for kw, data in shell:
        if kw == "*CONTROL_TWOSCALE":  # NSMAX 1: with no shells the meso domain sets the step itself
            data = [data[0][:10] + f"{1:10d}" + data[0][20:]]
        if kw.startswith(kept_shell) and kw != "*CONTROL_SHELL":
            out += [kw] + data
    for kw, data in joint:
        if kw not in ("*KEYWORD", "*END", "*TWOSCALE_COUPLING_SHELL"):
            out += [kw] + data
    first_node = 1 + max(int(l[:8]) for kw, d in joint if kw == "*NODE" for l in d)
    first_element = 1 + max(int(l[:8]) for kw, d in joint if kw == "*ELEMENT_SOLID" for l in d)
    taken = {int(d[0][:10]) for kw, d in joint if kw.startswith("*SET_NODE")}
    if taken & {1, 2}:
        sys.exit("make_single_scale.py: the joint file uses node set 1 or 2, which the driven edges take")
    parts = {int(d[1][:10]): d for kw, d in joint if kw == "*PART"}
    modulus, poisson = next((float(d[0][20:30]), float(d[0][30:40])) for kw, d in shell if kw.startswith("*MAT_"))
    node_cards, element_cards, boundary, new_parts = [], [], [], {}
    # The edges are node sets 1 (lower sheet) and 2 (upper sheet), as in the shell deck.
    for set_id, (part, (edge_x, direction)) in enumerate(SHEETS.items(), start=1):
        new_part = max(parts) + set_id
        nodes, cards, edge, shape = sheet_mesh(part, new_part, joint, first_node, first_element)
        node_cards += [f"{n:8d}{x:16.9g}{y:16.9g}{z:16.9g}" for n, (x, y, z) in sorted(nodes.items())]
        element_cards += cards
        first_node, first_element = max(nodes) + 1, first_element + len(cards)
        out += ["*SET_NODE_LIST", f"{set_id:10d}"] + ["".join(f"{n:10d}" for n in edge[i:i + 8]) for i in range(0, len(edge), 8)]
        boundary += ["*BOUNDARY_SPC_SET", f"{set_id:10d}{0:10d}{0:10d}{1:10d}{1:10d}{0:10d}{0:10d}{0:10d}",
                     "*BOUNDARY_PRESCRIBED_MOTION_SET", f"{set_id:10d}{1:10d}{0:10d}{1:10d}{direction * 10.0:10.4g}"]
        # The sheet beyond the ring: the ring's section and material, in the sets the ring is in
        # (contacts, meso domain), and an hourglass stiffness that bends it as the shells did.
        section, material = parts[part][1][10:20], parts[part][1][20:30]
        out += ["*HOURGLASS", f"{new_part:10d}{4:10d}{bending_qm(shape, modulus, poisson):10.5f}",
                "*PART", f"sheet of part {part} beyond the ring (make_single_scale.py)", f"{new_part:10d}{section}{material}{0:10d}{new_part:10d}"]
        new_parts[part] = new_part
    out = add_to_part_sets(out, new_parts)
    out += ["*NODE"] + node_cards + ["*ELEMENT_SOLID"] + element_cards + boundary + ["*END"]
    print("\n".join(out))


if __name__ == "__main__":
    main()
