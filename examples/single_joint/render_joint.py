#!/usr/bin/env python3
"""Pictures of a single-joint run (examples/single_joint) from twoscale's output:

  joint.png        the torn sheets around the bolt, each seen from above (meso particles coloured by
                   effective plastic strain, failed particles black, solid rings grey, the shells as
                   outlines), and a section through the bolt along the pull (meso nodes and shell
                   mid-surfaces with their thickness) that shows the coupling interface
  joint_force.png  the joint force of jntforc.csv (fx, the lower sheet's load on the bolt) and the
                   broken bonds against the sheets' relative displacement

Usage: render_joint.py RESULTS_DIR [--frame N] [--speed V] [-o DIR]
(the last frame by default; V the pull speed of each edge, 10 mm/ms; needs python3-h5py and
python3-matplotlib, which scripts/setup installs)
"""
import argparse
import csv
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402


def read_meso(results, frame):
    with h5py.File(f"{results}/fields_meso_1.h5", "r") as f:
        frames = sorted(int(k) for k in f["frames"])
        frame = frames[-1] if frame is None else frame
        if frame not in frames:
            sys.exit(f"render_joint.py: no frame {frame} in {results}/fields_meso_1.h5 (frames {frames[0]}-{frames[-1]})")
        g = f[f"frames/{frame}"]
        return dict(time=g.attrs["time"], x=g["position"][()], x0=f["frames/0/position"][()], particles=f["mesh/particle_node"][()],
                    strain=g["particle_plastic_strain"][()], failed=g["particle_failed"][()],
                    solids=f["mesh/solid_connectivity"][()]), frame


def read_shells(results, frame):
    with h5py.File(f"{results}/fields.h5", "r") as f:
        g = f[f"frames/{frame}"]
        return g["position"][()], g["thickness"][()], f["mesh/connectivity"][()], f["frames/0/position"][()]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", help="the folder twoscale run wrote")
    parser.add_argument("--frame", type=int, help="frame number (default: the last)")
    parser.add_argument("--speed", type=float, default=10.0, help="pull speed of each edge, mm/ms (default 10)")
    parser.add_argument("-o", "--output", default=".", help="folder for the PNGs (default: here)")
    args = parser.parse_args()
    m, frame = read_meso(args.results, args.frame)
    shell_x, thickness, quads, shell_x0 = read_shells(args.results, frame)
    x, x0, p = m["x"], m["x0"], m["particles"]
    centre = x0[p].mean(axis=0)
    lower = x0[:, 2] < centre[2]  # the sheets, by where their nodes started
    top = max(np.percentile(m["strain"], 99), 1e-3)
    norm = matplotlib.colors.Normalize(0.0, top)
    figure = plt.figure(figsize=(12, 7.5), constrained_layout=True)
    grid = figure.add_gridspec(2, 2, height_ratios=[2.2, 1])
    shell_lower = shell_x0[:, 2][quads].mean(axis=1) < centre[2]
    solid_nodes = np.setdiff1d(np.unique(m["solids"]), p)
    for k, (sheet, name) in enumerate(((lower, "lower sheet (pulled -x)"), (~lower, "upper sheet (pulled +x)"))):
        ax = figure.add_subplot(grid[0, k])
        mine = shell_lower if k == 0 else ~shell_lower
        ax.add_collection(PolyCollection(shell_x[quads[mine]][:, :, :2], facecolors="none", edgecolors="0.75", linewidths=0.4))
        s = solid_nodes[sheet[solid_nodes]]
        ax.scatter(x[s, 0], x[s, 1], s=2, c="0.6", linewidths=0)
        q = sheet[p]
        colours = np.where(m["failed"][q, None] > 0, [[0.0, 0.0, 0.0, 1.0]], plt.get_cmap("viridis")(norm(m["strain"][q])))
        ax.scatter(x[p[q], 0], x[p[q], 1], s=4, c=colours, linewidths=0)
        ax.set_xlim(centre[0] - 16, centre[0] + 16), ax.set_ylim(centre[1] - 12, centre[1] + 12)
        ax.set_aspect("equal"), ax.set_title(name), ax.set_xlabel("x [mm]"), ax.set_ylabel("y [mm]")
    figure.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=figure.axes, shrink=0.6,
                    label="effective plastic strain (failed particles black)")
    # The section y = centre: meso nodes within half a spacing, and the shells' bands.
    ax = figure.add_subplot(grid[1, :])
    band = np.abs(x0[:, 1] - centre[1]) < 0.3
    for quad, t in zip(quads, thickness):  # the shells the section crosses, as bands of their thickness
        y0 = shell_x0[quad][:, 1]
        if not y0.min() <= centre[1] <= y0.max():
            continue
        corners = shell_x[quad][np.argsort(shell_x0[quad][:, 0])]
        a, b = corners[:2].mean(axis=0), corners[2:].mean(axis=0)  # the left and right edges' midpoints
        ax.add_collection(PolyCollection([[[a[0], a[2] - t / 2], [b[0], b[2] - t / 2], [b[0], b[2] + t / 2], [a[0], a[2] + t / 2]]],
                                         facecolors="0.85", edgecolors="0.6", linewidths=0.3))
    ax.scatter(x[band & lower, 0], x[band & lower, 2], s=3, c="tab:blue", linewidths=0, label="meso, lower sheet")
    ax.scatter(x[band & ~lower, 0], x[band & ~lower, 2], s=3, c="tab:red", linewidths=0, label="meso, upper sheet")
    ax.set_xlim(centre[0] - 25, centre[0] + 25), ax.set_ylim(centre[2] - 4, centre[2] + 4)
    ax.set_title("section through the bolt along the pull: meso nodes on the shells (grey, at their thickness)")
    ax.set_xlabel("x [mm]"), ax.set_ylabel("z [mm]"), ax.legend(loc="upper left", markerscale=4)
    figure.suptitle(f"single joint, t = {m['time']:.3f} ms")
    os.makedirs(args.output, exist_ok=True)
    figure.savefig(f"{args.output}/joint.png", dpi=110)
    # The joint force against the relative displacement of the sheets' edges (2 v t).
    with open(f"{args.results}/jntforc.csv") as f:
        rows = [r for r in csv.DictReader(f) if r["joint"] == "1"]
    t = np.array([float(r["time"]) for r in rows])
    fx = np.array([-float(r["fx"]) for r in rows]) / 1000.0
    broken = np.array([int(r["broken_bonds"]) for r in rows])
    figure, ax = plt.subplots(figsize=(7, 4.2), constrained_layout=True)
    ax.plot(2 * args.speed * t, fx, color="tab:blue")
    ax.set_xlabel("relative displacement of the sheets' edges [mm]"), ax.set_ylabel("joint force -fx [kN]", color="tab:blue")
    twin = ax.twinx()
    twin.plot(2 * args.speed * t, broken, color="tab:red", linestyle="--")
    twin.set_ylabel("broken bonds", color="tab:red")
    peak = int(np.argmax(fx))
    ax.set_title(f"single joint: peak {fx[peak]:.1f} kN at t = {t[peak]:.3f} ms")
    figure.savefig(f"{args.output}/joint_force.png", dpi=110)
    print(f"render_joint.py: frame {frame} (t = {m['time']:.4g} ms); peak joint force {fx[peak]:.2f} kN at t = {t[peak]:.4g} ms; "
          f"{broken[-1]} bonds broken; written {args.output}/joint.png and joint_force.png")


if __name__ == "__main__":
    main()
