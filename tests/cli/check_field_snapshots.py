"""Checks the field snapshots of a bulk file (docs/store.md, "Field snapshots").

usage: check_field_snapshots.py BULK.h5 E NU RHO TIME [TIME ...]

- the XDMF beside the file: every DataItem names a dataset of the .h5 with
  the XDMF's dimensions and number type; the temporal collections front,
  corners and front_cracks have one grid per snapshot (front_cracks: per
  snapshot with crack edges) with the times of /fields/time, each pointing
  at that snapshot's datasets;
- /fields/time is the expected list (t = 0, the snapshot times, the end);
- the values hang together as the formulas say, recomputed here from the
  material constants: strain = plane-strain compliance of the stress,
  strain energy density = sigma : eps / 2, kinetic = rho |v|^2 / 2 (corner
  and vertex rows), vertex rows = area-weighted means of the corner rows of
  the vertex's star, cell averages between the smallest and largest corner
  value of their triangle for a p = 1 run (linear fields), and the average
  of a convex density at least the density of the average.
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

path = sys.argv[1]
E, nu, rho = (float(x) for x in sys.argv[2:5])
expected_times = [float(x) for x in sys.argv[5:]]


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def plane_strain(s):
    exx = (1 + nu) / E * ((1 - nu) * s[:, 0] - nu * s[:, 1])
    eyy = (1 + nu) / E * ((1 - nu) * s[:, 1] - nu * s[:, 0])
    exy = (1 + nu) / E * s[:, 2]
    return np.stack([exx, eyy, exy], axis=1)


def strain_energy(s, e):
    return 0.5 * (s[:, 0] * e[:, 0] + s[:, 1] * e[:, 1] + 2 * s[:, 2] * e[:, 2])


def close(a, b, scale, what):
    err = np.max(np.abs(a - b)) if a.size else 0.0
    if not err <= 1e-9 * scale:
        fail(f"{what}: max difference {err:g} (scale {scale:g})")


with h5py.File(path, "r") as f:
    times = f["/fields/time"][:]
    if not np.array_equal(times, np.array(expected_times)):
        fail(f"/fields/time = {times.tolist()}, expected {expected_times}")
    xy = f["/mesh/vertices"][:]
    tri = f["/mesh/triangles"][:]
    n, m = len(xy), len(tri)
    if f["/mesh/corner_vertices"].shape != (3 * m, 2) or not np.array_equal(f["/mesh/corner_vertices"][:], xy[tri.reshape(-1)]):
        fail("/mesh/corner_vertices are not the triangle corners in order")
    if not np.array_equal(f["/mesh/corner_triangles"][:], np.arange(3 * m).reshape(m, 3)):
        fail("/mesh/corner_triangles is not (3t, 3t+1, 3t+2)")
    p = xy[tri]
    area = 0.5 * ((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 2, 0] - p[:, 0, 0]) * (p[:, 1, 1] - p[:, 0, 1]))
    if not (area > 0).all():
        fail("triangles not counter-clockwise")
    star_area = np.zeros(n)
    np.add.at(star_area, tri.reshape(-1), np.repeat(area, 3))
    checked_cracks = 0
    for k, t in enumerate(times):
        g = f[f"/fields/{k}"]
        if g.attrs["time"] != t:
            fail(f"/fields/{k} attribute time {g.attrs['time']} != {t}")
        rows = {"cell": m, "corner": 3 * m, "vertex": n}
        d = {}
        for points, count in rows.items():
            for name, cols in (("velocity", 2), ("strain", 3), ("stress", 3), ("strain_energy_density", 1), ("kinetic_energy_density", 1)):
                a = g[f"{points}/{name}"][:]
                shape = (count,) if cols == 1 else (count, cols)
                if a.shape != shape or a.dtype != np.float64 or not np.isfinite(a).all():
                    fail(f"/fields/{k}/{points}/{name}: shape {a.shape} dtype {a.dtype}, expected {shape} float64, finite")
                d[points, name] = a
        stress_scale = max(1.0, np.abs(d["corner", "stress"]).max())
        energy_scale = max(1e-30, d["corner", "strain_energy_density"].max(), d["corner", "kinetic_energy_density"].max())
        for points in rows:
            s, e, v = d[points, "stress"], d[points, "strain"], d[points, "velocity"]
            close(e, plane_strain(s), stress_scale / E, f"t={t} {points} strain vs compliance of the stress")
            if points != "cell":
                close(d[points, "strain_energy_density"], strain_energy(s, e), energy_scale, f"t={t} {points} strain energy density")
                close(d[points, "kinetic_energy_density"], 0.5 * rho * (v ** 2).sum(axis=1), energy_scale, f"t={t} {points} kinetic energy density")
        # Jensen: cell averages of convex densities are at least the density of the cell average.
        if (d["cell", "strain_energy_density"] < strain_energy(d["cell", "stress"], d["cell", "strain"]) - 1e-9 * energy_scale).any():
            fail(f"t={t}: a cell strain energy density below that of the cell-average stress")
        if (d["cell", "kinetic_energy_density"] < 0.5 * rho * (d["cell", "velocity"] ** 2).sum(axis=1) - 1e-9 * energy_scale).any():
            fail(f"t={t}: a cell kinetic energy density below that of the cell-average velocity")
        # p = 1: the cell average of a linear field is the mean of its corner values.
        for name in ("stress", "velocity"):
            corner = d["corner", name].reshape(m, 3, -1)
            close(d["cell", name], corner.mean(axis=1), stress_scale if name == "stress" else max(1e-30, np.abs(corner).max()),
                  f"t={t} cell {name} vs mean of corners (p = 1)")
        # Vertex rows: area-weighted means of the corners of the star.
        for name in ("stress", "velocity"):
            corner = d["corner", name]
            total = np.zeros((n, corner.shape[1]))
            np.add.at(total, tri.reshape(-1), corner * np.repeat(area, 3)[:, None])
            close(d["vertex", name], total / star_area[:, None], stress_scale if name == "stress" else max(1e-30, np.abs(corner).max()),
                  f"t={t} vertex {name} vs star mean")
        edges = g["cracks/edges"][:]
        if edges.shape[1:] != (2,) or g["cracks/damage"].shape != (len(edges),) or g["cracks/opening"].shape != (len(edges),):
            fail(f"/fields/{k}/cracks: inconsistent shapes")
        if len(edges) and not ((g["cracks/damage"][:] >= 0) & (g["cracks/damage"][:] <= 1)).all():
            fail(f"/fields/{k}/cracks/damage outside [0, 1]")
        checked_cracks += len(edges)
    if times[-1] > 0 and d["vertex", "kinetic_energy_density"].max() <= 0:
        fail("no kinetic energy at the last snapshot: nothing moved")
    final = f"/fields/{len(times) - 1}/cracks"
    if not (np.array_equal(f[final + "/edges"][:], f["/cracks/edges"][:]) and np.array_equal(f[final + "/damage"][:], f["/cracks/damage"][:])):
        fail("the last snapshot's cracks are not the final crack network /cracks")

    # The XDMF.
    root = ET.parse(path[:-3] + ".xdmf").getroot()
    items = 0
    for item in root.iter("DataItem"):
        name, dataset = item.text.strip().split(":")
        if name != os.path.basename(path):
            fail(f"DataItem names file {name}")
        if dataset not in f:
            fail(f"DataItem {dataset} is not in the HDF5 file")
        dims = tuple(int(x) for x in item.get("Dimensions").split())
        if f[dataset].shape != dims:
            fail(f"{dataset}: XDMF dimensions {dims}, HDF5 shape {f[dataset].shape}")
        kind = {"Int": np.int32, "Float": np.float64}[item.get("NumberType")]
        if f[dataset].dtype != kind or int(item.get("Precision")) != f[dataset].dtype.itemsize:
            fail(f"{dataset}: XDMF type {item.get('NumberType')}/{item.get('Precision')}, HDF5 {f[dataset].dtype}")
        items += 1
    domain = root.find("Domain")
    series = {g.get("Name"): g for g in domain.findall("Grid") if g.get("CollectionType") == "Temporal"}
    with_cracks = [k for k in range(len(times)) if len(f[f"/fields/{k}/cracks/edges"])]
    want = {"front": range(len(times)), "corners": range(len(times)), "front_cracks": with_cracks}
    if sorted(series) != sorted(name for name, steps in want.items() if len(steps)):
        fail(f"temporal collections {sorted(series)}, expected front, corners, front_cracks")
    for name, steps in want.items():
        if not len(steps):
            continue
        grids = series[name].findall("Grid")
        if series[name].get("GridType") != "Collection" or len(grids) != len(steps):
            fail(f"{name}: {len(grids)} time steps, expected {len(steps)}")
        for k, grid in zip(steps, grids):
            if grid.get("GridType") != "Uniform" or float(grid.find("Time").get("Value")) != times[k]:
                fail(f"{name} step {k}: Time {grid.find('Time').get('Value')} != {times[k]}")
            for a in grid.findall("Attribute"):
                ds = a.find("DataItem").text.strip().split(":")[1]
                if not ds.startswith(f"/fields/{k}/"):
                    fail(f"{name} step {k}: attribute {a.get('Name')} points at {ds}")
            if name == "front_cracks" and not grid.find("Topology/DataItem").text.strip().endswith(f"/fields/{k}/cracks/edges"):
                fail(f"{name} step {k}: topology is not that time's crack edges")
print(f"ok   {path}: {len(times)} snapshots {times.tolist()}, {items} XDMF DataItems match, {checked_cracks} crack-edge rows")
