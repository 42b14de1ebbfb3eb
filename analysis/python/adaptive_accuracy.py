#!/usr/bin/env python3
"""How far an h-adaptive run's stresses are from the default mesh's
(docs/adaptivity.md): both bulk files hold field snapshots on the default
mesh (an adaptive run transfers its front onto it), at the same times.

    adaptive_accuracy.py DEFAULT.h5 ADAPTIVE.h5 [RADIUS]

Prints, for the last snapshot, the vertex stress (what rule (8) reads) of the
adaptive run minus the default run's, relative to the largest change of the
default run's since the first snapshot: at the perforation tips (the largest
over the tips and components), at the wall vertices, and the rms and largest
over the vertices within RADIUS (default 0.2 m, the tips' circle).
"""
import sys

import h5py
import numpy as np


def last_stress(f):
    keys = sorted((k for k in f["fields"].keys() if k.isdigit()), key=int)
    return f["fields"][keys[0]]["vertex"]["stress"][:], f["fields"][keys[-1]]["vertex"]["stress"][:]


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    radius = float(argv[3]) if len(argv) > 3 else 0.2
    with h5py.File(argv[1], "r") as a, h5py.File(argv[2], "r") as b:
        x = a["mesh"]["vertices"][:]
        first, full = last_stress(a)
        _, adaptive = last_stress(b)
        edges = a["mesh"]["edge_vertices"][:]
        tags = a["mesh"]["edge_tags"][:]
    if full.shape != adaptive.shape:
        print("the snapshots are on different meshes", file=sys.stderr)
        return 2
    r = np.linalg.norm(x, axis=1)
    change = np.abs(full - first)[r <= radius + 1e-9].max()
    diff = adaptive - full
    # Perforation tips: the perforation edges' vertices farthest from the centre, one per perforation line.
    perforation = np.unique(edges[tags == 3].ravel())
    tips = perforation[np.isclose(r[perforation], r[perforation].max(), atol=1e-9)]
    wall = np.unique(edges[tags == 2].ravel())
    inside = r <= radius + 1e-9
    rows = [
        ("perforation tips (%d)" % len(tips), np.abs(diff[tips]).max()),
        ("wall vertices (%d)" % len(wall), np.abs(diff[wall]).max()),
        ("largest within r <= %.3g m" % radius, np.abs(diff[inside]).max()),
        ("rms within r <= %.3g m" % radius, np.sqrt(np.mean(diff[inside] ** 2))),
    ]
    print("largest stress change since the first snapshot within r <= %.3g m: %.4g MPa" % (radius, change / 1e6))
    for name, value in rows:
        print("%-32s %.4g MPa = %.4f of the change" % (name, value / 1e6, value / change))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
