#!/usr/bin/env python3
"""Runs the coupon tests of examples/joint_coupons (lap shear, cross tension, coach peel) for a
bolt, a screw and a spot weld, and says how each joint failed:

  for each family and coupon: jointgen puts the joint at the coupon's site (make_coupons.py),
  twoscale runs it to the deck's end time (a finished run is not run again), and from its output:
  - the joint's force: the lower sheet's load on the joint along the pull (jntforc.csv: on the
    fastener for a bolt or screw, on the meso domain at its coupling for a weld), against the
    grips' separation (each grip at 10 mm/ms after make_coupons.py's ramp); the upper sheet's
    grips' reaction (bndout.csv, what a test machine reads) carries the strips' inertia besides;
  - peak force, separation at the peak, and at failure (the force below 10 % of its peak after
    it; "-" where it never falls that low);
  - where the bonds broke (fields_meso_1.h5, start against end, counted at the particles that
    lost them), by meso part: the nugget, each sheet's heat-affected ring, each sheet's SPG ring;
    and the failure mode that follows from it (MODES below);
  - the energy balance (worst energy_ratio of glstat.csv once work has been done).
Writes DIR/coupons.md (the table), DIR/coupons.csv, DIR/<coupon>_force.png (the three families'
force curves) and DIR/<coupon>_torn.png (where each joint tore: its particles at their start by
the bonds they lost).

Usage: run_coupons.py [--jointgen BIN] [--twoscale BIN] [--resolution R] [--jobs N] [--only CASE ...] [--check] -o DIR
  CASE: family_coupon, e.g. weld_cross_tension (default: all ten: three families in three
        coupons, and the 3 mm weld in lap shear as weld-3_lap_shear)
  --jobs N  cases run at once, each on its share of the cores (default 1)
  --no-run  only read the results there are (a run stopped early is read up to where it got)
  --check  exits 1 unless every case ends normally with energy within 1 % and fails in its
           textbook mode (EXPECTED below)
(needs python3-h5py and python3-matplotlib, which scripts/setup installs)
"""
import argparse
import concurrent.futures
import csv
import math
import os
import re
import subprocess
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_coupons  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FAMILIES = {"bolt": ("add-bolt", "M6"), "screw": ("add-screw", "M6"), "weld": ("add-weld", "5"), "weld-3": ("add-weld", "3")}
COUPONS = ("lap_shear", "cross_tension", "coach_peel")
# A family run in some coupons only: the 3 mm weld, below the critical diameter, where the lap
# shear's failure mode turns (interfacial instead of pull-out).
ONLY_IN = {"weld-3": ("lap_shear",)}
# The textbook failure mode of each case (a 5 mm weld in 1 mm sheet is above the critical nugget
# diameter of about 4 sqrt(t) = 4 mm, so it pulls out in every coupon, and a 3 mm one below it
# shears through its nugget at the faying surface in lap shear; a bolt bears and shears out in
# lap shear and pulls through the sheets in the normal and peel loads; a screw tears the sheet
# under its head, its thread's sheet holding).
EXPECTED = {
    ("bolt", "lap_shear"): "shear-out", ("bolt", "cross_tension"): "pull-through", ("bolt", "coach_peel"): "pull-through",
    ("screw", "lap_shear"): "shear-out", ("screw", "cross_tension"): "pull-through", ("screw", "coach_peel"): "pull-through",
    ("weld", "lap_shear"): "pull-out", ("weld", "cross_tension"): "pull-out", ("weld", "coach_peel"): "pull-out",
    ("weld-3", "lap_shear"): "interfacial",
}


# Where a joint fails well before its coupon deck's end, its run stops sooner: a torn joint runs
# at a shorter step (its torn particles held at half the first by the decks' MSFAC, or less where
# elements beside them set it), so the rest of the deck's time would cost more than the whole
# failure. Measured: with the particles' mode control the 3 mm weld's lap shear has failed (force
# below a tenth of its peak) by 0.12 ms and the 5 mm weld's has not by 0.1 ms (before the control
# both had by 0.08 ms); the screw's cross tension by 0.44 ms.
END_TIME = {("weld", "lap_shear"): 0.2, ("weld-3", "lap_shear"): 0.2, ("screw", "cross_tension"): 0.47}


def separation(t):
    """The grips' separation at times t: each grip ramps to make_coupons.SPEED over make_coupons.RAMP."""
    t, ramp = np.asarray(t, dtype=float), make_coupons.RAMP
    return 2.0 * make_coupons.SPEED * np.where(t < ramp, t * t / (2.0 * ramp), t - 0.5 * ramp)


def run_case(args, family, coupon, folder, threads):
    """Makes and runs one case unless its results say it ended normally (or --no-run); returns
    the results folder (None when --no-run finds none)."""
    results = os.path.join(folder, "results")
    log = os.path.join(results, "messages.log")
    if args.no_run:
        return results if os.path.exists(os.path.join(results, "jntforc.csv")) else None
    if os.path.exists(log) and "normal termination" in open(log).read():
        return results
    os.makedirs(folder, exist_ok=True)
    command, size = FAMILIES[family]
    site = ",".join(f"{c:g}" for c in make_coupons.coupon(coupon)[1])
    deck = os.path.join(folder, "joined.k")
    subprocess.run([args.jointgen, command, os.path.join(HERE, f"{coupon}.k"), "--at", site, "--type", size,
                    "--resolution", args.resolution, "-o", deck], check=True, stdout=subprocess.DEVNULL)
    end = ["--end-time", str(END_TIME[family, coupon])] if (family, coupon) in END_TIME else []
    subprocess.run([args.twoscale, "run", deck, "-o", results, "--quiet", "--threads", str(threads)] + end, check=True)
    return results


def machine_force(results, coupon):
    """Time and the upper sheet's grips' reaction along their pull (what a test machine reads)."""
    upper = {sid: pull for sid, sheet, _, pull in make_coupons.grips(coupon) if sheet == 1}
    total = {}
    for row in csv.DictReader(open(os.path.join(results, "bndout.csv"))):
        if row["kind"] == "prescribed" and int(row["set"]) in upper:
            pull = upper[int(row["set"])]
            force = sum(float(row[c]) * p for c, p in zip(("fx", "fy", "fz"), pull))
            total[float(row["time"])] = total.get(float(row["time"]), 0.0) + force
    times = np.array(sorted(total))
    return times, np.array([total[t] for t in times])


def joint_force(results, coupon):
    """Time and the lower sheet's load on the joint along the upper sheet's pull, reversed (jntforc.csv)."""
    pull = [pull for _, sheet, _, pull in make_coupons.grips(coupon) if sheet == 1][0]
    rows = [r for r in csv.DictReader(open(os.path.join(results, "jntforc.csv"))) if r["joint"] == "1"]
    return (np.array([float(r["time"]) for r in rows]),
            np.array([-sum(float(r[c]) * p for c, p in zip(("fx", "fy", "fz"), pull)) for r in rows]))


def part_roles(folder):
    """Meso part id -> role ("nugget", "haz 1", "spg 2", ...) from the joint's *PART titles."""
    roles, lines = {}, open(os.path.join(folder, "joined.joints", "joint_1.k")).read().splitlines()
    for i, text in enumerate(lines[:-2]):
        if text.strip().upper() == "*PART":
            title, pid = lines[i + 1], int(lines[i + 2][:10])
            sheet = re.search(r"sheet (\d)", title)
            if "nugget" in title:
                roles[pid] = "nugget"
            elif "heat-affected" in title:
                roles[pid] = f"haz {sheet.group(1)}"
            elif "MC-SPG ring" in title:
                roles[pid] = f"spg {sheet.group(1)}"
    return roles


def lost_bonds(folder, results, coupon):
    """Bonds lost by role, and (for the lap) the sheets' lost bonds ahead of and behind the joint."""
    with h5py.File(os.path.join(results, "fields_meso_1.h5"), "r") as f:
        frames = sorted(int(k) for k in f["frames"])
        lost = f[f"frames/{frames[0]}/particle_intact_bonds"][()] - f[f"frames/{frames[-1]}/particle_intact_bonds"][()]
        part, x = f["mesh/particle_part_id"][()], f["mesh/coordinates"][()][f["mesh/particle_node"][()]]
        start = f[f"frames/{frames[0]}/position"][()][f["mesh/particle_node"][()]]
    roles = part_roles(folder)
    by_role = {}
    for pid, role in roles.items():
        by_role[role] = int(lost[part == pid].sum())
    site = make_coupons.coupon(coupon)[1]
    ahead = {}
    if coupon == "lap_shear":  # each sheet is pulled towards its free end: the lower one -x, the upper +x
        for sheet, sign in (("1", +1.0), ("2", -1.0)):
            mine = np.isin(part, [p for p, r in roles.items() if r.endswith(sheet)])
            front = (x[:, 0] - site[0]) * sign > 0.0
            ahead[sheet] = (int(lost[mine & front].sum()), int(lost[mine & ~front].sum()))
    return by_role, ahead, dict(x0=start, lost=lost, part=part)


def failure_mode(family, by_role, ahead):
    """The failure mode the lost bonds say: for a weld, where most of them are (the nugget:
    interfacial; a heat-affected ring: pull-out of that sheet; beyond: a sheet tear); for a bolt
    or screw, shear-out where the lap's sheets tore ahead of the fastener (three times more than
    behind), else pull-through of the sheets that lost at least a fifth of the bonds."""
    total = sum(by_role.values())
    if total == 0:
        return "none"
    if family.startswith("weld"):
        nugget = by_role.get("nugget", 0)
        haz = {s: by_role.get(f"haz {s}", 0) for s in "12"}
        if nugget >= max(haz.values()) and nugget > 0.3 * total:
            return "interfacial"
        if sum(haz.values()) > 0.5 * total:
            return "pull-out"
        return "sheet tear"
    torn = [s for s in "12" if by_role.get(f"spg {s}", 0) >= 0.2 * total]
    if ahead and all(ahead[s][0] >= 3 * ahead[s][1] for s in torn):
        return "shear-out"
    return "pull-through"


def sheets_torn(by_role):
    total = max(1, sum(by_role.values()))
    return "+".join({"1": "lower", "2": "upper"}[s] for s in "12"
                    if sum(v for r, v in by_role.items() if r.endswith(s)) >= 0.2 * total) or "-"


def analyse(family, coupon, folder, results):
    times, force = joint_force(results, coupon)
    disp = separation(times)
    grip_force = machine_force(results, coupon)[1]
    k = int(np.argmax(force))
    after = np.flatnonzero((np.arange(len(force)) > k) & (force < 0.1 * force[k]))
    glstat = list(csv.DictReader(open(os.path.join(results, "glstat.csv"))))
    worst = max([abs(float(r["energy_ratio"]) - 1.0) for r in glstat if float(r["external_work"]) > 1.0] or [0.0])
    by_role, ahead, particles = lost_bonds(folder, results, coupon)
    return dict(family=family, coupon=coupon, peak=float(force[k]), at_peak=float(disp[k]), grip_peak=float(grip_force.max()),
                failure=float(disp[after[0]]) if len(after) else math.nan, mode=failure_mode(family, by_role, ahead),
                torn=sheets_torn(by_role), lost=sum(by_role.values()), by_role=by_role, energy=worst,
                normal="normal termination" in open(os.path.join(results, "messages.log")).read(),
                curve=(disp, force), particles=particles)


def plot_forces(cases, coupon, path):
    figure, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for c in cases:
        disp, force = c["curve"]
        ax.plot(disp, force / 1000.0, label=f"{c['family']}: {c['mode']}, peak {c['peak'] / 1000:.2f} kN")
    ax.set_xlabel("grip separation [mm]")
    ax.set_ylabel("joint force along the pull [kN]")
    welds = " and ".join(FAMILIES[c["family"]][1] for c in cases if c["family"].startswith("weld"))
    joints = "bolt M6, screw M6" + (f", spot weld {welds} mm" if welds else "")
    ax.set_title(f"{coupon.replace('_', ' ')}: {joints} (1 mm steel sheets)")
    ax.grid(alpha=0.3)
    ax.legend()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def plot_torn(cases, coupon, path):
    """Where each joint tore: its particles at their start, seen along the joint's axis, coloured
    by the bonds each lost (each lower-sheet particle left, each upper-sheet one right of the
    other's, so that both sheets show)."""
    figure, axes = plt.subplots(1, len(cases), figsize=(5 * len(cases), 3.2), constrained_layout=True, squeeze=False)
    site = make_coupons.coupon(coupon)[1]
    for ax, c in zip(axes[0], cases):
        p = c["particles"]
        upper = p["x0"][:, 2] > site[2]
        for sheet, shift in ((~upper, -11.0), (upper, 11.0)):
            points = ax.scatter(p["x0"][sheet, 0] - site[0] + shift, p["x0"][sheet, 1] - site[1], c=np.minimum(p["lost"][sheet], 10),
                                cmap="viridis", vmin=0, vmax=10, s=3)
        ax.set_aspect("equal")
        ax.set_title(f"{c['family']}: {c['mode']}, lower sheet | upper sheet", fontsize=10)
        ax.set_xticks([])
        ax.set_yticks([])
    figure.colorbar(points, ax=axes[0].tolist(), label="bonds lost per particle (10 or more: yellow)")
    figure.suptitle(f"{coupon.replace('_', ' ')}: where the joints tore (particles at their start)")
    figure.savefig(path, dpi=100)
    plt.close(figure)


def write_tables(cases, out):
    number = lambda v, f: "-" if not math.isfinite(v) else format(v, f)
    with open(os.path.join(out, "coupons.csv"), "w") as stream:
        stream.write("family,coupon,peak_force_N,separation_at_peak_mm,separation_at_failure_mm,mode,sheets_torn,bonds_lost,"
                     "energy_error,peak_grip_force_N\n")
        for c in cases:
            stream.write(f"{c['family']},{c['coupon']},{c['peak']:.1f},{c['at_peak']:.3f},{number(c['failure'], '.3f')},"
                         f"{c['mode']},{c['torn']},{c['lost']},{c['energy']:.2e},{c['grip_peak']:.1f}\n")
    with open(os.path.join(out, "coupons.md"), "w") as stream:
        stream.write("| joint | coupon | peak force | at | failed at | failure mode | sheets torn | bonds lost (nugget / HAZ / SPG rings) |\n")
        stream.write("|---|---|---|---|---|---|---|---|\n")
        for c in cases:
            r = c["by_role"]
            haz = sum(v for k, v in r.items() if k.startswith("haz"))
            spg = sum(v for k, v in r.items() if k.startswith("spg"))
            stopped = "" if c["normal"] else f" (stopped at {c['curve'][0][-1]:.1f} mm)"
            stream.write(f"| {c['family']} | {c['coupon'].replace('_', ' ')}{stopped} | {c['peak'] / 1000:.2f} kN | {c['at_peak']:.2f} mm | "
                         f"{number(c['failure'], '.2f')}{'' if not math.isfinite(c['failure']) else ' mm'} | {c['mode']} | {c['torn']} | "
                         f"{r.get('nugget', 0)} / {haz} / {spg} |\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--jointgen", default="jointgen")
    parser.add_argument("--twoscale", default="twoscale")
    parser.add_argument("--resolution", default="coarse")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--no-run", action="store_true", help="only read the results there are")
    parser.add_argument("--only", nargs="*", help="cases to run, e.g. bolt_lap_shear")
    parser.add_argument("--check", action="store_true", help="fail unless every case fails in its textbook mode")
    parser.add_argument("-o", "--output", required=True)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    wanted = [(f, c) for c in COUPONS for f in FAMILIES
              if c in ONLY_IN.get(f, COUPONS) and (not args.only or f"{f}_{c}" in args.only)]
    folder = {case: os.path.join(args.output, f"{case[0]}_{case[1]}") for case in wanted}
    threads = max(1, (os.cpu_count() or 1) // max(1, args.jobs))
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = dict(zip(wanted, pool.map(lambda case: run_case(args, *case, folder[case], threads), wanted)))
    cases = []
    for family, coupon in wanted:
        if results[family, coupon] is None:
            continue
        cases.append(analyse(family, coupon, folder[family, coupon], results[family, coupon]))
        c = cases[-1]
        failed = "not failed" if math.isnan(c["failure"]) else f"failed at {c['failure']:.2f} mm"
        print(f"{family} {coupon}: peak {c['peak']:.0f} N at {c['at_peak']:.2f} mm, {failed}, "
              f"{c['mode']} ({c['torn']}), bonds lost {c['by_role']}, energy within {c['energy']:.2g}", flush=True)
    for coupon in COUPONS:
        mine = [c for c in cases if c["coupon"] == coupon]
        if mine:
            plot_forces(mine, coupon, os.path.join(args.output, f"{coupon}_force.png"))
            plot_torn(mine, coupon, os.path.join(args.output, f"{coupon}_torn.png"))
    write_tables(cases, args.output)
    if not args.check:
        return
    wrong = [f"{c['family']} {c['coupon']}: {why}" for c in cases for why in (
        ["no normal termination"] if not c["normal"] else []) + (
        [f"energy off by {c['energy']:.2g} (more than 1 %)"] if c["energy"] > 0.01 else []) + (
        [f"{c['mode']}, not {EXPECTED[c['family'], c['coupon']]}"] if c["mode"] != EXPECTED[c["family"], c["coupon"]] else []) + (
        ["not failed by the end (force above 10 % of its peak)"] if not math.isfinite(c["failure"]) else [])]
    if wrong:
        sys.exit("run_coupons.py: " + "; ".join(wrong))


if __name__ == "__main__":
    main()
