#!/usr/bin/python3
"""A step study from a gathered sweep (scripts/gather_summaries.py) of one case run at several Courant
numbers: three panels against the run's mean dt (metric.dt_mean).

    /usr/bin/python3 scripts/plot_step_study.py sweep.csv step_study.png [--metric mean_velocity]

(a) the metric (the duct's window mean velocity by default) against dt;
(b) the projection statistics (metric.ppe_source_rms, pressure_kick_rms, ds_kick_rms) against dt,
    log-log, with a slope-1 line: a consistent projection's kicks would follow it;
(c) |metric - metric at the smallest step| against wall time, log-log: the change bought by each halving.
Rows without the metric or dt_mean (a run that failed) are reported on stderr and left out."""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

STATS = [("ppe_source_rms", "PPE source rms [1/s]"), ("pressure_kick_rms", "pressure kick rms [m/s]"),
         ("ds_kick_rms", "DS kick rms [m/s]")]


def number(row, key):
    try:
        return float(row.get(key, ""))
    except ValueError:
        return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--metric", default="mean_velocity")
    a = ap.parse_args(argv)
    key = "metric." + a.metric.removeprefix("metric.")
    with open(a.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    runs = []
    for r in rows:
        dt, m = number(r, "metric.dt_mean"), number(r, key)
        if dt is None or m is None or dt <= 0:
            print(f"left out (no {key} or dt_mean): {r.get('path', '?')}", file=sys.stderr)
            continue
        runs.append((dt, m, number(r, "wall_seconds"), r))
    if len(runs) < 2:
        sys.exit(f"need at least two runs with {key} and metric.dt_mean, found {len(runs)}")
    runs.sort(key=lambda t: t[0])
    dts = [t[0] * 1e3 for t in runs]
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    ax[0].semilogx(dts, [t[1] for t in runs], "o-")
    ax[0].set_xlabel("mean dt [ms]")
    ax[0].set_ylabel(a.metric)
    ax[0].set_title("(a) the result against the step")
    for stat, label in STATS:
        ys = [number(t[3], "metric." + stat) for t in runs]
        pts = [(x, y) for x, y in zip(dts, ys) if y is not None and y > 0]
        if pts:
            ax[1].loglog(*zip(*pts), "o-", label=label)
    anchor = number(runs[-1][3], "metric.pressure_kick_rms") or 1e-3  # half the largest step's kick
    ref = [0.5 * anchor * d / dts[-1] for d in dts]
    ax[1].loglog(dts, ref, "k:", label="slope 1 (consistent)")
    ax[1].set_xlabel("mean dt [ms]")
    ax[1].set_title("(b) the projection's source and kicks")
    ax[1].legend(fontsize=8)
    finest = runs[0][1]
    pts = [(t[2], abs(t[1] - finest)) for t in runs[1:] if t[2] and abs(t[1] - finest) > 0]
    if pts:
        ax[2].loglog(*zip(*pts), "o-")
        for (w, e), t in zip(pts, runs[1:]):
            ax[2].annotate(f"{t[0] * 1e3:.2g} ms", (w, e), fontsize=7)
    ax[2].set_xlabel("wall time [s]")
    ax[2].set_ylabel(f"|{a.metric} - at dt = {dts[0]:.2g} ms|")
    ax[2].set_title("(c) change from the smallest step")
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    print(f"wrote {a.png} ({len(runs)} runs)")


if __name__ == "__main__":
    main()
