#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
export SDGFRAC_WITH_PARAVIEW="${SDGFRAC_WITH_PARAVIEW:-1}"  # tests/cli/simulate_fields.sh then requires pvpython
SDGFRAC_WITH_BROWSER="${SDGFRAC_WITH_BROWSER:-1}" bash scripts/setup.sh
SDGFRAC_WERROR=ON bash scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
cd build && ctest --output-on-failure -j"$jobs" --timeout 900
