#!/usr/bin/env python3
"""Runs the single-scale and the two-scale coupon (or reads runs already made) and compares them:
the resultant force at the right end (bndout.csv, set 2) against the elongation in one PNG, the
largest difference of the two curves up to the peak force and up to the first broken bond (from
5 microseconds on: the first microseconds of the start ring), and
where each bar separated (the mean x of the particles flagged failed in the last frame).

Usage: compare_coupon.py [--twoscale BIN] [--single DIR] [--two DIR] [--run] [-o coupon_force.png]
  --run       runs both decks first (twoscale run single_scale.k -o DIR, two_scale.k -o DIR)
  --check P   exits 1 unless the curves agree within P percent of the peak force up to the first
              broken bond (and so up to the peak, which comes before it), the first bond breaks
              within 5 % of the same time in both, and both bars separate inside the SPG zone
(needs python3-h5py and python3-matplotlib, which scripts/setup installs)
"""
import argparse
import csv
import os
import subprocess
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
SPEED = 20.0  # mm/ms at each end, reached over the first RAMP
RAMP = 0.01  # ms
START = 0.005  # ms: the first microseconds of the start ring (inertia), not compared
SPG_HALF_LENGTH = 4.0  # mm: make_coupon.py's MC-SPG zone, |x| < 4 mm


def elongation(t):
    """Both ends' displacement at times t: a ramp to SPEED over RAMP, then SPEED."""
    t = np.asarray(t, dtype=float)
    return 2.0 * np.where(t < RAMP, SPEED * t * t / (2.0 * RAMP), SPEED * (t - 0.5 * RAMP))


def force_curve(folder):
    """Time and right-end force (the prescribed motion of node set 2) from bndout.csv."""
    t, f = [], []
    with open(os.path.join(folder, "bndout.csv")) as stream:
        for row in csv.DictReader(stream):
            if row["kind"] == "prescribed" and row["set"] == "2":
                t.append(float(row["time"]))
                f.append(float(row["fx"]))
    return np.array(t), np.array(f)


def first_break(folder):
    """The first time glstat.csv reports a broken bond (inf when none broke)."""
    with open(os.path.join(folder, "glstat.csv")) as stream:
        for row in csv.DictReader(stream):
            if int(row["broken_bonds"]) > 0:
                return float(row["time"])
    return float("inf")


def separation_place(folder):
    """Mean initial x of the particles flagged failed in the last frame (None when none failed)."""
    name = "fields_meso_1.h5" if os.path.exists(os.path.join(folder, "fields_meso_1.h5")) else "fields.h5"
    with h5py.File(os.path.join(folder, name), "r") as f:
        last = max(int(k) for k in f["frames"])
        failed = f[f"frames/{last}/particle_failed"][()] > 0
        x = f["mesh/coordinates"][()][f["mesh/particle_node"][()], 0]
    return float(np.mean(np.abs(x[failed]))) if failed.any() else None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--twoscale", default="twoscale", help="the solver (default: twoscale on the PATH)")
    parser.add_argument("--single", default="single_out", help="results of single_scale.k (default single_out)")
    parser.add_argument("--two", default="two_out", help="results of two_scale.k (default two_out)")
    parser.add_argument("--run", action="store_true", help="run both decks first")
    parser.add_argument("--check", type=float, help="fail unless the curves agree within this percent up to the first broken bond")
    parser.add_argument("-o", "--output", default="coupon_force.png", help="PNG to write (default coupon_force.png)")
    args = parser.parse_args()
    if args.run:
        for deck, folder in (("single_scale.k", args.single), ("two_scale.k", args.two)):
            subprocess.run([args.twoscale, "run", os.path.join(HERE, deck), "-o", folder, "--quiet"], check=True)
    (ts, fs), (tt, ft) = force_curve(args.single), force_curve(args.two)
    settled = ts >= START
    peak_time = ts[settled][np.argmax(fs[settled])]
    onset = min(first_break(args.single), first_break(args.two))
    scale = fs[settled].max()

    def largest_difference(until):
        grid = ts[(ts >= START) & (ts <= until)]
        return 100.0 * np.max(np.abs(np.interp(grid, tt, ft) - np.interp(grid, ts, fs))) / scale if len(grid) else 0.0

    to_peak, to_onset = largest_difference(peak_time), largest_difference(onset)
    places = separation_place(args.single), separation_place(args.two)
    figure, ax = plt.subplots(figsize=(8, 5), constrained_layout=True)
    ax.plot(elongation(ts), fs / 1000.0, label="single scale (solids and MC-SPG)")
    ax.plot(elongation(tt), ft / 1000.0, "--", label="two scale (shells, meso solids and MC-SPG)")
    if np.isfinite(onset):
        ax.axvline(elongation(onset), color="0.6", linewidth=0.8, label=f"first broken bond, t = {onset:.3f} ms")
    ax.set_xlabel("elongation [mm]")
    ax.set_ylabel("resultant force at the pulled end [kN]")
    ax.set_title("tension coupon: single-scale and two-scale models")
    ax.legend()
    ax.grid(alpha=0.3)
    figure.savefig(args.output, dpi=120)
    where = ["none" if p is None else f"|x| = {p:.2f} mm" for p in places]
    print(f"compare_coupon.py: peak force {scale / 1000:.2f} kN at t = {peak_time:.4f} ms; largest difference "
          f"{to_peak:.2f} % of it up to the peak, {to_onset:.2f} % up to the first broken bond (t = {onset:.4f} ms); "
          f"separated at: single scale {where[0]}, two scale {where[1]}; written to {args.output}")
    if args.check is None:
        return
    onsets = first_break(args.single), first_break(args.two)
    if not np.isfinite(onset) or max(to_peak, to_onset) > args.check:
        sys.exit(f"compare_coupon.py: the curves differ by {max(to_peak, to_onset):.2f} % up to the first broken bond "
                 f"(t = {onset:.4f} ms; more than {args.check} %)")
    # 5 %: the bars neck alike, so their first bonds break at nearly one elongation (2 % apart measured).
    if abs(onsets[1] - onsets[0]) > 0.05 * onsets[0]:
        sys.exit(f"compare_coupon.py: first broken bond at {onsets[0]:.4f} ms (single scale) against {onsets[1]:.4f} ms (two scale)")
    if any(p is None or p > SPG_HALF_LENGTH for p in places):
        sys.exit(f"compare_coupon.py: the bars do not both separate inside the SPG zone (|x| < {SPG_HALF_LENGTH} mm): {where}")


if __name__ == "__main__":
    main()
