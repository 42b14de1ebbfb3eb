#!/usr/bin/env bash
# Install what is missing, build, and run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
./build/bin/sdgfrac mesh --out out/mesh/mesh.h5
