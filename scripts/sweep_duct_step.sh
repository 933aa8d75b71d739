#!/usr/bin/env bash
# The step study of the duct of the sheetflow channel's section (docs/results/mps.md, "Session 18"): the
# default enhanced fluid at six Courant numbers, two runs at a time on one thread each (3.5 minutes on two
# cores), gathered into one CSV and plotted against dt: the window mean velocity, the projection's source and
# kicks, and the change from the smallest step against wall time.
#   scripts/sweep_duct_step.sh [build dir]
# Writes out/sweep_duct_step/{alpha_<C>/summary.json, sweep.csv, step_study.png}.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=out/sweep_duct_step
mkdir -p "$out"
run() {
  local dir="$out/alpha_$1"
  if ! "$build/examples/film_flow" --out "$dir" --dim 3 --side-walls --depth 0.021 --length 0.042 --width 0.028 \
       --nu 1e-6 --slope 5 --end-time 1.2 --dt-max 1.25e-3 --sample-every 0.05 --threads 1 --quiet \
       --courant "$1" > "$dir.log" 2>&1; then
    echo "failed: alpha_dt $1 ($(tail -1 "$dir.log"))"
  fi
}
for pair in "0.0125 0.3" "0.025 0.2" "0.05 0.1"; do
  set -- $pair
  run "$1" &
  run "$2" &
  wait
done
/usr/bin/python3 scripts/gather_summaries.py "$out" -o "$out/sweep.csv"
/usr/bin/python3 scripts/plot_step_study.py "$out/sweep.csv" "$out/step_study.png"
