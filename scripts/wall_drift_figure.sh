#!/usr/bin/env bash
# Wall stress under a held pressure, before and after the curved-wall fix
# (docs/verification-sdg.md, "Wall stress under a held pressure"): pressure
# ramped to 10 MPa over 5 ms and held, no in-situ stress, no perforations, no
# fracture; the largest wall-vertex hoop error against the static state, over
# time, for the chord-loaded wall (numerics.curved_wall = false, the old
# treatment) and the curved wall, on the coarse (25 mm / 0.2 m) and default
# (12.5 mm / 0.1 m) meshes; the chord-loaded runs on the mesh of the time,
# whose wall points added by the mesher sat on the chords (on_circle=0). Writes docs/data/wall-drift-*.txt and
# docs/figures/wall-drift.png. About 25 minutes on one core;
# delete docs/data/wall-drift-*.txt first to redo every run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh wall_drift > /dev/null
out=docs/data
mkdir -p "$out"
run() {  # name, then wall_drift arguments; a run whose data file exists is kept
  local name=$1; shift
  [[ -s "$out/wall-drift-$name.txt" ]] && return 0
  ./build/tools/wall_drift ramp=5e-3 pressure=10e6 in_situ=0 every=0.5e-3 "$@" > "$out/wall-drift-$name.txt"
}
run coarse-p1-chord h_min=0.025 h_max=0.2 end=20e-3 wall=chord on_circle=0
run coarse-p1-curved h_min=0.025 h_max=0.2 end=20e-3 wall=curved
run coarse-p2-chord h_min=0.025 h_max=0.2 end=10e-3 order=2 wall=chord on_circle=0
run coarse-p2-curved h_min=0.025 h_max=0.2 end=10e-3 order=2 wall=curved
run default-p1-chord h_min=0.0125 h_max=0.1 end=10e-3 wall=chord on_circle=0
run default-p1-curved h_min=0.0125 h_max=0.1 end=10e-3 wall=curved
/usr/bin/python3 analysis/python/wall_drift_plot.py "$out" docs/figures/wall-drift.png
