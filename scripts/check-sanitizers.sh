#!/usr/bin/env bash
# Builds in Debug with sanitizers and runs the default test suite.
#   scripts/check-sanitizers.sh [address,undefined|thread]
# address,undefined (default): GCC, OpenMP on, the Debug build as is.
# thread: Clang with LLVM's OpenMP runtime (libomp), whose Archer tool (libarcher, loaded by libomp when
#   the program is built with TSan) tells ThreadSanitizer about OpenMP's barriers, reductions and tasks, so
#   the OpenMP loops themselves are checked. GCC's libgomp is not instrumented (TSan would report its own
#   synchronisation as races). -O1 keeps assertions on but makes Eigen code run at a usable speed under TSan.
#   The ASan build stays at -O0: GCC 12 compiles a test 4x slower at -O1 with ASan (coupling/pressure_share:
#   36 s at -O0, 158 s at -O1), which costs more than the faster run saves.
#   docs/tooling.md has the details.
set -euo pipefail
cd "$(dirname "$0")/.."
san=${1:-address,undefined}
build=build-san-${san//,/-}
extra=()
if [ "$san" = thread ]; then
  scripts/setup-debian.sh --tsan
  extra+=(-DCMAKE_CXX_COMPILER=clang++ "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1")
fi
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DDEMPS_WERROR=ON -DDEMPS_SANITIZE="$san" \
  -DDEMPS_BUILD_BENCHMARKS=OFF -DDEMPS_BUILD_EXAMPLES=OFF -DDEMPS_HEADER_CHECK=OFF \
  -DDEMPS_BUILD_VALIDATION=OFF "${extra[@]}" >/dev/null
cmake --build "$build" --parallel "${DEMPS_JOBS:-2}"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if [ "$san" = thread ]; then
  # Races in uninstrumented libraries (libfmt, libomp itself) are not ours; Archer recommends this.
  export TSAN_OPTIONS="ignore_noninstrumented_modules=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
  export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
  # Refuse to pass vacuously: OpenMP must be linked and Archer must have attached to it.
  grep -q '^OpenMP_CXX_FLAGS:.*fopenmp' "$build/CMakeCache.txt" ||
    { echo "check-sanitizers.sh: OpenMP was not found for clang++ (libomp-dev)" >&2; exit 1; }
  ARCHER_OPTIONS=verbose=1 "$build/tests/test_neighbor_cell_list" "CellList on non-cubic boxes*" \
    >"$build/archer-check.log" 2>&1 || true
  grep -q "Archer detected OpenMP application with TSan" "$build/archer-check.log" ||
    { echo "check-sanitizers.sh: Archer (libarcher) did not attach; see $build/archer-check.log" >&2; exit 1; }
fi
# Test cases tagged [slow] (whole coupled scenes, label 'slow', tests/CMakeLists.txt) run in the Release suite
# only: here they would take 20-90x their Release time.
ctest --test-dir "$build" --output-on-failure --parallel "${DEMPS_JOBS:-2}" -LE "validation|slow"
