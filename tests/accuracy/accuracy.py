#!/usr/bin/env python3
"""Run time against error: the tension coupon (examples/tension_coupon) and the single joint
(examples/single_joint) at each resolution level and subcycling setting, timed, and compared with
the finest two-scale result of the same model (and, for the coupon, with the single-scale model of
the same level).

  - coupon levels: mesh spacing 1.0, 0.5 (the example's) and 0.25 mm (make_coupon.py --spacing);
  - single-joint levels: the joint database's coarse, medium and fine M6 bolt (jointgen
    --resolution; 0.5, 0.35, 0.25 mm);
  - subcycling: "auto" (the solver's default: as many meso substeps per macro step as the steps
    allow) and "off" (*CONTROL_TWOSCALE NSMAX = 1: the macro model at the meso step); the finest
    level, the reference, with "auto" only.

Errors, all relative to the reference: peak force; the force curve's L2 error over the pulled
displacement, sqrt(int (F - F_ref)^2 du / int F_ref^2 du) over the first 90 % of the earlier
failure displacement of the two; failure displacement (where the force first falls below 10 % of its peak after the peak). Force: the
coupon's right end (bndout.csv, set 2, fx), the joint's force (jntforc.csv, joint 1, -fx).
Displacement: the prescribed motion's (a ramp over 0.01 ms to full speed: 40 mm/ms of elongation
for the coupon, 20 mm/ms between the single joint's two edges).

Writes DIR/accuracy.csv, DIR/accuracy.md (the table) and DIR/accuracy.png (error against run
time). Runs one at a time, each with the threads OMP_NUM_THREADS allows.

Usage: accuracy.py --twoscale BIN --jointgen BIN --source REPO --out DIR [--models coupon joint]
                   [--levels coarse medium fine] [--force]
       accuracy.py --self-test      (checks the error measures on curves with known answers)
(needs the Debian python3 with numpy and matplotlib: /usr/bin/python3)
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import time

import numpy as np

RAMP = 0.01  # ms: both decks reach full speed over the first 0.01 ms
COUPON_SPACING = {"coarse": 1.0, "medium": 0.5, "fine": 0.25}
SUBCYCLING = {"auto": None, "off": 1}  # name -> *CONTROL_TWOSCALE NSMAX (None: the deck's default)
FAILED_BELOW = 0.1  # of the peak: the force has dropped, the part or joint has failed


def displacement(t, speed):
    """The prescribed displacement at times t for a ramp to `speed` over RAMP, then constant."""
    t = np.asarray(t, dtype=float)
    return np.where(t < RAMP, speed * t * t / (2.0 * RAMP), speed * (t - 0.5 * RAMP))


def failure_displacement(u, f):
    """The first displacement after the peak where the force is below FAILED_BELOW of the peak."""
    k = int(np.argmax(f))
    below = np.flatnonzero(f[k:] < FAILED_BELOW * f[k])
    return float(u[k + below[0]]) if len(below) else None


def curve_errors(u, f, u_ref, f_ref):
    """Relative peak force error and L2 force-curve error of (u, f) against (u_ref, f_ref), the
    latter over the first 90 % of the earlier failure displacement of the two (how far apart they
    fail is that displacement's error; the drop and the ringing after it are not a measure of the
    load path) or up to the shorter run's end."""
    peak = abs(f.max() - f_ref.max()) / f_ref.max()
    failures = [d for d in (failure_displacement(u, f), failure_displacement(u_ref, f_ref)) if d is not None]
    end = min(u[-1], u_ref[-1], 0.9 * min(failures) if failures else math.inf)
    grid = np.linspace(0.0, end, 2001)
    a, b = np.interp(grid, u, f), np.interp(grid, u_ref, f_ref)
    l2 = math.sqrt(np.trapz((a - b) ** 2, grid) / np.trapz(b ** 2, grid))
    return peak, l2


def relative(value, reference):
    if value is None or reference is None:
        return None
    return abs(value - reference) / reference


def self_test():
    """The measures on curves whose answers are known in closed form."""
    u = np.linspace(0.0, 1.0, 501)
    ref = u.copy()  # rising to the end: no failure, the whole curve compared
    peak, l2 = curve_errors(u, 1.1 * ref, u, ref)
    assert abs(peak - 0.1) < 1e-9 and abs(l2 - 0.1) < 1e-6, (peak, l2)  # a 10 % scaled curve: 10 % both
    # Shifted down by s: L2 error^2 = s^2 / int u^2 du = 3 s^2; here s = 0.01.
    _, l2 = curve_errors(u, ref - 0.01, u, ref)
    assert abs(l2 - math.sqrt(3.0) * 0.01) < 1e-5, l2
    # Only over the first 90 % of the earlier failure (this tent fails at u = 0.95): a curve equal
    # to the reference until u = 0.86, different after, has no error.
    tent = np.where(u < 0.5, 2.0 * u, 2.0 * (1.0 - u))
    later = np.where(u < 0.86, tent, 0.5)
    _, l2 = curve_errors(u, later, u, tent)
    assert l2 < 1e-12, l2
    # A force that rises to 1 at u = 0.5 and falls linearly to 0 at u = 1: below 0.1 past u = 0.95
    # (the grid's first point there, 0.95 itself, lands a rounding error below).
    tri = np.where(u < 0.5, 2.0 * u, 2.0 * (1.0 - u))
    assert abs(failure_displacement(u, tri) - 0.95) < 0.0021, failure_displacement(u, tri)
    assert failure_displacement(u, np.minimum(2.0 * u, 1.0)) is None
    # The ramp: continuous at RAMP, speed * (t - RAMP / 2) after it.
    assert abs(displacement([RAMP], 20.0)[0] - 0.1) < 1e-12 and abs(displacement([0.1], 20.0)[0] - 1.9) < 1e-12
    print("accuracy.py: self-test passed")


def with_subcycling(deck, nsmax, target):
    """`deck` included from a new main file that adds *CONTROL_TWOSCALE NSMAX = nsmax."""
    with open(target, "w") as f:
        f.write("*KEYWORD\n*INCLUDE\n" + os.path.abspath(deck) + "\n"
                "$    TSSFM     NSMAX     NSFIX      DIST\n*CONTROL_TWOSCALE\n"
                f"{0.0:10.4g}{nsmax:10d}{0:10d}{0:10d}\n*END\n")
    return target


def read_force(results, model):
    """(time, force) of the run in `results`: the coupon's right end or the joint's force."""
    t, f = [], []
    if model == "coupon":
        for r in csv.DictReader(open(os.path.join(results, "bndout.csv"))):
            if r["kind"] == "prescribed" and r["set"] == "2":
                t.append(float(r["time"])), f.append(float(r["fx"]))
    else:
        for r in csv.DictReader(open(os.path.join(results, "jntforc.csv"))):
            if r["joint"] == "1":
                t.append(float(r["time"])), f.append(-float(r["fx"]))
    return np.array(t), np.array(f)


def counts(results):
    """Particles and hexahedra of the meso model, from messages.log."""
    log = open(os.path.join(results, "messages.log")).read()
    particles = sum(int(line.split("SPG particles ")[1].split()[0]) for line in log.splitlines() if "SPG particles " in line)
    model = re.search(r"nodes \d+, shells \d+, solids (\d+),", log)
    return particles, int(model.group(1)) if model else 0


class Study:
    def __init__(self, args):
        self.args = args
        self.examples = os.path.join(args.source, "examples")
        os.makedirs(args.out, exist_ok=True)

    def deck(self, model, level, kind):
        """The deck of one model at one level: kind "two" (two-scale) or "single" (coupon only)."""
        folder = os.path.join(self.args.out, "decks")
        os.makedirs(folder, exist_ok=True)
        if model == "coupon":
            path = os.path.join(folder, f"coupon_{kind}_{level}.k")
            flags = ["--spacing", str(COUPON_SPACING[level])] + (["--two-scale"] if kind == "two" else [])
            text = subprocess.run([sys.executable, os.path.join(self.examples, "tension_coupon", "make_coupon.py")] + flags,
                                  check=True, capture_output=True, text=True).stdout
            open(path, "w").write(text)
            return path
        path = os.path.join(folder, f"joint_{level}.k")
        if self.args.force or not os.path.exists(path):  # the database may have changed
            subprocess.run([self.args.jointgen, "add-bolt", os.path.join(self.examples, "single_joint", "single_joint_shells.k"),
                            "--at", "45,15,0.5", "--type", "M6", "--resolution", level, "-o", path],
                           check=True, stdout=subprocess.DEVNULL)
        return path

    def run(self, name, deck):
        """Runs `deck` into DIR/runs/name unless a run that ended is there; returns (results, wall
        s, exit code). A numerical failure (exit 3) is a result of the study; anything else stops it."""
        results = os.path.join(self.args.out, "runs", name)
        stamp = os.path.join(results, "wall.json")
        if not self.args.force and os.path.exists(stamp):
            done = json.load(open(stamp))
            return results, done["wall_seconds"], done["exit"]
        start = time.time()
        rc = subprocess.run([self.args.twoscale, "run", deck, "-o", results, "--quiet"], stderr=subprocess.DEVNULL).returncode
        wall = time.time() - start
        if rc not in (0, 3):
            sys.exit(f"accuracy.py: {name}: twoscale run exit {rc} (see {results}/messages.log)")
        json.dump({"wall_seconds": wall, "exit": rc}, open(stamp, "w"))
        print(f"accuracy.py: {name}: {wall:.0f} s" + (" (numerical failure, exit 3)" if rc else ""), flush=True)
        return results, wall, rc

    def run_level(self, model, level):
        """The runs of one model at one level: two-scale with each subcycling setting (the
        reference level with the default only), and the single-scale coupon."""
        runs = []
        two = self.deck(model, level, "two")
        for sub, nsmax in SUBCYCLING.items():
            if nsmax is not None and level == self.args.levels[-1]:
                continue
            name = f"{model}_{level}_{sub}"
            deck = two if nsmax is None else with_subcycling(two, nsmax, os.path.join(self.args.out, "decks", name + ".k"))
            results, wall, rc = self.run(name, deck)
            runs.append({"model": model, "kind": "two-scale", "level": level, "subcycling": sub, "results": results, "wall": wall,
                         "exit": rc})
        if model == "coupon":
            results, wall, rc = self.run(f"coupon_{level}_single", self.deck(model, level, "single"))
            runs.append({"model": model, "kind": "single-scale", "level": level, "subcycling": "-", "results": results, "wall": wall,
                         "exit": rc})
        return runs

    def evaluate(self, model, runs):
        """Forces, displacements and the errors of one model's runs against its finest."""
        speed = 40.0 if model == "coupon" else 20.0
        for r in runs:
            t, f = read_force(r["results"], model)
            r["u"], r["f"] = displacement(t, speed), f
            r["particles"], r["solids"] = counts(r["results"])
            r["peak"], r["failure"] = f.max(), failure_displacement(r["u"], f)
            r["stopped_at"] = float(r["u"][-1]) if r["exit"] else None
        finest = [r for r in runs if r["kind"] == "two-scale" and r["subcycling"] == "auto"][-1]
        if finest["exit"]:
            sys.exit(f"accuracy.py: the reference run {finest['results']} stopped with a numerical failure")
        for r in runs:
            if r["exit"]:
                continue  # a run that stopped early: its errors would compare a different test
            r["reference"] = f"two-scale {finest['level']}"
            r["peak_error"], r["l2_error"] = curve_errors(r["u"], r["f"], finest["u"], finest["f"])
            r["failure_error"] = relative(r["failure"], finest["failure"])
            single = next((s for s in runs if s["kind"] == "single-scale" and s["level"] == r["level"]), None)
            if single and r["kind"] == "two-scale":
                r["single_peak_error"], r["single_l2_error"] = curve_errors(r["u"], r["f"], single["u"], single["f"])
        return runs


def fmt(v, spec=".2g"):
    return "-" if v is None else format(v, spec)


def write_outputs(runs, out):
    columns = ["model", "kind", "level", "subcycling", "exit", "particles", "solids", "wall", "peak", "failure", "reference", "peak_error",
               "l2_error", "failure_error", "single_peak_error", "single_l2_error"]
    with open(os.path.join(out, "accuracy.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["model", "kind", "level", "subcycling", "exit", "particles", "solids", "wall_s", "peak_force_N", "failure_displacement_mm",
                    "reference", "peak_error", "l2_error", "failure_displacement_error", "peak_error_vs_single_scale",
                    "l2_error_vs_single_scale"])
        for r in runs:
            w.writerow(["" if r.get(c) is None else r.get(c) for c in columns])
    lines = ["| model | kind | level | subcycling | particles | wall (s) | peak (kN) | failure at (mm) | peak error | "
             "L2 error | failure error | vs single scale: peak, L2 |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        single = f"{fmt(r.get('single_peak_error'))}, {fmt(r.get('single_l2_error'))}" if r.get("single_l2_error") is not None else "-"
        if r["exit"]:
            errors = f"stopped at {r['stopped_at']:.3g} mm (exit 3) | - | - | -"
        else:
            errors = f"{fmt(r['failure'], '.3g')} | {fmt(r['peak_error'])} | {fmt(r['l2_error'])} | {fmt(r['failure_error'])}"
        lines.append(f"| {r['model']} | {r['kind']} | {r['level']} | {r['subcycling']} | {r['particles']} | {r['wall']:.0f} | "
                     f"{r['peak'] / 1000:.2f} | {errors} | {single} |")
    threads = os.environ.get("OMP_NUM_THREADS", "all the cores")
    table = f"Each run on {threads} thread(s); wall times in seconds.\n\n" + "\n".join(lines) + "\n"
    open(os.path.join(out, "accuracy.md"), "w").write(table)
    print(table)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    styles = {("coupon", "auto"): "o-", ("coupon", "off"): "o--", ("joint", "auto"): "s-", ("joint", "off"): "s--"}
    for (model, sub), style in styles.items():
        pts = [r for r in runs if r["model"] == model and r["subcycling"] == sub and (r.get("l2_error") or 0) > 0]
        if pts:
            ax.loglog([r["wall"] for r in pts], [r["l2_error"] for r in pts], style,
                      label=f"{'tension coupon' if model == 'coupon' else 'single joint'}, subcycling {sub}")
            for r in pts:
                ax.annotate(r["level"], (r["wall"], r["l2_error"]), textcoords="offset points", fontsize=8,
                            xytext=(4, 4) if sub == "auto" else (4, -10))
    singles = [r for r in runs if r["kind"] == "single-scale" and (r.get("l2_error") or 0) > 0]
    if singles:
        ax.loglog([r["wall"] for r in singles], [r["l2_error"] for r in singles], "^:", label="tension coupon, single scale")
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("force-curve L2 error against the finest two-scale run")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "accuracy.png"), dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--self-test", action="store_true")
    parser.add_argument("--twoscale")
    parser.add_argument("--jointgen")
    parser.add_argument("--source", help="the repository")
    parser.add_argument("--out")
    parser.add_argument("--models", nargs="+", default=["coupon", "joint"], choices=["coupon", "joint"])
    parser.add_argument("--levels", nargs="+", default=["coarse", "medium", "fine"], choices=["coarse", "medium", "fine"],
                        help="coarsest first; the last is the reference")
    parser.add_argument("--force", action="store_true", help="run again what has run")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    if not (args.twoscale and args.jointgen and args.source and args.out):
        parser.error("--twoscale, --jointgen, --source and --out are needed")
    study = Study(args)
    runs = {model: [] for model in args.models}
    for level in args.levels:  # coarse first: a problem shows before the long runs
        for model in args.models:
            runs[model] += study.run_level(model, level)
    rows = []
    for model in args.models:
        rows += study.evaluate(model, runs[model])
    write_outputs(rows, args.out)


if __name__ == "__main__":
    main()
