#!/usr/bin/env bash
# The main job: install what is missing, build, run the demo campaign
# (two ramp times x both nucleation models, a few realisations each, on a
# coarse mesh) and make its report. Ends by printing the report's path.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh sdgfrac
store=out/demo-store
./build/bin/sdgfrac campaign campaigns/demo.toml --store "$store"
./build/bin/sdgfrac report "$store" --out out/demo-report
echo
echo "Demo finished. Report: $(pwd)/out/demo-report/index.html"
