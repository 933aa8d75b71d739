#!/usr/bin/python3
"""Z of the simulated surge front at the Martin & Moyce (1952) reference times, from dam_break's front.csv.

    /usr/bin/python3 scripts/front_table.py [--z-wall=4] out/db/front.csv [more front.csv ...]

Per file, one line: the reference times T it reached (before the far wall, as dam_break's front_rmse) with
the simulated Z (linear interpolation in T, the same as the example's) and the reference Z, then the rms."""
import csv
import math
import sys

# (T, Z), T = t sqrt(2g/a), Z = x/a, column height 2a (GUIDE.md section 3)
MARTIN_MOYCE = [(0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (2.547, 2.995), (3.345, 4.134),
                (4.034, 4.944), (4.418, 5.881), (5.091, 6.980), (5.685, 7.945), (6.306, 8.966)]


def table(path, z_wall):
    with open(path, newline="", encoding="utf-8") as f:
        rows = [(float(r["T"]), float(r["Z"])) for r in csv.DictReader(f)]
    out, sq = [], []
    for tr, zr in MARTIN_MOYCE:
        if zr >= z_wall or not rows or tr > rows[-1][0]:
            continue
        k = next((k for k in range(1, len(rows)) if rows[k][0] >= tr), None)
        if k is None:
            continue
        (t0, z0), (t1, z1) = rows[k - 1], rows[k]
        z = z0 + (tr - t0) / max(1e-300, t1 - t0) * (z1 - z0)
        out.append(f"T={tr:.3f}: Z={z:.3f} (ref {zr:.3f})")
        sq.append((z - zr) ** 2)
    rmse = math.sqrt(sum(sq) / len(sq)) if sq else float("nan")
    return out, rmse


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    z_wall = 4.0  # default tank: 4 L
    for path in argv:
        if path.startswith("--z-wall="):
            z_wall = float(path.split("=", 1)[1])
            continue
        out, rmse = table(path, z_wall)
        print(f"{path}: " + "; ".join(out) + f"; rmse {rmse:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
