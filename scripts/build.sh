#!/usr/bin/env bash
# Configure and build sdgfrac in ./build (Release).
# Usage: scripts/build.sh [target ...]   (default: everything, tests and benchmarks included)
# SDGFRAC_WERROR=ON makes warnings errors (scripts/test.sh, i.e. CI, sets it; unset keeps the cache).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
werror=()
[ -n "${SDGFRAC_WERROR:-}" ] && werror=(-DSDGFRAC_WERROR="$SDGFRAC_WERROR")  # unset: keep the cached choice
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${werror[@]}" > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j"$jobs" "${targets[@]}"
