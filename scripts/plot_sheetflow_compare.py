#!/usr/bin/python3
"""Overlays sheetflow runs: the water's and the grains' mean velocity in time, and the centre-plane fluid and
grain mean-velocity profiles, one colour per run.

    /usr/bin/python3 scripts/plot_sheetflow_compare.py RUN [RUN ...] [--labels A,B,...] --out FILE.png

Each RUN is an output directory of examples/sheetflow (timeseries.csv, profiles.csv, fluid_center.csv).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="sheetflow output directories")
    ap.add_argument("--labels", help="comma-separated legend labels (default: the directory names)")
    ap.add_argument("--out", required=True, help="PNG file to write")
    a = ap.parse_args()
    labels = a.labels.split(",") if a.labels else [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs):
        ap.error(f"--labels gives {len(labels)} labels for {len(a.runs)} runs")
    fig, axs = plt.subplots(1, 4, figsize=(16, 4.2))
    for run, label in zip(a.runs, labels):
        ts = read(os.path.join(run, "timeseries.csv"))
        line = axs[0].plot(ts["t"], ts["u_fluid_mean"], lw=1, label=label)[0]
        axs[1].plot(ts["t"], ts["u_grain_mean"], lw=1, color=line.get_color(), label=label)
        fc = read(os.path.join(run, "fluid_center.csv"))
        keep = [i for i, s in enumerate(fc["samples"]) if s > 0]
        axs[2].plot([fc["u_mean"][i] for i in keep], [fc["z"][i] for i in keep], "o-", ms=2,
                    color=line.get_color(), label=label)
        p = read(os.path.join(run, "profiles.csv"))
        keep = [i for i, g in enumerate(p["grains_mean"]) if g > 0]
        axs[3].plot([p["u_mean"][i] for i in keep], [p["z"][i] for i in keep], "o-", ms=2, color=line.get_color(),
                    label=label)
    axs[0].set_xlabel("t [s]")
    axs[0].set_ylabel("water mean u [m/s]")
    axs[1].set_xlabel("t [s]")
    axs[1].set_ylabel("grain cross-section mean u [m/s]")
    axs[2].set_xlabel("fluid u, centre plane [m/s]")
    axs[2].set_ylabel("z [m]")
    axs[3].set_xlabel("grain u [m/s]")
    axs[3].set_ylabel("z [m]")
    for ax in axs:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
