#!/usr/bin/env bash
# Field snapshots (docs/store.md, "Field snapshots"): `simulate --set
# output.fields=true --out DIR` and a campaign with bulk = "fields" write
# /fields into the bulk HDF5 with an XDMF temporal collection; the values
# hang together (check_field_snapshots.py, h5py + xml.etree) and ParaView's
# XDMF readers open the series (check_fields_paraview.py, pvpython; scripts/setup.sh
# installs ParaView with SDGFRAC_WITH_PARAVIEW=1, and then this test requires it).
# bulk = "cracks" writes no fields.
# Usage: simulate_fields.sh <sdgfrac> <source-dir>   (SDGFRAC_PYTHON: python with h5py)
set -u
SDGFRAC=$1 SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
need_h5py
fail() { echo "FAIL: $*"; exit 1; }

E=30e9 NU=0.25 RHO=2600
"$SDGFRAC" simulate --quiet --set mesh.h_min=0.05m --set mesh.h_max=0.3m --set numerics.end_time=30us \
  --set loading.ramp_time=10us --set material.youngs_modulus=$E --set material.poisson_ratio=$NU \
  --set material.density=$RHO --set output.fields=true --set 'output.snapshot_times=[5us,15us]' \
  --out "$WORK/sim" > "$WORK/sim.txt" 2>&1 || fail "simulate: $(cat "$WORK/sim.txt")"
H5="$WORK/sim/bulk/realisation_0.h5"
"$PY" "$SRC/tests/cli/check_field_snapshots.py" "$H5" $E $NU $RHO 0 5e-6 15e-6 30e-6 || exit 1

if command -v pvpython > /dev/null; then
  timeout 300 pvpython "$SRC/tests/cli/check_fields_paraview.py" "${H5%.h5}.xdmf" 0 5e-6 15e-6 30e-6 > "$WORK/pv.txt" 2>&1 ||
    fail "ParaView: $(tail -5 "$WORK/pv.txt")"
  grep '^ok' "$WORK/pv.txt"
elif [ "${SDGFRAC_WITH_PARAVIEW:-0}" = 1 ]; then
  fail "SDGFRAC_WITH_PARAVIEW=1 but no pvpython (scripts/setup.sh installs python3-paraview)"
else
  echo "skip ParaView load: no pvpython (scripts/setup.sh installs it with SDGFRAC_WITH_PARAVIEW=1)"
fi

# An h-adaptive run (docs/adaptivity.md) writes its snapshots on the default
# mesh: the same mesh as the run above, values that hang together.
"$SDGFRAC" simulate --quiet --set mesh.h_min=0.05m --set mesh.h_max=0.3m --set numerics.end_time=30us \
  --set loading.ramp_time=10us --set material.youngs_modulus=$E --set material.poisson_ratio=$NU \
  --set material.density=$RHO --set output.fields=true --set 'output.snapshot_times=[5us,15us]' \
  --set numerics.adaptive_mesh=true --set numerics.adaptive_interval=5us \
  --out "$WORK/adaptive" > "$WORK/adaptive.txt" 2>&1 || fail "adaptive simulate: $(cat "$WORK/adaptive.txt")"
A5="$WORK/adaptive/bulk/realisation_0.h5"
"$PY" "$SRC/tests/cli/check_field_snapshots.py" "$A5" $E $NU $RHO 0 5e-6 15e-6 30e-6 || exit 1
"$PY" - "$H5" "$A5" <<'PY' || exit 1
import sys, h5py
with h5py.File(sys.argv[1]) as a, h5py.File(sys.argv[2]) as b:
    assert (a["mesh/triangles"][:] == b["mesh/triangles"][:]).all(), "the adaptive run's bulk mesh is not the default mesh"
    assert b["fields/0/vertex/stress"].shape == a["fields/0/vertex/stress"].shape
print("ok adaptive run: snapshots on the default mesh")
PY

# A campaign keeps the same snapshots with bulk = "fields", none with "cracks".
for bulk in fields cracks; do
  cat > "$WORK/$bulk.toml" <<TOML
[campaign]
name = "fields"
master_seed = 7
realisations_per_point = 1

[store]
bulk = "$bulk"

[mesh]
h_min = "0.075m"
h_max = "0.4m"

[numerics]
end_time = "20us"

[output]
snapshot_times = ["10us"]
TOML
  "$SDGFRAC" campaign "$WORK/$bulk.toml" --store "$WORK/store_$bulk" --quiet > "$WORK/c.txt" 2>&1 || fail "campaign ($bulk): $(cat "$WORK/c.txt")"
done
"$PY" "$SRC/tests/cli/check_field_snapshots.py" "$WORK/store_fields/bulk/realisation_1.h5" 20e9 0.2 2500 0 10e-6 20e-6 || exit 1
"$PY" - "$WORK/store_cracks/bulk/realisation_1.h5" <<'PY' || exit 1
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    if "fields" in f or "mesh/corner_vertices" in f:
        print("FAIL: bulk = \"cracks\" wrote field snapshots"); sys.exit(1)
xdmf = open(sys.argv[1][:-3] + ".xdmf").read()
if "Temporal" in xdmf:
    print("FAIL: bulk = \"cracks\" XDMF has a temporal collection"); sys.exit(1)
print("ok   bulk = \"cracks\": no /fields")
PY
echo "ok   simulate_fields"
