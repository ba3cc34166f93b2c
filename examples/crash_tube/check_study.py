#!/usr/bin/env python3
"""Checks a finished crash-tube study (`twoscale batch cases.toml -o DIR`) for the paper's findings
(Section 4.3, Fig. 14) and for what the report must hold:

  - both cases finished; joint_peaks.csv has a row per case and joint 1-5, 1'-5';
  - case II (joints 3 and 3' the stronger screws): joint 3 carries the highest peak joint force of
    joints 1-5, and 3' of 1'-5'; its joint 3 peak is higher than case I's (3' too): a stiffer,
    stronger joint draws load from its neighbours;
  - the tube is symmetric about its middle plane x = 0: each joint's peak equals its primed twin's
    within 5 % (what the fold's asymmetry, seeded only by round-off, may leave);
  - summary.md says whether case II absorbs more energy than case I, and the four plots exist.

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
    for side in ("", "'"):
        row = {j: peaks[("case_II", j + side)] for j in names}
        strongest = max(row, key=row.get)
        if strongest != "3":
            fail(f"case II: joint {strongest}{side} carries the highest peak ({row[strongest]:.0f} N), not 3{side} ({row['3']:.0f} N)")
        if not peaks[("case_II", "3" + side)] > peaks[("case_I", "3" + side)]:
            fail(f"joint 3{side}: case II's peak {peaks[('case_II', '3' + side)]:.0f} N is not above case I's "
                 f"{peaks[('case_I', '3' + side)]:.0f} N")
    for (case, j), p in peaks.items():
        if not j.endswith("'"):
            twin = peaks[(case, j + "'")]
            if abs(p - twin) > 0.05 * max(p, twin):
                fail(f"{case}: joint {j} peaks at {p:.0f} N, its twin {j}' at {twin:.0f} N (more than 5 % apart)")
    summary = open(os.path.join(out, "summary.md")).read()
    if "case_II absorbs more energy than case_I" not in summary and "case_II absorbs less energy than case_I" not in summary:
        fail("summary.md does not say whether case II absorbs more energy than case I")
    if summary.count("| finished |") != 2:
        fail("summary.md does not list both cases as finished")
    for png in ("crush_force.png", "energy.png", "joint_forces_case_I.png", "joint_forces_case_II.png"):
        if not os.path.getsize(os.path.join(out, png)) > 10000:
            fail(f"{png} missing or empty")
    print(f"check_study.py: case II joint 3 peak {peaks[('case_II', '3')]:.0f} N (others of 1-5 at most "
          f"{max(peaks[('case_II', j)] for j in names if j != '3'):.0f} N), case I joint 3 {peaks[('case_I', '3')]:.0f} N")


if __name__ == "__main__":
    main()
