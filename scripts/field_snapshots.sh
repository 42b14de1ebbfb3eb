#!/usr/bin/env bash
# Field snapshots demo (docs/store.md, "Field snapshots"): one realisation on
# the coarse mesh (h = 25 mm .. 0.2 m) with the fast ramp t_r = 10 us and the
# parameters of the paper's main cracks (beta_s = 0, p_max = 80 MPa,
# docs/crack-patterns.md), snapshots at 50, 100 and 200 us, and the strain
# energy density of those snapshots drawn from the HDF5 file with matplotlib;
# with ParaView (pvbatch; xvfb-run without a display) also the 200 us
# snapshot warped by the kinetic energy density (FIGURE-paraview.png).
# Usage: scripts/field_snapshots.sh [OUT_DIR [FIGURE.png]]
#   (defaults: out/field-snapshots, docs/figures/field-snapshots-tr10us.png)
# About 3 s of simulation on one core.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/field-snapshots}
figure=${2:-docs/figures/field-snapshots-tr10us.png}
[ -x build/bin/sdgfrac ] || bash scripts/build.sh sdgfrac
./build/bin/sdgfrac simulate --quiet --out "$out" \
  --set mesh.h_min=25mm --set mesh.h_max=0.2m --set loading.ramp_time=10us \
  --set damage.beta_s=0 --set loading.peak_pressure=80MPa --set numerics.end_time=300us \
  --set numerics.threads=1 --set output.fields=true --set 'output.snapshot_times=[50us,100us,200us]'
/usr/bin/python3 analysis/python/field_snapshot.py "$out/bulk/realisation_0.h5" "$figure" 0.8 50e-6 100e-6 200e-6
# The same snapshot at 200 us as the paper draws it, by ParaView (when installed).
if command -v pvbatch > /dev/null; then
  run=(); [ -z "${DISPLAY:-}" ] && run=(xvfb-run -a)
  "${run[@]}" pvbatch analysis/paraview/warp_snapshot.py "$out/bulk/realisation_0.xdmf" \
    "${figure%.png}-paraview.png" 200e-6 0.3 2>&1 | grep '^wrote'
fi
echo "figure: $figure; open $out/bulk/realisation_0.xdmf in ParaView"
