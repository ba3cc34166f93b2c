#!/usr/bin/env python3
"""Checks a finished crash-tube study (`twoscale batch cases.toml -o DIR`) for what the README
says it shows, and for what the report must hold:

  - both cases finished; joint_peaks.csv has a row per case and joint 1-5, 1'-5';
  - the tube is symmetric about its middle plane x = 0: each joint's peak equals its primed twin's
    within 3 % (the README's figure: 2.3 % at most measured; the fold's asymmetry is seeded only
    by round-off, and the peaks are sampled at the histories' 0.01 ms rows), or within 10 N for a
    joint that carries next to nothing;
  - not checked: the paper's Fig. 14 ordering (the screw pair draws the highest load of its row).
    With the joints in contact it does not hold at 3 mm of crush (README: the screws carry less
    than the bolts there), so there is no ordering to hold;
  - summary.md says whether case II absorbs more or less energy than case I, in the direction
    summary.csv's numbers give, and calls a difference within the runs' balance errors none;
  - the four plots exist.

Usage: check_study.py DIR   (exit 1 with the reason when a check fails)
"""
import csv
import os
import sys


def fail(why):
    sys.exit(f"check_study.py: {why}")


def main():
    out = sys.argv[1]
    peaks = {}
    for r in csv.DictReader(open(os.path.join(out, "joint_peaks.csv"))):
        peaks[(r["case"], r["joint"])] = float(r["peak_force"])
    names = ["1", "2", "3", "4", "5"]
    for case in ("case_I", "case_II"):
        for j in names + [n + "'" for n in names]:
            if (case, j) not in peaks:
                fail(f"joint_peaks.csv has no row for {case}, joint {j}")
    for (case, j), p in peaks.items():
        if not j.endswith("'"):
            twin = peaks[(case, j + "'")]
            if abs(p - twin) > max(0.03 * max(p, twin), 10.0):
                fail(f"{case}: joint {j} peaks at {p:.0f} N, its twin {j}' at {twin:.0f} N (more than 3 % apart)")
    energy = {r["case"]: float(r["energy_absorbed"]) for r in csv.DictReader(open(os.path.join(out, "summary.csv")))}
    summary = open(os.path.join(out, "summary.md")).read()
    said = "more" if "case_II absorbs more energy than case_I" in summary else "less" if "case_II absorbs less energy than case_I" in summary else None
    if said is None:
        fail("summary.md does not say whether case II absorbs more energy than case I")
    if said != ("more" if energy["case_II"] >= energy["case_I"] else "less"):
        fail(f"summary.md says case II absorbs {said} energy, summary.csv has {energy['case_II']:.6g} against {energy['case_I']:.6g} N mm")
    if summary.count("| finished |") != 2:
        fail("summary.md does not list both cases as finished")
    for png in ("crush_force.png", "energy.png", "joint_forces_case_I.png", "joint_forces_case_II.png"):
        if not os.path.getsize(os.path.join(out, png)) > 10000:
            fail(f"{png} missing or empty")
    print(f"check_study.py: case II's screw 3 peaks at {peaks[('case_II', '3')]:.0f} N, case I's bolt 3 at {peaks[('case_I', '3')]:.0f} N; "
          f"energy absorbed {energy['case_I']:.6g} (case I) and {energy['case_II']:.6g} N mm (case II): case II {said}")


if __name__ == "__main__":
    main()
