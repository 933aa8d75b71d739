#!/usr/bin/env bash
# The anchor comparison of issue 3: the 2D dam break the most used open MPS code runs as its example
# (water column 0.25 m x 0.5 m, l0 = 0.01 m, about 2250 particles with the walls, dt = 0.4 ms), through
# examples/dam_break, in particle-steps/s. That code (standard MPS, Eigen BiCGSTAB) runs it at about
# 1.9e5 particle-steps/s on this machine kind and does not speed up on 2 threads. Targets: standard >= 5.7e5
# (3x), enhanced >= 1.9e5 (1x), both faster on 2 threads than on 1.
#   benchmarks/dam_break_anchor.sh [build dir] [end time] [repetitions]
# Tank 1.0 m x 0.7 m: 2242 particles for the Koshizuka-Oka variants (standard, standard-cm: re = 2.1 l0, one
# wall + 3 dummy layers), 2500 for the Wendland ones (re = 3.1 l0, one wall + 4 dummy layers); the fluid is
# 25 x 50 = 1250 particles. dt fixed by --dt-max 4e-4 (the Courant bound of the example is larger over this
# window). The default end time, 0.08 s (200 steps), stops before standard diverges (t = 0.097 s, a
# particle thrown through the left wall). Every variant runs at 1 and 2 threads, `repetitions` times (3),
# one process at a time; the line per case is the median of the "Performance:" lines, then all values.
# The 2-thread numbers need the machine otherwise idle: the load average is printed before each batch.
# Runs go to out/dam_break_anchor/<variant>_end<end time>_t<threads>_<rep>/ (summary.json, log). VARIANTS and
# THREADS override the lists. A variant written NAME@OMEGA runs with --source-relaxation OMEGA: standard-cm@0.2
# is the anchor code's own configuration (collision model, source relaxation 0.2), and it runs this case to
# t = 0.76 s, where the run-up jet leaves the domain through its top.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
end=${2:-0.08}
reps=${3:-3}
out=out/dam_break_anchor
variants=${VARIANTS:-standard standard-cm standard-cm@0.2 enhanced hl-hs-ecs-ds}
threads_list=${THREADS:-1 2}
mkdir -p "$out"
geometry=(--l0 0.01 --column-width 0.25 --column-height 0.5 --tank-length 1.0 --tank-height 0.7 --dt-max 4e-4)
echo "dam_break anchor: ${geometry[*]} --end-time $end, $reps repetitions, $(nproc) cores"
printf '%-16s %7s %9s %6s %14s  %s\n' variant threads particles steps "median p-s/s" "all runs"
for threads in $threads_list; do
  echo "# $(uptime)"
  for variant in $variants; do
    values=() particles=- steps=- failed=""
    for ((r = 1; r <= reps; ++r)); do
      dir="$out/${variant}_end${end}_t${threads}_${r}"
      rm -rf "$dir"
      name=${variant%@*} relax=1
      [[ "$variant" == *@* ]] && relax=${variant#*@}
      if "$build/examples/dam_break" --out "$dir" --variant "$name" --source-relaxation "$relax" "${geometry[@]}" \
           --end-time "$end" --threads "$threads" --quiet > "$dir.log" 2>&1; then
        values+=("$(sed -n 's/^Performance: \([^ ]*\) particle-steps.*/\1/p' "$dir.log")")
        read -r particles steps < <(sed -n 's/^Loop time of .* for \([0-9]*\) steps with \([0-9]*\) particles/\2 \1/p' "$dir.log")
      else
        failed="$(tail -1 "$dir.log")"
      fi
    done
    if [ -n "$failed" ]; then
      printf '%-16s %7s %9s %6s %14s  %s\n' "$variant" "$threads" "$particles" "$steps" diverged "$failed"
      continue
    fi
    median=$(printf '%s\n' "${values[@]}" | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}')
    printf '%-16s %7s %9s %6s %14s  %s\n' "$variant" "$threads" "$particles" "$steps" "$median" "${values[*]}"
  done
done
echo "# $(uptime)"
