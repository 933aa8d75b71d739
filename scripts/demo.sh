#!/usr/bin/env bash
# The README's first command: installs what is missing, builds in Release and runs the main example, the
# 3D sheetflow of the paper in its small default channel (DEM-MPS, 8 s simulated: 7-9 minutes on 2 cores;
# --end-time 2 for a quick look), then plots it.
# Extra arguments go to the example, e.g. scripts/demo.sh --end-time 1 --vtk   or   --slope 7
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
build=${DEMPS_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --parallel "${DEMPS_JOBS:-2}" --target sheetflow
out=out/sheetflow
"$build/examples/sheetflow" --out "$out" "$@"
/usr/bin/python3 examples/sheetflow/plot.py "$out"
echo "demo: wrote $out/summary.json, timeseries.csv, profiles.csv, fluid_center.csv, fluid_wall.csv and PNG plots"
