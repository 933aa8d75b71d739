#!/usr/bin/python3
"""Overlays sheetflow runs: the water's and the grains' mean velocity in time, and the centre-plane fluid and
grain mean-velocity profiles, one colour per run.

    /usr/bin/python3 scripts/plot_sheetflow_compare.py RUN [RUN ...] [--labels A,B,...] --out FILE.png

Each RUN is an output directory of examples/sheetflow (timeseries.csv, profiles.csv, fluid_center.csv).
The CSV helpers are those of examples/sheetflow/plot.py (one run's plots).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "sheetflow"))
from plot import occupied, pick, plt, read  # noqa: E402  (plot.py selects the Agg backend)

AXES = [("t [s]", "water mean u [m/s]"), ("t [s]", "grain cross-section mean u [m/s]"),
        ("fluid u, centre plane [m/s]", "z [m]"), ("grain u [m/s]", "z [m]")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="sheetflow output directories")
    ap.add_argument("--labels", help="comma-separated legend labels (default: the directory names)")
    ap.add_argument("--out", required=True, help="PNG file to write")
    a = ap.parse_args()
    labels = a.labels.split(",") if a.labels else [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs):
        ap.error(f"--labels gives {len(labels)} labels for {len(a.runs)} runs")
    fig, axs = plt.subplots(1, len(AXES), figsize=(16, 4.2))
    for run, label in zip(a.runs, labels):
        ts = read(os.path.join(run, "timeseries.csv"))
        colour = axs[0].plot(ts["t"], ts["u_fluid_mean"], lw=1, label=label)[0].get_color()
        axs[1].plot(ts["t"], ts["u_grain_mean"], lw=1, color=colour, label=label)
        fc = read(os.path.join(run, "fluid_center.csv"))
        z, u = pick(fc, ["z", "u_mean"], occupied(fc))
        axs[2].plot(u, z, "o-", ms=2, color=colour, label=label)
        p = read(os.path.join(run, "profiles.csv"))
        z, u = pick(p, ["z", "u_mean"], occupied(p, "grains_mean"))
        axs[3].plot(u, z, "o-", ms=2, color=colour, label=label)
    for ax, (xlabel, ylabel) in zip(axs, AXES):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
