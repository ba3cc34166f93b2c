#!/usr/bin/env python3
"""Writes the golden tests' shell decks and connection files (units mm, ms, g, N, MPa; 1 mm steel
sheets in 2.5 mm shells, MAT_PLASTIC_KINEMATIC with the paper's joint material, yield 200 MPa,
Et 20 GPa; mid-surfaces of touching sheets 1 mm apart):

  lap_plates/lap_plates.k   two plates overlapping by 70 mm, the lower held at x = 0, the upper
                            pulled at x = 90 at 10 mm/ms; lap_plates.csv: an M6 bolt, an M5 screw
                            and a 5 mm spot weld along the overlap
  hat_flange/hat_flange.k   a hat section closed by a plate, the flange pairs on both sides, the
                            plate held at x = 0 and the hat pulled at x = 60; hat_flange.csv:
                            three 4 mm welds along each flange

  xmcf_plates/xmcf_plates.k (only with --xmcf-plates) parts 1 and 2 at z = 0 and 1 over the point
                            where the xMCF suite's connections lie (12.1, 37.1), for the import tests

Usage: make_decks.py OUTDIR [--xmcf-plates]
"""
import os
import sys

H = 2.5  # shell size
HEADER = ["*KEYWORD", "*CONTROL_TERMINATION", f"{0.02:10.4g}", "*CONTROL_SHELL", f"{20.0:10.4g}{0:10d}{-1:10d}{1:10d}",
          "*DATABASE_GLSTAT", f"{0.002:10.4g}", "*DATABASE_BNDOUT", f"{0.002:10.4g}"]


def id_cards(ids):
    return ["".join(f"{n:10d}" for n in ids[r:r + 8]) for r in range(0, len(ids), 8)]


class Deck:
    def __init__(self, title):
        self.lines = HEADER[:1] + ["*TITLE", title] + HEADER[1:]
        self.nodes, self.shells, self.next_node, self.next_shell = [], [], 1, 1
        self.at = {}  # rounded position -> node: strips that meet share their nodes

    def ids_at_x(self, x, part):
        """The nodes of `part`'s shells at x, in id order."""
        ids = {n for s in self.shells if s[1] == part for n in s[2:]}
        return sorted(n for n, p in self.nodes if n in ids and abs(p[0] - x) < 1e-9)

    def strip(self, part, corners, n):
        """A structured strip of shells over the bilinear patch `corners` (4 points), n = (nu, nv)."""
        nu, nv = n
        grid = {}
        for j in range(nv + 1):
            for i in range(nu + 1):
                u, v = i / nu, j / nv
                p = [(1 - u) * (1 - v) * corners[0][k] + u * (1 - v) * corners[1][k] + u * v * corners[2][k] + (1 - u) * v * corners[3][k]
                     for k in range(3)]
                key = tuple(round(c, 6) for c in p)
                if key not in self.at:
                    self.at[key] = self.next_node
                    self.nodes.append((self.next_node, p))
                    self.next_node += 1
                grid[i, j] = self.at[key]
        node = lambda i, j: grid[i, j]
        for j in range(nv):
            for i in range(nu):
                self.shells.append((self.next_shell, part, node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)))
                self.next_shell += 1
        return node

    def text(self, parts, held, pulled):
        out = self.lines + ["*NODE"] + [f"{n:8d}{p[0]:16.8g}{p[1]:16.8g}{p[2]:16.8g}" for n, p in self.nodes]
        out += ["*ELEMENT_SHELL"] + ["".join(f"{v:8d}" for v in s) for s in self.shells]
        for pid, title in parts:
            out += ["*PART", title, f"{pid:10d}{1:10d}{1:10d}"]
        out += ["*SECTION_SHELL", f"{1:10d}{2:10d}{1.0:10.4g}{5:10d}", f"{1.0:10.4g}" * 4,
                "*MAT_PLASTIC_KINEMATIC", f"{1:10d}{7.85e-3:10.4g}{210000.0:10.6g}{0.3:10.4g}{200.0:10.6g}{20000.0:10.6g}{0.0:10.4g}"]
        out += ["*SET_NODE_LIST", f"{1:10d}"] + id_cards(held) + ["*SET_NODE_LIST", f"{2:10d}"] + id_cards(pulled)
        out += ["*BOUNDARY_SPC_SET", f"{1:10d}{0:10d}{1:10d}{1:10d}{1:10d}{1:10d}{1:10d}{1:10d}",
                "*BOUNDARY_PRESCRIBED_MOTION_SET", f"{2:10d}{1:10d}{0:10d}{1:10d}{10.0:10.4g}",
                "*DEFINE_CURVE", f"{1:10d}", f"{0.0:20.6g}{0.0:20.6g}", f"{0.01:20.6g}{1.0:20.6g}", f"{1.0:20.6g}{1.0:20.6g}", "*END"]
        return "\n".join(out) + "\n"


def lap_plates():
    d = Deck("lap plates, golden deck for jointgen")
    w, ny = 30.0, round(30.0 / H)
    d.strip(1, [(0, 0, 0), (80, 0, 0), (80, w, 0), (0, w, 0)], (round(80 / H), ny))
    d.strip(2, [(10, 0, 1), (90, 0, 1), (90, w, 1), (10, w, 1)], (round(80 / H), ny))
    held, pulled = d.ids_at_x(0.0, 1), d.ids_at_x(90.0, 2)
    csv = "id,type,size,x,y,z,parts\n1,bolt,M6,22,15,0.5,1;2\n2,screw,M5,45,15,0.5\n3,weld,5,66,15,0.5\n"
    return d.text([(1, "lower plate"), (2, "upper plate")], held, pulled), csv


def hat_flange():
    d = Deck("hat section and closing plate, golden deck for jointgen")
    L, nx = 60.0, round(60.0 / H)
    # The hat (part 2): flanges at z = 1 from |y| = 26 to 10, walls up to z = 21, the top at z = 21.
    profile = [(-26, 1), (-10, 1), (-10, 21), (10, 21), (10, 1), (26, 1)]
    for (y0, z0), (y1, z1) in zip(profile, profile[1:]):  # its faces share the corner nodes
        n = round(max(abs(y1 - y0), abs(z1 - z0)) / H)
        d.strip(2, [(0, y0, z0), (L, y0, z0), (L, y1, z1), (0, y1, z1)], (nx, n))
    d.strip(1, [(0, -26, 0), (L, -26, 0), (L, 26, 0), (0, 26, 0)], (nx, round(52 / H)))
    held, pulled = d.ids_at_x(0.0, 1), d.ids_at_x(L, 2)
    csv = "id,type,size,x,y,z,parts\n"
    k = 1
    for y in (-18.0, 18.0):
        for x in (12.0, 30.0, 48.0):
            csv += f"{k},weld,4,{x:g},{y:g},0.5,1;2\n"
            k += 1
    return d.text([(1, "closing plate"), (2, "hat section")], held, pulled), csv


def xmcf_plates():
    d = Deck("two plates under the xMCF test suite's connections")
    for part, z in ((1, 0.0), (2, 1.0)):
        d.strip(part, [(0, 20, z), (40, 20, z), (40, 60, z), (0, 60, z)], (16, 16))
    return d.text([(1, "plate 1"), (2, "plate 2")], d.ids_at_x(0.0, 1), d.ids_at_x(40.0, 2)), ""


if __name__ == "__main__":
    root = sys.argv[1]
    cases = (("xmcf_plates", xmcf_plates()),) if "--xmcf-plates" in sys.argv else (("lap_plates", lap_plates()), ("hat_flange", hat_flange()))
    for name, (deck, csv) in cases:
        os.makedirs(os.path.join(root, name), exist_ok=True)
        with open(os.path.join(root, name, name + ".k"), "w") as f:
            f.write(deck)
        if csv:
            with open(os.path.join(root, name, name + ".csv"), "w") as f:
                f.write(csv)
