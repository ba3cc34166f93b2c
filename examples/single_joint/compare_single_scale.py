#!/usr/bin/env python3
"""Compares the two-scale single joint with its single-scale reference (make_single_scale.py):
the joint force of jntforc.csv (fx, the lower sheet's load on the bolt and, by their contact, on
the upper sheet) against the sheets' relative displacement (twice the edges' 10 mm/ms times t).

Prints, for each run, the peak force, the displacement at the peak and the failure displacement
(where the force first falls below a tenth of its peak after it), and their differences; with
--tolerance T exits 1 when the peak or the failure displacement differ by more than T (the
joint-fidelity issue asks 0.05). With -o writes single_scale.png, the two force curves.

Usage: compare_single_scale.py TWO_SCALE_RESULTS SINGLE_SCALE_RESULTS [--tolerance T] [-o DIR]
(needs python3-matplotlib for the picture, which scripts/setup installs)
"""
import argparse
import csv
import sys

SPEED = 10.0  # mm/ms of each edge (make_shells.py)


def joint_curve(results):
    rows = [r for r in csv.DictReader(open(f"{results}/jntforc.csv")) if r["joint"] == "1"]
    return [2 * SPEED * float(r["time"]) for r in rows], [-float(r["fx"]) / 1000.0 for r in rows]


def measures(displacement, force):
    """Peak force (kN), its displacement and the failure displacement (mm; None if it never fails):
    the first row after the peak below a tenth of it, as the README's table reads it (a torn
    fragment the bolt pushes along may carry more again later)."""
    peak = max(range(len(force)), key=lambda k: force[k])
    below = next((k for k in range(peak, len(force)) if force[k] < 0.1 * force[peak]), None)
    return force[peak], displacement[peak], None if below is None else displacement[below]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("two_scale")
    parser.add_argument("single_scale")
    parser.add_argument("--tolerance", type=float)
    parser.add_argument("-o", "--output")
    args = parser.parse_args()
    curves = {name: joint_curve(folder) for name, folder in (("two scales", args.two_scale), ("single scale", args.single_scale))}
    found = {name: measures(*curve) for name, curve in curves.items()}
    print("| model | peak force | at | force below 10 % from |")
    print("|---|---|---|---|")
    for name, (peak, at, failure) in found.items():
        print(f"| {name} | {peak:.2f} kN | {at:.2f} mm | {'not failed' if failure is None else f'{failure:.2f} mm'} |")
    (p2, _, f2), (p1, _, f1) = found["two scales"], found["single scale"]
    peak_difference = p2 / p1 - 1.0
    failure_difference = None if f1 is None or f2 is None else f2 / f1 - 1.0
    print(f"two scales against single scale: peak {peak_difference:+.1%}, failure displacement "
          + ("n/a (not failed)" if failure_difference is None else f"{failure_difference:+.1%}"))
    if args.output:
        import matplotlib

        matplotlib.use("Agg")  # files only, no display
        import matplotlib.pyplot as plt

        figure, axes = plt.subplots(figsize=(6.4, 3.8))
        for (name, (d, f)), style in zip(curves.items(), ("-", "--")):
            axes.plot(d, f, style, label=name)
        axes.set_xlabel("relative displacement of the edges (mm)")
        axes.set_ylabel("joint force (kN)")
        axes.legend()
        axes.grid(alpha=0.3)
        figure.tight_layout()
        figure.savefig(f"{args.output}/single_scale.png", dpi=110)
    if args.tolerance is not None:
        if abs(peak_difference) > args.tolerance:
            sys.exit(f"compare_single_scale.py: peak forces differ by {peak_difference:+.1%} (tolerance {args.tolerance:.0%})")
        if failure_difference is None:
            sys.exit("compare_single_scale.py: a run did not fail (its force never fell below a tenth of its peak)")
        if abs(failure_difference) > args.tolerance:
            sys.exit(f"compare_single_scale.py: failure displacements differ by {failure_difference:+.1%} (tolerance {args.tolerance:.0%})")


if __name__ == "__main__":
    main()
