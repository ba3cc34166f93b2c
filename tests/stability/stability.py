#!/usr/bin/env python3
"""The numerical stability stress suite: runs every example at TSSFAC 0.5, 0.7 and 0.9, both
crash-tube cases at 1.5 times the study's end time (examples/crash_tube/cases.toml), the single
joint with its particles moved by 10 % of their spacing, and the single joint in badly shaped
shells (aspect ratio 10 and warped, next to the joint), then checks each run:

  - it ends normally (exit 0) or stops with a numerical failure (exit 3) whose diagnosis in
    messages.log names what failed; any other exit fails the scenario;
  - no NaN or infinity in glstat.csv, bndout.csv or jntforc.csv;
  - energy_ratio within 2 % at every glstat row until failure dominates (until half the bonds
    that break in the run have broken; all rows for a run without bond failure).

Writes the table (markdown) to --table and exits 1 when a scenario fails.

Usage: stability.py --twoscale BIN --jointgen BIN --source REPO --out DIR [--table FILE] [--only SUBSTRING ...]
(needs the Debian python3: /usr/bin/python3)
"""
import argparse
import csv
import math
import os
import random
import re
import subprocess
import sys
import time
import tomllib

TSSFACS = (0.5, 0.7, 0.9)


def perturb_particles(joint_file, fraction, seed=1):
    """Moves the nodes of the joint's MC-SPG parts (not those shared with its hexahedra or tied to
    the fastener) by up to `fraction` of the spacing in each direction, in place."""
    text = open(joint_file).read().split("\n")
    section, spg_sections, part_section, nodes, solids, tied = None, set(), {}, {}, [], set()
    keyword, pending = None, []
    for line in text:
        if line.startswith("*"):
            keyword, pending = line.strip(), []
            continue
        if line.startswith("$") or not line.strip():
            continue
        if keyword == "*SECTION_SOLID_SPG" and not pending:
            spg_sections.add(int(line[:10])), pending.append(line)
        elif keyword == "*PART":
            pending.append(line)
            if len(pending) == 2:
                part_section[int(line[:10])] = int(line[10:20])
        elif keyword == "*NODE":
            nodes[int(line[:8])] = line
        elif keyword == "*ELEMENT_SOLID":
            solids.append([int(line[k:k + 8]) for k in range(0, 80, 8)])
    spg_nodes, other_nodes = set(), set()
    for e in solids:
        (spg_nodes if part_section.get(e[1]) in spg_sections else other_nodes).update(e[2:])
    movable = sorted(spg_nodes - other_nodes)
    # The spacing: the shortest edge of an SPG element.
    xyz = {n: (float(l[8:24]), float(l[24:40]), float(l[40:56])) for n, l in nodes.items()}
    e = next(e for e in solids if part_section.get(e[1]) in spg_sections)
    spacing = min(math.dist(xyz[e[2 + a]], xyz[e[2 + b]]) for a, b in ((0, 1), (1, 2), (0, 4)))
    rng = random.Random(seed)
    moved = {}
    for n in movable:
        x = [c + fraction * spacing * rng.uniform(-1.0, 1.0) for c in xyz[n]]
        moved[n] = f"{n:8d}{x[0]:16.9g}{x[1]:16.9g}{x[2]:16.9g}"
    out, keyword = [], None
    for line in text:
        if line.startswith("*"):
            keyword = line.strip()
        elif keyword == "*NODE" and line.strip() and not line.startswith("$") and int(line[:8]) in moved:
            line = moved[int(line[:8])]
        out.append(line)
    open(joint_file, "w").write("\n".join(out))
    return len(moved), spacing


def bad_shells_deck(source, target):
    """The single joint's shells with the columns of shells between x = 20 and 30 (the lower
    sheet, next to the joint's patch) at aspect ratio 10 and warped: its nodes there at 0.2 mm
    spacing in x, every other one lifted by 0.1 mm (a tenth of the thickness)."""
    sys.path.insert(0, os.path.join(source, "examples", "single_joint"))
    import make_shells  # noqa: E402
    text = make_shells.deck().split("\n")
    out, keyword = [], None
    for line in text:
        if line.startswith("*"):
            keyword = line.strip()
        elif keyword == "*NODE" and line.strip():
            n, x, y, z = int(line[:8]), float(line[8:24]), float(line[24:40]), float(line[40:56])
            if n < 10000 and 20.0 <= x <= 30.0:  # the lower sheet's columns i = 10..15 (2 mm apart)
                i = round(x / 2.0)
                x = 20.0 + (i - 10) * 0.2 if i < 15 else x  # squeezed towards x = 20: 0.2 x 2 mm shells
                z += 0.1 if (i + round(y / 2.0)) % 2 else 0.0
            line = f"{n:8d}{x:16.8g}{y:16.8g}{z:16.8g}"
        out.append(line)
    open(target, "w").write("\n".join(out))


def crash_tube_deck(jointgen, tube, folder, case):
    """The crash tube with the joints of cases.toml's case `case` (case_I, case_II) realised at
    coarse resolution: joints.csv with that case's swaps (joint id = database entry) applied."""
    study = tomllib.load(open(os.path.join(tube, "cases.toml"), "rb"))
    swaps = next(c for c in study["case"] if c["name"] == case).get("joints", {})
    rows = []
    for row in open(os.path.join(tube, study["connections"])).read().split("\n"):
        fields = row.split(",")
        if fields[0] in swaps:  # "screw-M6": the CSV's type and size columns
            fields[1], fields[2] = swaps[fields[0]].split("-", 1)
        rows.append(",".join(fields))
    connections = os.path.join(folder, f"joints_{case}.csv")
    open(connections, "w").write("\n".join(rows))
    deck = os.path.join(folder, f"{case}.k")
    subprocess.run([jointgen, "import", os.path.join(tube, study["deck"]), connections, "--resolution", "coarse", "-o", deck],
                   check=True, stdout=subprocess.DEVNULL)
    return deck


def finite_csv(path):
    if not os.path.exists(path):
        return True
    return not any(v.strip().lower().lstrip("+-") in ("nan", "inf", "infinity") for row in csv.reader(open(path)) for v in row)


def check(run_dir, rc):
    """The verdict of one run: (ok, worst energy error before failure dominates, end time, broken, note)."""
    log = open(os.path.join(run_dir, "messages.log")).read() if os.path.exists(os.path.join(run_dir, "messages.log")) else ""
    rows = list(csv.DictReader(open(os.path.join(run_dir, "glstat.csv")))) if os.path.exists(os.path.join(run_dir, "glstat.csv")) else []
    finite = all(finite_csv(os.path.join(run_dir, f)) for f in ("glstat.csv", "bndout.csv", "jntforc.csv"))
    broken = [float(r["broken_bonds"]) for r in rows]
    final = broken[-1] if broken else 0.0
    worst = 0.0
    for r, b in zip(rows, broken):
        if final > 0 and b > 0.5 * final:
            break
        if float(r["external_work"]) > 1.0:
            worst = max(worst, abs(float(r["energy_ratio"]) - 1.0))
    end = float(rows[-1]["time"]) if rows else 0.0
    note = ""
    if rc == 3:
        m = re.search(r"numerical failure: (.*)", log)
        note = m.group(1)[:120] if m else "exit 3 without a diagnosis"
    ok = finite and worst <= 0.02 and (rc == 0 or (rc == 3 and "numerical failure:" in log))
    if not ok:
        why = [] if rc in (0, 3) else [f"exit {rc}"]
        why += [] if finite else ["not finite"]
        why += [f"energy off by {worst:.2g}"] if worst > 0.02 else []
        note = "; ".join(why + ([note] if note else []))
    return ok, worst, end, int(final), note


def make_single_joint(args, joint_dir, deck, shells, perturb):
    """The single joint's bolt in `shells` (coarse), its particles moved by `perturb` of the spacing."""
    subprocess.run([args.jointgen, "add-bolt", shells, "--at", "45,15,0.5", "--type", "M6", "--resolution", "coarse", "-o", deck],
                   check=True, stdout=subprocess.DEVNULL)
    if perturb:
        stem = os.path.splitext(os.path.basename(deck))[0]
        perturb_particles(os.path.join(joint_dir, f"{stem}.joints", "joint_1.k"), perturb)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--twoscale", required=True)
    parser.add_argument("--jointgen", required=True)
    parser.add_argument("--source", required=True, help="the repository")
    parser.add_argument("--out", required=True)
    parser.add_argument("--table")
    parser.add_argument("--only", nargs="*", default=[])
    args = parser.parse_args()
    ex = os.path.join(args.source, "examples")
    os.makedirs(args.out, exist_ok=True)
    # The single joint, made once (and once more with perturbed particles, and in bad shells).
    joint_dir = os.path.join(args.out, "single_joint")
    os.makedirs(joint_dir, exist_ok=True)
    shells = os.path.join(ex, "single_joint", "single_joint_shells.k")
    tube = os.path.join(ex, "crash_tube")
    tube_dir = os.path.join(args.out, "crash_tube")
    os.makedirs(tube_dir, exist_ok=True)
    tube_end = tomllib.load(open(os.path.join(tube, "cases.toml"), "rb"))["end_time"]
    # (name, TSSFAC, deck, what makes the deck or None, end time or None: the deck's)
    add_bolt = lambda deck, shells, perturb: lambda: make_single_joint(args, joint_dir, deck, shells, perturb)  # noqa: E731
    tube_case = lambda case: lambda: crash_tube_deck(args.jointgen, tube, tube_dir, case)  # noqa: E731
    scenarios = []
    for t in TSSFACS:
        scenarios.append(("square tube", t, os.path.join(ex, "square_tube", "tube.k"), None, None))
        scenarios.append(("tension coupon, single scale", t, os.path.join(ex, "tension_coupon", "single_scale.k"), None, None))
        scenarios.append(("tension coupon, two scales", t, os.path.join(ex, "tension_coupon", "two_scale.k"), None, None))
        single = os.path.join(joint_dir, "single_joint.k")
        scenarios.append(("single joint", t, single, add_bolt(single, shells, None), None))
        if t < 0.9:  # at 0.9, below: the same run, longer
            scenarios.append(("crash tube, case I", t, os.path.join(tube_dir, "case_I.k"), tube_case("case_I"), tube_end))
    for case in ("I", "II"):
        scenarios.append((f"crash tube, case {case}, 1.5 x its end time", 0.9, os.path.join(tube_dir, f"case_{case}.k"),
                          tube_case(f"case_{case}"), 1.5 * tube_end))
    perturbed, bad = os.path.join(joint_dir, "perturbed.k"), os.path.join(joint_dir, "bad_shells.k")
    scenarios.append(("single joint, particles moved 10 %", 0.9, perturbed, add_bolt(perturbed, shells, 0.1), None))
    bad_shells = os.path.join(joint_dir, "bad_shells_shells.k")
    scenarios.append(("single joint in bad shells (aspect 10, warped)", 0.9, bad, add_bolt(bad, bad_shells, None), None))
    bad_shells_deck(args.source, bad_shells)
    made = set()
    table = ["| scenario | TSSFAC | exit | reached (ms) | worst energy error | broken bonds | wall | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    failures = 0
    for name, tssfac, deck, make, end_time in scenarios:
        if args.only and not any(s in name for s in args.only):
            continue
        if make and deck not in made:
            make()
            made.add(deck)
        run_dir = os.path.join(args.out, re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") + f"_tssfac_{tssfac}")
        start = time.time()
        until = ["--end-time", str(end_time)] if end_time else []
        rc = subprocess.run([args.twoscale, "run", deck, "-o", run_dir, "--tssfac", str(tssfac), "--quiet"] + until,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
        wall = time.time() - start
        ok, worst, end, broken, note = check(run_dir, rc)
        failures += not ok
        verdict = ("normal termination" if rc == 0 else f"stopped: {note}") if ok else f"FAILED: {note}"
        line = f"| {name} | {tssfac} | {rc} | {end:.4g} | {worst:.2g} | {broken} | {wall:.0f} s | {verdict} |"
        table.append(line)
        print(line, flush=True)
    if args.table:
        open(args.table, "w").write("\n".join(table) + "\n")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
