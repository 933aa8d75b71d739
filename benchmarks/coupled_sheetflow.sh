#!/usr/bin/env bash
# Coupled-step throughput of the sheetflow case: the default channel and the paper-scale channel (~98k
# grains + ~123k fluid particles + walls, ~280k particles), on 1 and 2 threads, from short runs of the
# example. Prints particle-steps/s and the breakdown (neighbour, prediction, PPE assembly, PPE, correction,
# projection, DEM, output) and the projected wall time of the paper-scale 30 s run; writes a CSV. The
# paper-scale case runs with its default PPE solver (AMG) and again with CG+Jacobi (paper-cg), both on the
# quick lattice bed, and once on the example's own poured bed (paper-poured: the paper's fluid count and a
# settled bed's DEM contacts; its pour takes ~3 min on two threads; docs/results/sheetflow.md, "Session 23").
#   benchmarks/coupled_sheetflow.sh [build-dir] [out-dir]
# Run it on an idle machine. OMP_WAIT_POLICY defaults to active (spinning waits): on the idle machine the
# default channel runs 1.3x faster than with passive, while the paper-scale steps are within the spread
# (docs/results/sheetflow.md). Set OMP_WAIT_POLICY=passive on a shared machine.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-out/bench_coupled}
cmake --build "$build" --target sheetflow >/dev/null
mkdir -p "$out"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-active}
run() {  # name threads args...
  local name=$1 threads=$2
  shift 2
  "$build/examples/sheetflow" --out "$out/$name-t$threads" --threads "$threads" --quiet "$@" >"$out/$name-t$threads.log" 2>&1
}
threads=${DEMPS_BENCH_THREADS:-1 2}
for t in $threads; do
  run default $t --end-time 0.3 --sample-start 10
  run paper $t --paper-scale --lattice-bed --end-time 0.01 --settle-time 0.05 --sample-start 10
  run paper-cg $t --paper-scale --lattice-bed --end-time 0.01 --settle-time 0.05 --sample-start 10 --ppe cg-jacobi
  run paper-poured $t --paper-scale --end-time 0.01 --sample-start 10
done
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
keys = ["neighbor", "prediction", "ppe_assembly", "ppe", "correction", "projection", "dem", "output"]
rows = []
for name in ("default", "paper", "paper-cg", "paper-poured"):
    for t in (1, 2):
        path = os.path.join(out, f"{name}-t{t}", "summary.json")
        if not os.path.exists(path):
            continue
        d = json.load(open(path))
        tb, m = d["time_breakdown"], d["metrics"]
        rows.append([name, t, d["particles"], d["steps"], d["wall_seconds"], m["particle_steps_per_s"],
                     m["projected_paper_scale_30s_hours"]] + [tb.get(k, 0.0) for k in keys])
hdr = ["case", "threads", "particles", "steps", "wall_s", "particle_steps_per_s", "projected_paper_30s_h"] + keys
with open(os.path.join(out, "coupled_sheetflow.csv"), "w") as f:
    f.write(",".join(hdr) + "\n")
    for r in rows:
        f.write(",".join(str(x) for x in r) + "\n")
for r in rows:
    tot = sum(r[7:]) or 1
    share = "  ".join(f"{k} {100 * v / tot:.0f}%" for k, v in zip(keys, r[7:]))
    print(f"{r[0]:8s} {r[1]} thr: {r[2]:7d} particles, {r[5]:.3g} particle-steps/s, paper 30 s -> {r[6]:.1f} h | {share}")
PY
