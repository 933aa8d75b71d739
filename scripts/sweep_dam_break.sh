#!/usr/bin/env bash
# Work-precision sweep of the 2D dam break (Martin & Moyce 1952, default geometry, L = 0.146 m):
# resolutions x variants, gathered into one CSV and a log-log plot of front_rmse against wall time.
#   scripts/sweep_dam_break.sh [build dir] [end time]
# Writes out/sweep_dam_break/{<variant>_<l0>/summary.json, <variant>_<l0>.log, sweep.csv,
# work_precision.png, diverged.txt}. front_rmse is measured up to the far-wall impact (t ~ 0.26 s), so the
# default end time, 0.3 s, is just past it. A run that diverges leaves no summary.json; diverged.txt lists
# every such run under out/sweep_dam_break with the last line of its log (the error).
# One run at a time on one thread (the wall times are the x axis). VARIANTS and L0S override the lists.
# A variant written NAME@OMEGA runs NAME with --source-relaxation OMEGA (standard, standard-cm only).
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
end=${2:-0.3}
out=out/sweep_dam_break
variants=${VARIANTS:-standard-cm standard-cm@0.2 hl-hs-ecs hl-hs-ecs-ds enhanced}
l0s=${L0S:-0.0073 0.00365 0.001825}  # L/20, L/40, L/80
mkdir -p "$out"
for variant in $variants; do
  for l0 in $l0s; do
    dir="$out/${variant}_${l0}"
    rm -rf "$dir"
    name=${variant%@*}
    relax=1
    [[ "$variant" == *@* ]] && relax=${variant#*@}
    if "$build/examples/dam_break" --out "$dir" --variant "$name" --source-relaxation "$relax" --l0 "$l0" \
         --end-time "$end" --threads 1 --quiet > "$dir.log" 2>&1; then
      echo "$variant l0=$l0: $(head -1 "$dir.log")"
    else
      echo "diverged: $variant l0=$l0 ($(tail -1 "$dir.log"))"
    fi
  done
done
for log in "$out"/*.log; do
  [ -e "$log" ] || continue
  run=$(basename "$log" .log)
  [ -e "$out/$run/summary.json" ] || echo "$run: $(tail -1 "$log")"
done > "$out/diverged.txt"
/usr/bin/python3 scripts/gather_summaries.py "$out" -o "$out/sweep.csv"
/usr/bin/python3 scripts/plot_work_precision.py "$out/sweep.csv" front_rmse "$out/work_precision.png"
