#!/usr/bin/env bash
# Installs every Debian 12 package demps needs to build, test and plot. Quick when all are present.
#   scripts/setup-debian.sh            build + tests + plots
#   scripts/setup-debian.sh --bench    also the benchmark peers (nanoflann, LIGGGHTS, LAMMPS, OpenMPI)
#   scripts/setup-debian.sh --docs     also doxygen
#   scripts/setup-debian.sh --tidy     also clang-tidy (scripts/check-tidy.sh)
#   scripts/setup-debian.sh --tsan     also clang and LLVM's OpenMP runtime with Archer (check-sanitizers.sh thread)
set -euo pipefail
packages=(g++ cmake ninja-build make libeigen3-dev libfmt-dev catch2 python3-matplotlib python3-numpy python3-vtk9)
for arg in "$@"; do
  case "$arg" in
    --bench) packages+=(libnanoflann-dev liggghts lammps openmpi-bin) ;;
    --docs) packages+=(doxygen graphviz) ;;
    --tidy) packages+=(clang-tidy) ;;
    --tsan) packages+=(clang libclang-rt-dev libomp-dev) ;;
    *) echo "setup-debian.sh: unknown option '$arg' (allowed: --bench, --docs, --tidy, --tsan)" >&2; exit 1 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup-debian.sh: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
