#!/usr/bin/env bash
# Bulk data: every done realisation has bulk/realisation_<id>.h5 in the
# store-contract layout, and its XDMF references only datasets that exist,
# with the dimensions the HDF5 file has (what ParaView's XDMF reader needs).
# Usage: campaign_bulk.sh <sdgfrac> <source-dir>   (SDGFRAC_PYTHON: python with h5py)
set -u
SDGFRAC=$1 SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
need_h5py
small_campaign "$WORK/b.toml" 1
sed -i 's/^"loading.ramp_time" = .*/"loading.ramp_time" = ["10us"]/' "$WORK/b.toml"
"$SDGFRAC" campaign "$WORK/b.toml" --store "$WORK/s" --quiet >/dev/null 2>&1 || { echo "FAIL: campaign"; exit 1; }
"$PY" - "$WORK/s" <<'PY'
import sqlite3, sys, os, xml.etree.ElementTree as ET
import h5py
store = sys.argv[1]
con = sqlite3.connect(os.path.join(store, "campaign.sqlite"))
rows = con.execute("SELECT id, design_point_id, bulk_file FROM realisations WHERE status = 'done'").fetchall()
assert rows, "no done realisation"
for rid, dp, bulk in rows:
    assert bulk == f"bulk/realisation_{rid}.h5", bulk
    path = os.path.join(store, bulk)
    with h5py.File(path, "r") as f:
        n = f["/mesh/vertices"].shape[0]
        assert f["/mesh/vertices"].shape == (n, 2) and f["/mesh/vertices"].dtype == "float64"
        m = f["/mesh/triangles"].shape[0]
        assert f["/mesh/triangles"].shape == (m, 3) and f["/mesh/triangles"].dtype == "int32"
        assert f["/mesh/triangles"][:].max() < n and f["/mesh/triangles"][:].min() >= 0
        e = f["/mesh/edge_vertices"].shape[0]
        assert f["/mesh/edge_tags"].shape == (e,) and set(f["/mesh/edge_tags"][:]) <= {0, 1, 2, 3}
        assert set(f["/mesh/edge_tags"][:]) >= {1, 2, 3}, "outer, wall and perforation edges expected"
        assert f["/strength"].shape == (n,) and (f["/strength"][:] > 0).all()
        k = f["/cracks/edges"].shape[0]
        for name in ("damage", "opening", "perforation"):
            assert f["/cracks/" + name].shape == (k,), name
        t = f["/energy/time"].shape
        for name in ("input_work", "kinetic", "strain", "dissipated"):
            assert f["/energy/" + name].shape == t, name
        assert int(f.attrs["realisation_id"]) == rid and int(f.attrs["design_point_id"]) == dp
        # Euler: a triangulated disc with one hole has V - E + F = 0.
        assert n - e + m == 0, (n, e, m)
        xdmf = ET.parse(path[:-3] + ".xdmf").getroot()
        items = xdmf.iter("DataItem")
        count = 0
        for item in items:
            fname, ds = item.text.strip().split(":")
            assert fname == os.path.basename(path), fname
            dims = tuple(int(x) for x in item.get("Dimensions").split())
            assert f[ds].shape == dims, (ds, f[ds].shape, dims)
            count += 1
        grids = [g.get("Name") for g in xdmf.iter("Grid")]
        assert "mesh" in grids and "edges" in grids, grids
print(f"ok   {len(rows)} bulk files: contract layout, V - E + F = 0, every XDMF DataItem matches its HDF5 dataset")
PY
