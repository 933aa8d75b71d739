#!/usr/bin/env bash
# clang-tidy (the checked-in .clang-tidy) over the public headers, through the translation units of the
# header self-containedness check (one TU per header, tests/CMakeLists.txt). Exits 1 on any diagnostic
# in include/demps/. docs/tooling.md says which checks run and why the others are off.
#   scripts/check-tidy.sh            every header's own TU (thorough)
#   scripts/check-tidy.sh --quick    only the TU of demps/demps.hpp, which includes every header
#   scripts/check-tidy.sh REGEX      only the header TUs whose file name matches REGEX (e.g. neighbor)
# DEMPS_JOBS (default 2) clang-tidy processes run at once; CLANG_TIDY overrides the binary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh --tidy
root=$PWD
build=${DEMPS_TIDY_BUILD_DIR:-build-tidy}
jobs=${DEMPS_JOBS:-2}
tidy=${CLANG_TIDY:-clang-tidy}
filter='.*'
case "${1:-}" in
  --quick) filter='/demps_demps\.hpp\.cpp$' ;;
  -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
  "") ;;
  *) filter=$1 ;;
esac

# Configure only: the compile database lists the generated header TUs; nothing needs to be built.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DDEMPS_HEADER_CHECK=ON -DDEMPS_BUILD_BENCHMARKS=OFF -DDEMPS_BUILD_EXAMPLES=OFF >/dev/null
headers_dir="$root/$build/tests/headers"
mapfile -t tus < <(python3 - "$build/compile_commands.json" "$headers_dir" "$filter" <<'EOF'
import json, re, sys
db, headers, pattern = sys.argv[1], sys.argv[2], re.compile(sys.argv[3])
for entry in json.load(open(db)):
    f = entry["file"]
    if f.startswith(headers + "/") and pattern.search(f):
        print(f)
EOF
)
[ ${#tus[@]} -gt 0 ] || { echo "check-tidy.sh: no header TU matches '$filter'" >&2; exit 1; }

logs="$build/tidy-logs"
rm -rf "$logs" && mkdir -p "$logs"
echo "check-tidy.sh: $("$tidy" --version | grep -o 'version [0-9.]*') on ${#tus[@]} header TUs, $jobs at a time" >&2
start=$(date +%s)
# One log per TU (parallel output would interleave). libstdc++ 12 parses under clang 14 as is; the extra
# argument only keeps a GCC-only warning flag in the compile database from becoming a diagnostic.
printf '%s\n' "${tus[@]}" | xargs -P "$jobs" -I{} sh -c '
  log="$1/$(basename "$2").log"
  "$3" -p "$4" --config-file="$5/.clang-tidy" --quiet --extra-arg=-Wno-unknown-warning-option "$2" >"$log" 2>&1 ||
    echo "clang-tidy exited with status $? on $2" >>"$1/failures.txt"
' _ "$logs" {} "$tidy" "$build" "$root"

# Diagnostics of the generated TUs themselves (each includes its header twice, on purpose) do not count.
diags=$(cat "$logs"/*.log | grep -E '(warning|error): .*\[[A-Za-z0-9.,-]+\]$' | grep -v "^$headers_dir/" |
        sed "s|^$root/||" | sort -u || true)
count=0
[ -n "$diags" ] && count=$(printf '%s\n' "$diags" | wc -l)
echo "check-tidy.sh: ${#tus[@]} TUs in $(( $(date +%s) - start )) s, $count distinct diagnostics (full output in $logs/)" >&2
if [ "$count" -gt 0 ]; then
  printf '%s\n' "$diags"
  printf '%s\n' "$diags" | sed -E 's/.*\[([^]]+)\]$/\1/' | sort | uniq -c | sort -rn >&2
  exit 1
fi
if [ -f "$logs/failures.txt" ]; then
  cat "$logs/failures.txt" >&2
  exit 1
fi
echo "check-tidy.sh: clean"
