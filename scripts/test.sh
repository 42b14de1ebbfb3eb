#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
SDGFRAC_WITH_BROWSER="${SDGFRAC_WITH_BROWSER:-1}" bash scripts/setup.sh
bash scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
cd build && ctest --output-on-failure -j"$jobs" --timeout 900
