#!/usr/bin/env python3
"""Renders the coupon from a twoscale run's field output: a top view (width) and a side view
(thickness) of the deformed bar, coloured by effective plastic strain. Hexahedra are drawn by
their outer faces, particles as dots; particles flagged failed are black. For a two-scale run
the solids and particles come from the meso domain's file (fields_meso_1.h5) and the shells of
fields.h5 are drawn in grey at their thickness.

Usage: render_coupon.py RESULTS_DIR [--frame N] [-o coupon.png]
(the last frame by default; needs python3-h5py and python3-matplotlib, which scripts/setup installs)
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

# The six faces of an LS-DYNA hexahedron (node order 1-4 bottom, 5-8 top), outward.
FACES = np.array([[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]])


def outer_faces(connectivity):
    """The faces that belong to one element only, with that element's index."""
    count = {}
    for e, nodes in enumerate(connectivity):
        for face in FACES:
            key = tuple(sorted(nodes[face]))
            count.setdefault(key, []).append((e, nodes[face]))
    return [owners[0] for owners in count.values() if len(owners) == 1]


def view(ax, axes, faces, position, strain, particles, particle_strain, failed, norm):
    """One projection onto the coordinates `axes` (right, up), seen from the side their cross
    product points to: the faces turned that way, far ones drawn first."""
    towards = np.cross(np.eye(3)[axes[0]], np.eye(3)[axes[1]])  # the viewer's direction
    visible = [(e, q) for e, q in faces if np.cross(*(position[q[1:3]] - position[q[0]])[:, axes])[()] > 0]
    polygons = [position[q][:, axes] for _, q in visible]
    order = np.argsort([position[q].mean(axis=0) @ towards for _, q in visible])
    ax.add_collection(PolyCollection([polygons[i] for i in order], array=np.array([strain[visible[i][0]] for i in order]),
                                     cmap="viridis", norm=norm, edgecolors="none"))
    at = position[particles]
    order = np.argsort(at @ towards)
    colours = np.where(failed[order, None] > 0, [[0.0, 0.0, 0.0, 1.0]], plt.get_cmap("viridis")(norm(particle_strain[order])))
    ax.scatter(at[order, axes[0]], at[order, axes[1]], s=4, c=colours, linewidths=0)
    ax.set_aspect("equal")
    ax.autoscale_view()


def shell_outlines(path, frame):
    """Each shell as its quadrilateral (top view) and as the band of its thickness along x (side
    view, for shells in a plane z = const), from the macro domain's fields.h5."""
    with h5py.File(path, "r") as f:
        g = f[f"frames/{frame}"]
        position, thickness = g["position"][()], g["thickness"][()]
        connectivity = f["mesh/connectivity"][()]
    out = []
    for quad, t in zip(connectivity, thickness):
        corners = position[quad]
        x0, x1, z = corners[:, 0].min(), corners[:, 0].max(), corners[:, 2].mean()
        out.append((corners, np.array([[x0, z - t / 2], [x1, z - t / 2], [x1, z + t / 2], [x0, z + t / 2]])))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", help="the folder twoscale run wrote (with fields.h5)")
    parser.add_argument("--frame", type=int, help="frame number (default: the last)")
    parser.add_argument("-o", "--output", default="coupon.png", help="PNG to write (default coupon.png)")
    args = parser.parse_args()
    two_scale = os.path.exists(f"{args.results}/fields_meso_1.h5")
    solids_file = f"{args.results}/fields_meso_1.h5" if two_scale else f"{args.results}/fields.h5"
    with h5py.File(solids_file, "r") as f:
        frames = sorted(int(k) for k in f["frames"])
        frame = frames[-1] if args.frame is None else args.frame
        if frame not in frames:
            sys.exit(f"render_coupon.py: {solids_file} has no frame {frame} (frames {frames[0]}-{frames[-1]})")
        g = f[f"frames/{frame}"]
        time = g.attrs["time"]
        position = g["position"][()]
        connectivity = f["mesh/solid_connectivity"][()]
        strain = g["solid_plastic_strain"][()]
        particles = f["mesh/particle_node"][()]
        particle_strain = g["particle_plastic_strain"][()]
        failed = g["particle_failed"][()]
    shells = shell_outlines(f"{args.results}/fields.h5", frame) if two_scale else []
    # Elements of the SPG zone are drawn by their particles: leave their faces out.
    particle_node = np.zeros(len(position), bool)
    particle_node[particles] = True
    hexahedra = [e for e in range(len(connectivity)) if not particle_node[connectivity[e]].all()]
    faces = outer_faces(connectivity[hexahedra])
    faces = [(hexahedra[e], q) for e, q in faces]
    top = max(strain.max(initial=0.0), np.percentile(particle_strain, 99) if len(particle_strain) else 0.0, 1e-3)
    norm = matplotlib.colors.Normalize(0.0, top)
    figure, (upper, lower) = plt.subplots(2, 1, figsize=(10, 6.5), constrained_layout=True)
    for ax, axes in ((upper, [0, 1]), (lower, [0, 2])):
        ax.add_collection(PolyCollection([outline[:, axes] if axes == [0, 1] else side for outline, side in shells],
                                         facecolors="0.8", edgecolors="0.6", linewidths=0.3))
    view(upper, [0, 1], faces, position, strain, particles, particle_strain, failed, norm)
    upper.set_title(f"top view (width), t = {time:.3f} ms")
    view(lower, [0, 2], faces, position, strain, particles, particle_strain, failed, norm)
    lower.set_title("side view (thickness)")
    for ax in (upper, lower):
        ax.set_xlabel("x [mm]")
    upper.set_ylabel("y [mm]")
    lower.set_ylabel("z [mm]")
    figure.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=[upper, lower],
                    label="effective plastic strain (particles failed: black)")
    figure.savefig(args.output, dpi=120)
    print(f"render_coupon.py: frame {frame} (t = {time:.4g} ms) written to {args.output}")


if __name__ == "__main__":
    main()
