#!/usr/bin/env bash
# The main job: install what is missing, build, run the demo campaign
# (two ramp times x both nucleation models, a few realisations each, on a
# coarse mesh) and make its report. Ends by printing the report's path.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh sdgfrac
store=out/demo-store
mkdir -p out
# Resume the demo store; if it was made by another version of the spec or of
# the defaults (the spec hash differs), start it anew (the old store is kept
# in $store/previous-<timestamp>).
if ! ./build/bin/sdgfrac campaign campaigns/demo.toml --store "$store" 2> >(tee out/demo-campaign.err >&2); then
  if grep -q "differs from the campaign" out/demo-campaign.err; then
    echo "The demo spec or the defaults changed since the last demo run: starting the demo campaign anew."
    ./build/bin/sdgfrac campaign campaigns/demo.toml --store "$store" --new
  else
    exit 1
  fi
fi
./build/bin/sdgfrac report "$store" --out out/demo-report
echo
echo "Demo finished. Report: $(pwd)/out/demo-report/index.html"
