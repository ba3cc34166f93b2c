#!/usr/bin/env python3
"""The plots of a design study's report, drawn from what `twoscale batch` left in DIR.

    report.py DIR

Reads DIR/cases.json (the study as resolved), DIR/summary.csv (written by twoscale just before)
and each case's results/bndout.csv and results/jntforc.csv; writes
  DIR/crush_force.png            crush force against crush displacement, every case in one figure
  DIR/energy.png                 energy absorbed per case (bars)
  DIR/joint_forces_<case>.png    each joint's force magnitude against time, one figure per case
Units: the deck's (mm, ms, g): forces in N, energies in N mm. A case that did not finish is drawn
with what it left and marked in the legend; one without results is left out of the curves.
"""

import csv
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)


def read_rows(path):
    """The rows of a CSV file as dicts, or [] when it is missing."""
    if not path.is_file():
        return []
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def case_status(summary):
    return {row["case"]: row["status"] for row in summary}


def label(name, status):
    return name if status == "finished" else f"{name} ({status})"


def crush_force_figure(folder, study, status):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    crush_set, axis = study["crush_set"], study["crush_direction"]
    by_displacement = all(c["speed"] is not None for c in study["cases"])
    drawn = 0
    for case in study["cases"] if crush_set is not None else []:
        x, force = [], []
        for row in read_rows(folder / case["name"] / "results" / "bndout.csv"):
            t, f = number(row.get("time")), number(row.get("f" + axis))
            if row.get("kind") != "prescribed" or number(row.get("set")) != crush_set or t is None or f is None:
                continue
            x.append(case["speed"] * t if by_displacement else t)
            force.append(-f)
        if x:
            ax.plot(x, force, label=label(case["name"], status.get(case["name"], "not run")))
            drawn += 1
    ax.set_xlabel("crush displacement (mm)" if by_displacement else "time (ms)")
    ax.set_ylabel("crush force (N)")
    if crush_set is None:
        ax.set_title("no crush_set in the CASES file: no crush force")
    else:
        ax.set_title(f"crush force: minus the {axis} reaction of prescribed motion set {crush_set}")
    if drawn:
        ax.legend()
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(folder / "crush_force.png", dpi=120)
    plt.close(fig)


def energy_figure(folder, study, summary):
    fig, ax = plt.subplots(figsize=(max(5.0, 1.2 * len(summary) + 2), 4.5))
    names = [row["case"] for row in summary]
    energies = [number(row["energy_absorbed"]) for row in summary]
    bars = ax.bar(range(len(names)), [e if e is not None else 0.0 for e in energies], color="tab:blue")
    for bar, energy, row in zip(bars, energies, summary):
        if energy is None:
            bar.set_hatch("//")
            bar.set_facecolor("none")
            ax.annotate(row["status"], (bar.get_x() + bar.get_width() / 2, 0), ha="center", va="bottom")
    ax.set_xticks(range(len(names)), [label(r["case"], r["status"]) for r in summary], rotation=20, ha="right")
    ax.set_ylabel("energy absorbed (N mm)")
    ax.set_title("energy absorbed: external work at the end")
    ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(folder / "energy.png", dpi=120)
    plt.close(fig)


def joint_force_figures(folder, study, status):
    names = {int(k): v for k, v in study["joint_names"].items()}
    for case in study["cases"]:
        histories = {}
        for row in read_rows(folder / case["name"] / "results" / "jntforc.csv"):
            t, joint = number(row.get("time")), number(row.get("joint"))
            f = [number(row.get(k)) for k in ("fx", "fy", "fz")]
            if t is None or joint is None or None in f:
                continue
            times, forces = histories.setdefault(int(joint), ([], []))
            times.append(t)
            forces.append(math.sqrt(sum(c * c for c in f)))
        if not histories:
            continue
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for joint in sorted(histories):
            times, forces = histories[joint]
            ax.plot(times, forces, label=f"joint {names.get(joint, joint)}")
        ax.set_xlabel("time (ms)")
        ax.set_ylabel("joint force |F| (N)")
        ax.set_title("joint forces: " + label(case["name"], status.get(case["name"], "not run")))
        ax.legend()
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(folder / f"joint_forces_{case['name']}.png", dpi=120)
        plt.close(fig)


def main(argv):
    if len(argv) != 2:
        print("usage: report.py DIR", file=sys.stderr)
        return 2
    folder = pathlib.Path(argv[1])
    study = json.loads((folder / "cases.json").read_text())
    summary = read_rows(folder / "summary.csv")
    status = case_status(summary)
    crush_force_figure(folder, study, status)
    energy_figure(folder, study, summary)
    joint_force_figures(folder, study, status)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
