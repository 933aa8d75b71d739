#!/usr/bin/env bash
# The stability table of issue 6 (docs/results/stability.md): builds benchmarks/stability/stability_case, runs
# every case as its own process (one thread each, one after the other), records how each process ended, and
# writes docs/results/stability/results.csv, the generated section of docs/results/stability.md and the
# energy figures docs/results/stability/*.png.
#
#   scripts/stability_table.sh [build-dir] [name-regex]
#
# build-dir defaults to build-stab (configured here if needed: Release, Ninja). name-regex runs only the cases
# whose name matches (grep -E); the table is then regenerated from every result present in
# <build-dir>/stability-runs. Per case: <build-dir>/stability-runs/<name>/{result.json,energy.csv,log.txt,exit.txt}.
# A case that ends by a signal is a CRASH, one that outlives STABILITY_TIMEOUT seconds (default 600) a HANG;
# both are reported in the table, never skipped. Environment: STABILITY_TIMEOUT.
set -uo pipefail

here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-build-stab}"
filter="${2:-.}"
case "$build" in /*) ;; *) build="$here/$build" ;; esac
timeout_s="${STABILITY_TIMEOUT:-600}"
runs="$build/stability-runs"
docs="$here/docs/results/stability"
py=/usr/bin/python3

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release || exit 1
fi
cmake --build "$build" --target stability_case -j 2 || exit 1
bin="$build/benchmarks/stability/stability_case"
# what the driver was built from (the working tree is shared: others may have uncommitted library edits)
commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo '?')
dirty=$(git -C "$here" status --porcelain -- include benchmarks/stability 2>/dev/null | wc -l)

# name | flags [| timeout in s]. Dimensions: DEM cases 3D, fluid-only cases 2D, coupled cases 3D unless --dim 2.
cases=(
  "dem-k1e2|--case dem-stiffness --k 1e2"
  "dem-k1e3|--case dem-stiffness --k 1e3"
  "dem-k1e4|--case dem-stiffness --k 1e4"
  "dem-k1e5|--case dem-stiffness --k 1e5"
  "dem-k1e6|--case dem-stiffness --k 1e6"
  "dem-k1e7|--case dem-stiffness --k 1e7"
  "dem-k1e8|--case dem-stiffness --k 1e8"
  "density-s0.5|--case density --s 0.5 --k 1e4"
  "density-s1.0|--case density --s 1.0 --k 1e4"
  "density-s1.54|--case density --s 1.54 --k 1e4"
  "density-s2.65|--case density --s 2.65 --k 1e4"
  "density-s7.8|--case density --s 7.8 --k 1e4"
  "density-control-no-grain|--case density --s 1.0 --k 1e4 --no-grain"
  "density-2d-s7.8-k1e5|--case density --dim 2 --s 7.8 --k 1e5"
  "density-2d-s7.8-k1e6|--case density --dim 2 --s 7.8 --k 1e6"
  "density-2d-control-no-grain|--case density --dim 2 --s 7.8 --no-grain"
  "dt-dambreak-x0.5|--case dam-break --dt-factor 0.5"
  "dt-dambreak-x1|--case dam-break --dt-factor 1"
  "dt-dambreak-x2|--case dam-break --dt-factor 2"
  "dt-dambreak-x4|--case dam-break --dt-factor 4"
  "dt-dambreak-x8|--case dam-break --dt-factor 8"
  "dt-settling-x0.5|--case density --s 2.65 --k 1e4 --dt-factor 0.5"
  "dt-settling-x1|--case density --s 2.65 --k 1e4 --dt-factor 1"
  "dt-settling-x2|--case density --s 2.65 --k 1e4 --dt-factor 2"
  "dt-settling-x4|--case density --s 2.65 --k 1e4 --dt-factor 4"
  "dambreak-fine|--case dam-break --l0 0.00365 --end-time 1.0"
  "drop-through-surface|--case drop --k 1e4"
  "overlap-0.3r-refuse|--case overlap --mode refuse --overlap 0.3"
  "overlap-0.3r-relax|--case overlap --mode relax --overlap 0.3"
  "overlap-1.0r-relax|--case overlap --mode relax --overlap 1.0"
  "overlap-1.9r-relax|--case overlap --mode relax --overlap 1.9"
  "coincident-grains-refuse|--case overlap --mode refuse --overlap 0 --coincident"
  "coincident-grains-relax|--case overlap --mode relax --overlap 0 --coincident"
  "fluid-pair-control|--case fluid-pair --no-pair"
  "fluid-pair-1e-1|--case fluid-pair --sep 1e-1"
  "fluid-pair-1e-2|--case fluid-pair --sep 1e-2"
  "fluid-pair-1e-4|--case fluid-pair --sep 1e-4"
  "fluid-pair-1e-6|--case fluid-pair --sep 1e-6"
  "fluid-pair-0|--case fluid-pair --sep 0"
  "fluid-pair-standard-control|--case fluid-pair --variant standard --no-pair"
  "fluid-pair-standard-1e-2|--case fluid-pair --variant standard --sep 1e-2"
  # the harness itself: each must come out as the outcome in its name, or the table cannot be trusted
  "selftest-silent-garbage|--self-test nan"
  "selftest-crash|--self-test segv"
  "selftest-hang|--self-test hang|3"
)

mkdir -p "$runs" "$docs"
printf '%s\n' "${cases[@]}" > "$runs/cases.txt"
for entry in "${cases[@]}"; do
  IFS='|' read -r name flags case_timeout <<< "$entry"
  case_timeout="${case_timeout:-$timeout_s}"
  echo "$name" | grep -Eq -- "$filter" || continue
  dir="$runs/$name"
  rm -rf "$dir"
  mkdir -p "$dir"
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  OMP_NUM_THREADS=1 timeout --kill-after=10 "$case_timeout" "$bin" $flags --name "$name" --out "$dir" > "$dir/log.txt" 2>&1
  rc=$?
  end=$(date +%s.%N)
  wall=$(awk "BEGIN { printf \"%.1f\", $end - $start }")
  how="exit"
  if [ "$rc" -eq 124 ] || { [ "$rc" -eq 137 ] && awk "BEGIN { exit !($wall >= $case_timeout) }"; }; then how="timeout"
  elif [ "$rc" -gt 128 ]; then how="signal $((rc - 128)) ($(kill -l $((rc - 128)) 2>/dev/null || echo '?'))"
  fi
  printf 'rc=%s\nhow=%s\nwall=%s\nflags=%s\ncommit=%s\ndirty=%s\ndate=%s\n' "$rc" "$how" "$wall" "$flags" \
    "$commit" "$dirty" "$(date '+%Y-%m-%d %H:%M')" > "$dir/exit.txt"
  printf '%-30s rc=%-3s %6.1fs  %s\n' "$name" "$rc" "$wall" "$(tail -n 1 "$dir/log.txt" | cut -c1-150)"
done

"$py" "$here/scripts/plot_stability.py" "$runs" "$docs" "$here/docs/results/stability.md" "$build"
