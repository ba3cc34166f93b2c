#!/usr/bin/env python3
"""The deformed crash tube of each case of a study, side by side (like the paper's Fig. 12): the
shells of the last field frame in perspective, coloured by the mid-surface's effective plastic
strain (the joints' patches show as the low-strain discs along the flanges), each joint labelled
1-5, 1'-5' next to its meso domain's mean position.

Usage: render_tube.py STUDY_DIR [--cases case_I case_II] [-o crash_tube.png]
(STUDY_DIR: what `twoscale batch` wrote; needs python3-h5py and python3-matplotlib)
"""
import argparse
import glob
import os
import re

import h5py
import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

NAMES = {1: "1", 2: "2", 3: "3", 4: "4", 5: "5", 6: "1'", 7: "2'", 8: "3'", 9: "4'", 10: "5'"}


def last_frame(path):
    with h5py.File(path, "r") as f:
        last = max(int(k) for k in f["frames"])
        g = f[f"frames/{last}"]
        out = {"time": float(g.attrs["time"]), "position": g["position"][()]}
        if "connectivity" in f["mesh"]:
            out["quads"] = f["mesh/connectivity"][()]
            out["strain"] = g["plastic_strain_mid"][()]
        return out


def joints(results):
    """Joint id -> the mean position of its meso domain's nodes in the last frame."""
    found = {}
    for path in glob.glob(os.path.join(results, "fields_meso_*.h5")):
        joint = int(re.search(r"fields_meso_(\d+)\.h5$", path).group(1))
        found[joint] = last_frame(path)["position"].mean(axis=0)
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study")
    parser.add_argument("--cases", nargs="+", default=["case_I", "case_II"])
    parser.add_argument("-o", "--output", default="crash_tube.png")
    args = parser.parse_args()
    fig = plt.figure(figsize=(4.5 * len(args.cases) + 1.5, 7.0))
    frames = [last_frame(os.path.join(args.study, c, "results", "fields.h5")) for c in args.cases]
    top = max(float(np.percentile(f["strain"], 99.5)) for f in frames) or 1.0
    for k, (case, frame) in enumerate(zip(args.cases, frames)):
        ax = fig.add_subplot(1, len(args.cases), k + 1, projection="3d")
        x = frame["position"]
        quads = x[frame["quads"]]
        colours = plt.cm.viridis(np.clip(frame["strain"] / top, 0.0, 1.0))
        ax.add_collection3d(Poly3DCollection(quads, facecolors=colours, edgecolors="none"))
        for joint, at in sorted(joints(os.path.join(args.study, case, "results")).items()):
            ax.text(at[0] + (6.0 if at[0] > 0 else -10.0), at[1] - 8.0, at[2], NAMES.get(joint, str(joint)), fontsize=8,
                    zorder=10)
        lo, hi = x.min(axis=0), x.max(axis=0)
        ax.set_xlim(lo[0], hi[0]), ax.set_ylim(lo[1], hi[1]), ax.set_zlim(lo[2], hi[2])
        ax.set_box_aspect(hi - lo)
        ax.view_init(elev=20, azim=-60)
        ax.set_xlabel("x [mm]"), ax.set_ylabel("y [mm]"), ax.set_zlabel("z [mm]")
        ax.set_title(f"{case}, t = {frame['time']:.3g} ms")
    mappable = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(0.0, top))
    fig.colorbar(mappable, ax=fig.axes, shrink=0.6, label="effective plastic strain (mid-surface)")
    fig.savefig(args.output, dpi=110)
    print(f"render_tube.py: {', '.join(args.cases)} written to {args.output}")


if __name__ == "__main__":
    main()
