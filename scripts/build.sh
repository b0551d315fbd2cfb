#!/usr/bin/env bash
# Installs missing Debian packages, then configures and builds vinesim into
# build/ (CLI at build/bin/vinesim). Extra arguments go to CMake's configure
# step, e.g. scripts/build.sh -DVINESIM_SANITIZE=ON. VINESIM_TARGETS (CMake
# targets, space-separated) builds only those, e.g. VINESIM_TARGETS=vinesim
# for the CLI alone; default: everything.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

bash scripts/install-deps.sh

jobs=${VINESIM_JOBS:-2}
build_type=${VINESIM_BUILD_TYPE:-RelWithDebInfo}
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" "$@"
targets=()
for t in ${VINESIM_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build build -j"$jobs" "${targets[@]}"
