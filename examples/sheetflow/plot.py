#!/usr/bin/python3
"""Plots of a sheetflow run (the paper's Figs. 2, 5-13) from the CSV files the example writes.

    /usr/bin/python3 examples/sheetflow/plot.py out/sheetflow [--out DIR]

Writes timeseries.png (Fig. 2), grain_profiles.png (Figs. 5-10) and fluid_profiles.png (Figs. 11-13)
next to the CSV files (or into --out).
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def occupied(p, key="samples"):
    """Indices of bins that saw any sample."""
    return [i for i, n in enumerate(p[key]) if n > 0]


def pick(p, keys, idx):
    return [[p[k][i] for i in idx] for k in keys]


def steady_window(ax, trend_ax, run):
    """Shade the window the profiles average over (on ax) and draw the steady test's trend line through
    u_grain (on trend_ax), from summary.json, when the run wrote one with the steady test's metrics."""
    path = os.path.join(run, "summary.json")
    if not os.path.exists(path):
        return
    with open(path) as f:
        s = json.load(f)
    m, par = s.get("metrics", {}), s.get("parameters", {})

    def finite(keys):
        return all(isinstance(m.get(k), (int, float)) and math.isfinite(m[k]) for k in keys)

    if not finite(("steady_drift", "steady_drift_half_width", "u_grain_mean")):
        return
    t0, t1 = par.get("sample_start"), par.get("end_time")
    tol = par.get("steady_tolerance", 0.1)
    if t0 is None or t1 is None or not t1 > t0:
        return
    ax.axvspan(t0, t1, color="0.9", zorder=0, label="profiles' window")  # under both curves

    def trend(on, prefix, mean_key, style, name):
        """The trend line of one steady test (metrics <prefix>steady*) and its verdict, on axis `on`."""
        keys = (prefix + "steady_drift", prefix + "steady_drift_half_width", mean_key)
        if not finite(keys):
            return  # (the water's test: summary.json of session 11 on)
        drift, half, mean = (m[k] for k in keys)
        verdict = ("steady" if m.get(prefix + "steady") == 1 else
                   "drifting" if m.get(prefix + "steady_drifting") == 1 else "undetermined")
        tc, scale = 0.5 * (t0 + t1), max(abs(mean), par.get("steady_scale_floor", 0.0))
        on.plot([t0, t1], [mean + scale * drift * (t - tc) / (t1 - t0) for t in (t0, t1)], **style,
                label=f"{name} trend: drift {drift:+.3f} +- {half:.3f} (tolerance {tol:g}): {verdict}")

    trend(trend_ax, "", "u_grain_mean", dict(color="k", ls="--", lw=1), "grain")
    trend(ax, "water_", "u_water_mean", dict(color="tab:red", ls=":", lw=1.2), "water")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="output directory of a sheetflow run")
    ap.add_argument("--out", help="where to write the PNG files (default: the run directory)")
    a = ap.parse_args()
    out = a.out or a.run
    os.makedirs(out, exist_ok=True)

    ts = read(os.path.join(a.run, "timeseries.csv"))
    fig, ax = plt.subplots(figsize=(7, 3.2))
    ax.plot(ts["t"], ts["u_fluid_mean"], color="tab:orange", label="fluid (mean), left axis", alpha=0.7)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("fluid u [m/s]")
    ax.set_title("Time series of the mean streamwise velocity (cf. Fig. 2)")
    grains = ax.twinx()  # the grains move ~10x slower than the water: their own axis
    grains.plot(ts["t"], ts["u_grain_mean"], color="tab:blue", label="grains (free, cross-section mean), right axis")
    grains.set_ylabel("grain u [m/s]")
    steady_window(ax, grains, a.run)
    handles = ax.get_legend_handles_labels()[0] + grains.get_legend_handles_labels()[0]
    grains.legend(handles, [h.get_label() for h in handles], fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "timeseries.png"), dpi=120)

    prof_path = os.path.join(a.run, "profiles.csv")
    if not os.path.exists(prof_path):
        print("no profiles.csv (the run ended before the averaging started)")
        return
    p = read(prof_path)
    conc = [i for i, g in enumerate(p["grains_mean"]) if g > 0]
    mov = occupied(p)
    fig, axs = plt.subplots(1, 5, figsize=(16, 4.5), sharey=True)
    z, u, w = pick(p, ["z", "u_mean", "w_mean"], mov)
    axs[0].plot(u, z, "o-", ms=3, label="u")
    axs[0].plot(w, z, "s-", ms=3, label="w")
    axs[0].set_xlabel("mean velocity [m/s] (Fig. 5)")
    axs[0].set_ylabel("z [m]")
    axs[0].legend()
    z, ur, wr = pick(p, ["z", "u_rms", "w_rms"], mov)
    axs[1].plot(ur, z, "o-", ms=3, label="u_rms")
    axs[1].plot(wr, z, "s-", ms=3, label="w_rms")
    axs[1].set_xlabel("rms fluctuation [m/s] (Fig. 7)")
    axs[1].legend()
    z, c, cs = pick(p, ["z", "concentration", "concentration_side"], conc)
    axs[2].plot(c, z, "o-", ms=3, label="true volume fraction")
    axs[2].plot(cs, z, "s-", ms=3, label="side view, eq. (24)")
    axs[2].set_xlabel("concentration (Fig. 6)")
    axs[2].legend()
    z, cr = pick(p, ["z", "collision_rate"], mov)
    axs[3].plot(cr, z, "o-", ms=3)
    axs[3].set_xlabel("collisions per grain per s (Fig. 8)")
    z, fc, ff, fg, ft, fz = pick(p, ["z", "f_contact_x", "f_fluid_x", "f_gravity_x", "f_total_x", "f_total_z"], mov)
    axs[4].plot(fc, z, "o-", ms=3, label="contact x")
    axs[4].plot(ff, z, "s-", ms=3, label="fluid x")
    axs[4].plot(fg, z, "^-", ms=3, label="gravity x")
    axs[4].plot(ft, z, "k-", lw=1, label="total x (Fig. 10)")
    axs[4].plot(fz, z, "k--", lw=1, label="total z (Fig. 10)")
    axs[4].set_xlabel("force per grain [N] (Fig. 9)")
    axs[4].legend(fontsize=7)
    for ax in axs:
        ax.grid(alpha=0.3)
    fig.suptitle("Grain profiles, time-averaged")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "grain_profiles.png"), dpi=120)

    fc_path, fw_path = os.path.join(a.run, "fluid_center.csv"), os.path.join(a.run, "fluid_wall.csv")
    fc, fw = read(fc_path), read(fw_path)
    fig, axs = plt.subplots(1, 3, figsize=(11, 4.5), sharey=True)
    for prof, name, style in ((fc, "centre plane", "o-"), (fw, "near the side wall", "s--")):
        idx = occupied(prof)
        z, u, k, r = pick(prof, ["z", "u_mean", "tke", "reynolds_uw"], idx)
        axs[0].plot(u, z, style, ms=3, label=name)
        axs[1].plot(k, z, style, ms=3, label=name)
        axs[2].plot(r, z, style, ms=3, label=name)
    axs[0].set_xlabel("fluid u [m/s] (Fig. 11)")
    axs[0].set_ylabel("z [m]")
    axs[1].set_xlabel("k, eq. (25) [m2/s2] (Fig. 12)")
    axs[2].set_xlabel("-rho <u'w'> [Pa] (Fig. 13; eq. 26 prints u'v')")
    for ax in axs:
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle("Fluid profiles, time-averaged")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fluid_profiles.png"), dpi=120)
    print(f"wrote timeseries.png, grain_profiles.png, fluid_profiles.png to {out}")


if __name__ == "__main__":
    main()
