#!/usr/bin/env python3
"""Checks a full single-joint run (examples/single_joint, 0.4 ms) against what the physics says:

  - normal termination, every number finite, energy_ratio within 1 % at every glstat row (the
    stability criterion; measured within 6e-4 at coarse);
  - load path, as Newton's second law of the lower sheet: the impulse its pulled edge put in
    (bndout) less the impulse the joint took from it (jntforc fx, the lower sheet's load on the
    bolt and, through the sheets' contact, on the upper sheet) is the momentum of the sheet (its
    shells and its meso patch) moving off at the edge's 10 mm/ms once the joint has failed;
    averaged over the last 0.05 ms, where the free sheet's ringing (the edge's reaction still
    swings by several kN) averages out, within 5 % (3.2 % measured at the example's coarse
    joint; before the sheets' contact 0.4 % at medium, and the fine joint's 7 % not explained:
    its torn fragments carried 1 N ms of it, and the histories' 0.005 ms rows sample its
    chattering contact force coarsely);
  - failure: more than 1,000 bonds broken and the joint force at the end below 10 % of its peak;
  - where the sheets tear: the bolt bears on each sheet on the side it is pulled towards (the
    sheet's free end: +x for the lower sheet, pulled -x, and -x for the upper one), so each sheet
    tears ahead of the bolt: in both, bonds lost ahead of the bolt at least three times those
    behind it (counted at the particles that lost them);
  - torn particles: at the last frame every particle keeps none or at least 40 % of the bonds it
    started with (the torn-off rule of the SPG bonds).

Usage: check_single_joint.py RESULTS_DIR   (exit 1 with the reason when a check fails)
"""
import csv
import math
import sys

import h5py
import numpy as np


def fail(why):
    sys.exit(f"check_single_joint.py: {why}")


def main():
    results = sys.argv[1]
    log = open(f"{results}/messages.log").read()
    if "normal termination" not in log:
        fail("no normal termination in messages.log")
    glstat = list(csv.DictReader(open(f"{results}/glstat.csv")))
    joint = [r for r in csv.DictReader(open(f"{results}/jntforc.csv")) if r["joint"] == "1"]
    bndout = [r for r in csv.DictReader(open(f"{results}/bndout.csv")) if r["kind"] == "prescribed" and r["set"] == "1"]
    for rows, name in ((glstat, "glstat.csv"), (joint, "jntforc.csv"), (bndout, "bndout.csv")):
        if not rows or any(not math.isfinite(float(v)) for r in rows for k, v in r.items() if k not in ("kind",)):
            fail(f"{name}: empty or not finite")
    worst = max(abs(float(r["energy_ratio"]) - 1.0) for r in glstat if float(r["external_work"]) > 1.0)
    if worst > 0.01:
        fail(f"energy_ratio off by {worst:.3g} (more than 1 %)")
    force = {round(float(r["time"]), 6): -float(r["fx"]) for r in joint}
    t_edge = np.array([float(r["time"]) for r in bndout])
    edge = -np.array([float(r["fx"]) for r in bndout])
    t_joint = np.array(sorted(force))
    bolt = np.interp(t_edge, t_joint, [force[t] for t in t_joint])
    impulse = np.concatenate([[0.0], np.cumsum(0.5 * np.diff(t_edge) * ((edge - bolt)[1:] + (edge - bolt)[:-1]))])
    late = t_edge >= t_edge[-1] - 0.05
    # make_shells.py's lower sheet (60 x 30 x 1 mm) and bolt-M6's patch of it (hole 3.3 to solid ring 9.5 mm).
    sheet_mass = 7.85e-3 * 1.0 * (60.0 * 30.0 + math.pi * (9.5**2 - 3.3**2))
    momentum, expected = float(np.mean(impulse[late])), sheet_mass * 10.0
    if late.sum() < 5 or abs(momentum - expected) > 0.05 * expected:
        fail(f"the lower sheet's edge impulse less the bolt's is {momentum:.1f} N ms against its momentum {expected:.1f} at 10 mm/ms "
             f"(more than 5 % apart)")
    peak, last, broken = max(force.values()), force[max(force)], int(joint[-1]["broken_bonds"])
    if broken <= 1000 or abs(last) > 0.1 * peak:
        fail(f"no failure: {broken} bonds broken, joint force {last:.0f} N at the end against a peak of {peak:.0f} N")
    with h5py.File(f"{results}/fields_meso_1.h5", "r") as f:
        frames = sorted(int(k) for k in f["frames"])
        start, end = f[f"frames/{frames[0]}/particle_intact_bonds"][()], f[f"frames/{frames[-1]}/particle_intact_bonds"][()]
        part, x = f["mesh/particle_part_id"][()], f["mesh/coordinates"][()][f["mesh/particle_node"][()], 0]
    bolt_x = 45.0  # make_shells.py's joint, where the README's jointgen add-bolt puts it
    sides = []
    for sheet, ahead_sign in ((min(part), +1.0), (max(part), -1.0)):  # the lower sheet's SPG ring has the lower id
        lost, ahead = (start - end)[part == sheet], (x[part == sheet] - bolt_x) * ahead_sign > 0.0
        sides.append((int(lost[ahead].sum()), int(lost[~ahead].sum())))
        if lost[ahead].sum() < 3 * lost[~ahead].sum() or lost.sum() == 0:
            fail(f"sheet of part {sheet} tears behind the bolt: {lost[ahead].sum()} bonds lost ahead of it, {lost[~ahead].sum()} behind")
    partly = np.flatnonzero((end > 0) & (end < 0.4 * start))
    if len(partly):
        fail(f"{len(partly)} particles keep between 0 and 40 % of their bonds (particle {partly[0]}: {end[partly[0]]} of {start[partly[0]]})")
    print(f"check_single_joint.py: energy within {worst:.2g}; the lower sheet's edge impulse less the bolt's {momentum:.1f} N ms, "
          f"its momentum at 10 mm/ms {expected:.1f}; peak {peak:.0f} N; {broken} bonds broken, {last:.0f} N at the end; "
          f"{int((end == 0).sum())} particles torn off; bonds lost ahead of / behind the bolt: lower sheet {sides[0][0]} / {sides[0][1]}, "
          f"upper sheet {sides[1][0]} / {sides[1][1]}")


if __name__ == "__main__":
    main()
