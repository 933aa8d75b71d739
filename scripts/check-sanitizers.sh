#!/usr/bin/env bash
# Builds in Debug with AddressSanitizer + UndefinedBehaviorSanitizer and runs the default test suite.
#   scripts/check-sanitizers.sh [address,undefined|thread]
set -euo pipefail
cd "$(dirname "$0")/.."
san=${1:-address,undefined}
build=build-san-${san//,/-}
extra=()
# ThreadSanitizer cannot see libgomp's synchronisation; only meaningful with OpenMP off or an instrumented runtime.
[ "$san" = thread ] && extra+=(-DDEMPS_USE_OPENMP=OFF)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DDEMPS_WERROR=ON -DDEMPS_SANITIZE="$san" \
  -DDEMPS_BUILD_BENCHMARKS=OFF -DDEMPS_BUILD_EXAMPLES=OFF -DDEMPS_HEADER_CHECK=OFF "${extra[@]}" >/dev/null
cmake --build "$build" --parallel "${DEMPS_JOBS:-2}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# coupling/extreme runs whole coupled scenes (35 s in Release, 10-30x that here): covered by the Release suite
ctest --test-dir "$build" --output-on-failure --parallel "${DEMPS_JOBS:-2}" -LE "validation|slow" -E "^coupling/extreme"
