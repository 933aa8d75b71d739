#!/usr/bin/python3
"""Plot the hindered-settling sweep: w / w0 against concentration beside Richardson & Zaki (1954).

    /usr/bin/python3 scripts/plot_hindered_settling.py sweep.csv [sweep2.csv ...] hindrance.png

sweep.csv comes from scripts/gather_summaries.py over examples/hindered_settling runs. w0 is the Ferguson &
Church single-grain speed (the model's own single grain at l0 = d settles 3 % faster in a walled tank,
docs/results/sheetflow.md). Several sweeps (CSV files) are drawn side by side, labelled by variant.
A run whose band speed drifts by more than 10 % across the window (metric settling_drift: a deposit
rising into the band) is drawn as a cross, not joined. Prints the table it plots."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


MAX_DRIFT = 0.1  # the band's speed may change by at most 10 % across the window


def main(sources, png):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    n = None
    for src in sources:
        rows = [r for r in csv.DictReader(open(src)) if r.get("case") == "hindered_settling" and r.get("metric.settling_velocity")]
        if not rows:
            sys.exit(f"{src}: no hindered_settling runs with a settling velocity")
        rows.sort(key=lambda r: float(r["param.concentration"]))
        c = [float(r["param.concentration"]) for r in rows]
        w = [float(r["metric.settling_velocity"]) for r in rows]
        n = float(rows[0]["metric.rowe_exponent"])
        w0 = float(rows[0]["metric.reference_single"])
        label = rows[0].get("param.hindrance") or "none"  # runs before the flag existed had none
        print(f"{src}: hindrance {label}; Rowe exponent n = {n:.3f}; w0 (Ferguson-Church) = {w0:.4f} m/s")
        drift = [float(r.get("metric.settling_drift") or "nan") for r in rows]
        steady = [abs(x) <= MAX_DRIFT for x in drift]
        print("c, w [m/s], w/w0, (1-c)^n, w / w_RZ, drift")
        for ci, wi, di in zip(c, w, drift):
            rz = (1 - ci) ** n
            print(f"{ci:.3f}, {wi:.4f}, {wi / w0:.3f}, {rz:.3f}, {wi / w0 / rz:.3f}, {di:+.3f}" + ("" if abs(di) <= MAX_DRIFT else "  (unsteady: not plotted as a result)"))
        line, = ax.plot([ci for ci, k in zip(c, steady) if k], [wi / w0 for wi, k in zip(w, steady) if k], "o-",
                        label=f"demps, hindrance = {label}")
        bad = [(ci, wi / w0) for ci, wi, k in zip(c, w, steady) if not k]
        if bad:
            ax.plot(*zip(*bad), "x", color=line.get_color(), label=f"  unsteady window (|drift| > {MAX_DRIFT})")
    grid = [i / 100 for i in range(0, 51)]
    ax.plot(grid, [(1 - x) ** n for x in grid], "k-", label=f"Richardson-Zaki, n = {n:.2f} (Rowe)")
    ax.set_xlabel("volume concentration c")
    ax.set_ylabel("w / w0 (Ferguson & Church)")
    ax.set_ylim(0, 1.15)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1:-1], sys.argv[-1])
