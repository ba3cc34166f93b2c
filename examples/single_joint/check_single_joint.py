#!/usr/bin/env python3
"""Checks a full single-joint run (examples/single_joint, 0.2 ms) against what the physics says:

  - normal termination, every number finite, energy_ratio within 1 % at every glstat row (the
    stability criterion; measured within 6e-5);
  - load path: over 0.03-0.12 ms (the edges at speed, no bond broken yet) the mean joint force
    (jntforc fx, the lower sheet's load on the bolt) is the mean reaction of the lower sheet's
    pulled edge within 5 % (what the sheet's inertia and ringing leave when averaged; measured
    1.4 %; the instantaneous values differ by up to 15 %);
  - pull-out: more than 1,000 bonds broken and the joint force at the end below 10 % of its peak;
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
    edge = {round(float(r["time"]), 6): -float(r["fx"]) for r in bndout}
    window = [t for t in force if 0.03 <= t <= 0.12 and t in edge]
    mean_joint, mean_edge = np.mean([force[t] for t in window]), np.mean([edge[t] for t in window])
    if len(window) < 10 or abs(mean_joint - mean_edge) > 0.05 * abs(mean_edge):
        fail(f"mean joint force {mean_joint:.0f} N against the edge's {mean_edge:.0f} N over {len(window)} rows (more than 5 % apart)")
    peak, last, broken = max(force.values()), force[max(force)], int(joint[-1]["broken_bonds"])
    if broken <= 1000 or abs(last) > 0.1 * peak:
        fail(f"no pull-out: {broken} bonds broken, joint force {last:.0f} N at the end against a peak of {peak:.0f} N")
    with h5py.File(f"{results}/fields_meso_1.h5", "r") as f:
        frames = sorted(int(k) for k in f["frames"])
        start, end = f[f"frames/{frames[0]}/particle_intact_bonds"][()], f[f"frames/{frames[-1]}/particle_intact_bonds"][()]
    partly = np.flatnonzero((end > 0) & (end < 0.4 * start))
    if len(partly):
        fail(f"{len(partly)} particles keep between 0 and 40 % of their bonds (particle {partly[0]}: {end[partly[0]]} of {start[partly[0]]})")
    print(f"check_single_joint.py: energy within {worst:.2g}; mean joint force {mean_joint:.0f} N, edge {mean_edge:.0f} N; "
          f"peak {peak:.0f} N; {broken} bonds broken, {last:.0f} N at the end; {int((end == 0).sum())} particles torn off")


if __name__ == "__main__":
    main()
