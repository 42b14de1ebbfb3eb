"""The first cracks of one realisation: when, at which pressure, where on the wall.

Usage: first_cracks.py BULK.h5 PEAK_PRESSURE_PA RAMP_TIME_S [COUNT]
(prints one JSON object)

Reads the growth events of a realisation's bulk file (docs/store.md:
/growth/time, /growth/vertex, /growth/crack_angle, /growth/effective_stress,
/mesh/vertices, /mesh/edge_tags, /mesh/edge_vertices, /cracks/damaged_at)
and reports the first COUNT (default 4) events: time t, pressure
p = p_max min(t / t_r, 1) of the linear ramp, the vertex's polar angle
about the wellbore centre (0 = +x = the sigma_H axis) and its distance from
the wall, the requested crack line's angle and its angle to the radial
direction (0 = a radial crack), and the effective stress. Also the time and
pressure when the first crack edge became fully damaged (damaged_at). Used
for the quasi-static breakdown checks of docs/fracture.md (Hubbert-Willis
p_b = 3 sigma_h - sigma_H + T for an unperforated hole).
"""
import json
import sys

import h5py
import numpy as np

TAG_WELLBORE = 2


def first_cracks(path, peak_pressure, ramp_time, count=4):
    with h5py.File(path, "r") as f:
        xy = np.asarray(f["/mesh/vertices"], dtype=float).reshape(-1, 2)
        edges = np.asarray(f["/mesh/edge_vertices"]).reshape(-1, 2)
        tags = np.asarray(f["/mesh/edge_tags"]).ravel()
        if "/growth/time" not in f:
            return {"events": 0}
        time = np.asarray(f["/growth/time"], dtype=float).ravel()
        vertex = np.asarray(f["/growth/vertex"]).ravel()
        angle = np.asarray(f["/growth/crack_angle"], dtype=float).ravel()
        stress = np.asarray(f["/growth/effective_stress"], dtype=float).ravel()
        damaged_at = np.asarray(f["/cracks/damaged_at"], dtype=float).ravel() if "/cracks/damaged_at" in f else []
    wall = np.unique(edges[tags == TAG_WELLBORE].ravel())
    centre = xy[wall].mean(axis=0)
    radius = np.linalg.norm(xy[wall] - centre, axis=1).mean()
    pressure = lambda t: peak_pressure * min(t / ramp_time, 1.0)
    out = {"events": int(len(time)), "first": []}
    for k in np.argsort(time, kind="stable")[:count]:
        d = xy[vertex[k]] - centre
        polar = np.degrees(np.arctan2(d[1], d[0]))
        radial = abs((np.degrees(angle[k]) - polar + 90.0) % 180.0 - 90.0)
        out["first"].append({"time": float(time[k]), "pressure": pressure(time[k]),
                             "polar_angle_deg": float(polar), "distance_from_wall": float(np.linalg.norm(d) - radius),
                             "crack_angle_deg": float(np.degrees(angle[k])), "off_radial_deg": float(radial),
                             "effective_stress": float(stress[k])})
    done = [t for t in damaged_at if np.isfinite(t) and t > 0]
    if done:
        out["first_fully_damaged_time"] = float(min(done))
        out["first_fully_damaged_pressure"] = pressure(min(done))
    return out


if __name__ == "__main__":
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    print(json.dumps(first_cracks(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]),
                                  int(sys.argv[4]) if len(sys.argv) == 5 else 4), indent=1))
