#!/usr/bin/env bash
# Hindered settling: examples/hindered_settling over a range of concentrations, gathered into one CSV and a
# plot of w / w0 against c beside Richardson & Zaki (1954) with Rowe's exponent. w0 is the model's own
# speed at the smallest concentration (divided by its Richardson-Zaki factor), so the plot compares
# the hindrance, not the single-grain drag.
#   [HINDRANCE=none|di-felice] scripts/sweep_hindered_settling.sh [build dir] [concentrations...]
# Writes out/sweep_hindered_settling_<hindrance>/{c_<c>/summary.json, sweep.csv, hindrance.png}.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
concentrations=("$@")
[ ${#concentrations[@]} -gt 0 ] || concentrations=(0.02 0.05 0.1 0.2 0.3)
hindrance=${HINDRANCE:-none}
out=out/sweep_hindered_settling_$hindrance
mkdir -p "$out"
for c in "${concentrations[@]}"; do
  dir="$out/c_$c"
  if ! "$build/examples/hindered_settling" --out "$dir" --concentration "$c" --hindrance "$hindrance" --threads 1 --quiet > "$dir.log" 2>&1; then
    echo "failed: c=$c ($(tail -1 "$dir.log"))"
  fi
done
/usr/bin/python3 scripts/gather_summaries.py "$out" -o "$out/sweep.csv"
/usr/bin/python3 scripts/plot_hindered_settling.py "$out/sweep.csv" "$out/hindrance.png"
