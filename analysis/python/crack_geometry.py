"""Where the cracks of one realisation are: near the wellbore wall or in the far field.

Usage: crack_geometry.py BULK.h5   (prints one JSON object)

Reads a realisation's bulk file (docs/store.md: /mesh/vertices,
/mesh/edge_vertices, /mesh/edge_tags, /cracks/edges, /cracks/damage,
/cracks/perforation, /growth/*, /strength) and measures each crack edge's
distance from the wall as r_mid - a, with r_mid the distance of its midpoint
from the wellbore centre and a the wall radius (both taken from the wall
edges, tag 2). Three bands of distance d from the wall: "near" d < 0.1 m
(alongside the perforations, whose tips are one perforation length, 0.1 m,
from the wall by default), "mid" 0.1 m <= d < 0.3 m (the first two
perforation lengths beyond the tips), "far" d >= 0.3 m.

Returned quantities (lengths in m, stresses in Pa), over the crack edges
grown during the run (the perforations themselves are left out, as in the
engine's metrics):
  crack_edges, crack_length            all grown crack edges, any damage
  full_edges, full_length              edges with D >= 0.99 (the fracture_length metric)
  near/mid/far_fraction                share of crack_length in each band
  perforation_fraction                 share of crack_length connected to a perforation
                                       (/cracks/perforation >= 0)
  sector_fraction                      share of crack_length within +-10 deg of a perforation's
                                       direction (4 perforations: 22 % if cracks were isotropic):
                                       main cracks along the perforations whether or not they are
                                       connected to them (the engine's active_perforations needs
                                       the connection)
  nucleations, nucleations_near/mid/far
                                       growth events that start a crack at a vertex not yet
                                       on one (/growth/at_tip = 0), by band of the vertex
  nucleation_strength_median           median s_bar at the nucleated vertices
  strength_near/mid/far_median         median vertex strength s_bar in each band
                                       (the Weibull patch-size effect of the graded mesh)
"""
import json
import sys

import h5py
import numpy as np

TAG_WELLBORE, TAG_PERFORATION = 2, 3
FULL_DAMAGE = 0.99  # as the fracture_length metric (docs/design.md, "Metrics")
BANDS = (0.1, 0.3)  # distance from the wall [m] separating near | mid | far
BAND_NAMES = ("near", "mid", "far")
SECTOR_HALF_ANGLE = np.radians(10.0)  # half-width of the sector around a perforation's direction


def crack_geometry(path):
    with h5py.File(path, "r") as f:
        xy = np.asarray(f["/mesh/vertices"], dtype=float).reshape(-1, 2)
        edges = np.asarray(f["/mesh/edge_vertices"]).reshape(-1, 2)
        tags = np.asarray(f["/mesh/edge_tags"]).ravel()
        strength = np.asarray(f["/strength"], dtype=float).ravel()
        has_cracks = "/cracks/edges" in f
        cracks = np.asarray(f["/cracks/edges"]).reshape(-1, 2) if has_cracks else np.zeros((0, 2), int)
        damage = np.asarray(f["/cracks/damage"], dtype=float).ravel() if has_cracks else np.zeros(0)
        perf = np.asarray(f["/cracks/perforation"]).ravel() if has_cracks else np.zeros(0, int)
        has_growth = "/growth/vertex" in f
        grown_at = np.asarray(f["/growth/vertex"]).ravel() if has_growth else np.zeros(0, int)
        at_tip = np.asarray(f["/growth/at_tip"]).ravel() if has_growth else np.zeros(0, int)

    # /cracks/edges also lists the perforations (pre-existing cracks): leave them out.
    perforation_edges = {tuple(sorted(e)) for e in edges[tags == TAG_PERFORATION].tolist()}
    grown = np.array([tuple(sorted(e)) not in perforation_edges for e in cracks.tolist()], dtype=bool)
    perforation_mid = xy[cracks[~grown]].mean(axis=1)
    perforation_of = perf[~grown]
    cracks, damage, perf = cracks[grown].reshape(-1, 2), damage[grown], perf[grown]

    wall = xy[np.unique(edges[tags == TAG_WELLBORE].ravel())]
    centre = wall.mean(axis=0)
    radius = float(np.linalg.norm(wall - centre, axis=1).mean())
    vertex_distance = np.linalg.norm(xy - centre, axis=1) - radius

    segments = xy[cracks]  # (K, 2, 2)
    length = np.linalg.norm(segments[:, 1] - segments[:, 0], axis=1)
    band = np.digitize(np.linalg.norm(segments.mean(axis=1) - centre, axis=1) - radius, BANDS)
    vertex_band = np.digitize(vertex_distance, BANDS)
    full = damage >= FULL_DAMAGE
    total = length.sum()

    def share(mask):
        return float(length[mask].sum() / total) if total > 0 else None

    # Sectors of +-SECTOR_HALF_ANGLE around each perforation's direction (from its edges' midpoints).
    mid = segments.mean(axis=1) - centre
    angle = np.arctan2(mid[:, 1], mid[:, 0])
    in_sector = np.zeros(len(length), bool)
    for k in np.unique(perforation_of):
        d = (perforation_mid[perforation_of == k] - centre).mean(axis=0)
        off = np.abs(np.angle(np.exp(1j * (angle - np.arctan2(d[1], d[0])))))
        in_sector |= off < SECTOR_HALF_ANGLE

    nucleated = grown_at[at_tip == 0]
    result = {
        "crack_edges": int(len(cracks)),
        "crack_length": float(total),
        "full_edges": int(full.sum()),
        "full_length": float(length[full].sum()),
        "perforation_fraction": share(perf >= 0),
        "sector_fraction": share(in_sector),
        "nucleations": int(len(nucleated)),
        "nucleation_strength_median": float(np.median(strength[nucleated])) if len(nucleated) else None,
    }
    for k, name in enumerate(BAND_NAMES):
        result[f"{name}_fraction"] = share(band == k)
        result[f"nucleations_{name}"] = int((vertex_band[nucleated] == k).sum())
        result[f"strength_{name}_median"] = float(np.median(strength[vertex_band == k]))
    return result


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    print(json.dumps(crack_geometry(argv[1])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
