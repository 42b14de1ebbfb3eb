"""Where the cracks of one realisation are: near the wellbore wall or in the far field.

Usage: crack_geometry.py BULK.h5 [NEAR_DISTANCE_M]   (prints one JSON object)

Reads a realisation's bulk file (docs/store.md: /mesh/vertices,
/mesh/edge_vertices, /mesh/edge_tags, /cracks/edges, /cracks/damage,
/cracks/perforation, /growth/*, /strength) and measures each crack edge's
distance from the wall as r_mid - a, with r_mid the distance of its midpoint
from the wellbore centre and a the wall radius (both taken from the wall
edges, tag 2). "Near" means within NEAR_DISTANCE_M of the wall (default
0.1 m, one perforation length: the perforation tips are at r = 2a).

Returned quantities (lengths in m, stresses in Pa), over the crack edges
grown during the run (the perforations themselves are left out, as in the
engine's metrics):
  crack_edges, crack_length            all grown crack edges, any damage
  full_edges, full_length              edges with D >= 0.99 (the fracture_length metric)
  near_fraction, full_near_fraction    share of crack_length / full_length within the near band
  perforation_fraction                 share of crack_length connected to a perforation
  nucleations, nucleations_near        growth events that start a crack at a vertex not yet on one
  nucleation_strength_median           median s_bar at the nucleated vertices
  strength_near_median, strength_far_median
                                       median vertex strength s_bar within the near band /
                                       beyond 0.5 m from the wall (the Weibull patch-size effect)
"""
import json
import sys

import h5py
import numpy as np

TAG_WELLBORE, TAG_PERFORATION = 2, 3
FULL_DAMAGE = 0.99  # as the fracture_length metric (DESIGN.md section 6)


def crack_geometry(path, near=0.1):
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
    cracks, damage, perf = cracks[grown].reshape(-1, 2), damage[grown], perf[grown]

    wall = xy[np.unique(edges[tags == TAG_WELLBORE].ravel())]
    centre = wall.mean(axis=0)
    radius = float(np.linalg.norm(wall - centre, axis=1).mean())
    vertex_distance = np.linalg.norm(xy - centre, axis=1) - radius

    segments = xy[cracks]  # (K, 2, 2)
    length = np.linalg.norm(segments[:, 1] - segments[:, 0], axis=1)
    distance = np.linalg.norm(segments.mean(axis=1) - centre, axis=1) - radius
    full = damage >= FULL_DAMAGE
    is_near = distance < near

    def share(mask, within):
        total = length[within].sum()
        return float(length[within & mask].sum() / total) if total > 0 else None

    everything = np.ones(len(length), bool)
    nucleated = grown_at[at_tip == 0]
    far_field = vertex_distance > 0.5
    return {
        "crack_edges": int(len(cracks)),
        "crack_length": float(length.sum()),
        "full_edges": int(full.sum()),
        "full_length": float(length[full].sum()),
        "near_fraction": share(is_near, everything),
        "full_near_fraction": share(is_near, full),
        "perforation_fraction": share(perf >= 0, everything),
        "nucleations": int(len(nucleated)),
        "nucleations_near": int((vertex_distance[nucleated] < near).sum()),
        "nucleation_strength_median": float(np.median(strength[nucleated])) if len(nucleated) else None,
        "strength_near_median": float(np.median(strength[vertex_distance < near])),
        "strength_far_median": float(np.median(strength[far_field])) if far_field.any() else None,
    }


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    near = float(argv[2]) if len(argv) == 3 else 0.1
    print(json.dumps(crack_geometry(argv[1], near)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
