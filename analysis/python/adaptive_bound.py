"""The largest speed-up that keeping the mesh fine only where the cracks are
could give a finished run (docs/performance.md, "Where the tetrahedra are").

Usage: adaptive_bound.py VERTEX_WEIGHTS BULK [WIDTH ...]
       adaptive_bound.py --grown OUT BULK

The second form writes the run's grown crack vertices for
tools/adaptive_mesh_cost.cpp, which meshes and pitches the fine-along-the-
cracks meshes for real instead of pricing the rest at zero: a first line
"t_0 t_1" (the dynamics), then "t x y" per vertex of a grown edge, in time
order.

VERTEX_WEIGHTS is the `vertices=FILE` output of `tent_cost_by_radius`
(tools/): "x y tetrahedra" per vertex of the run's mesh, the tetrahedra of
its tents over a stretch of the front (the solve costs the same per
tetrahedron). BULK is the run's bulk file (`bulk = "cracks"`, same mesh):
its growth events and energy history (the first and last flat fronts of
the dynamics). At time t two regions must stay as fine as the run's mesh:
- the nucleation zone, the disc out to the perforation tips, and
- "circle": the disc out to the farthest vertex of an edge grown by t, plus
  WIDTH; or "band": the vertices within WIDTH of a vertex of an edge grown
  by t (refinement along the cracks and around their tips).
Everything else is priced at zero, and the refinement itself at nothing, so
1 / (mean share of the work inside) is the most this adaptivity could give.
"""
import sys

import h5py
import numpy as np


def read_weights(path):
    data = np.loadtxt(path)
    return data[:, :2], data[:, 2]


def read_run(bulk):
    """The run's vertices, edge vertices, edge tags, growth times and edges, and flat-front times."""
    with h5py.File(bulk, "r") as f:
        return (f["mesh/vertices"][:], f["mesh/edge_vertices"][:], f["mesh/edge_tags"][:], f["growth/time"][:],
                f["growth/edge"][:], f["energy/time"][:])


def bounds(points, weights, bulk, width, samples=2001):
    x, edge_vertices, tags, times, edges, front_times = read_run(bulk)
    perforation = tags == 3  # EdgeTag::perforation (include/sdgfrac/mesh/mesh.hpp)
    if len(x) != len(points) or np.abs(x - points).max() > 1e-9:
        raise SystemExit("adaptive_bound.py: the weights are not of the run's mesh")
    order = np.argsort(times)
    times, edges = times[order], edges[order]
    r = np.linalg.norm(points, axis=1)
    r_tips = np.linalg.norm(x[edge_vertices[perforation]], axis=2).max()
    base = r <= r_tips
    total = weights.sum()
    grown_vertices = edge_vertices[edges]  # (events, 2)
    reach = np.maximum.accumulate(np.linalg.norm(x[grown_vertices], axis=2).max(axis=1))
    # Distance of every mesh vertex to the vertices of the edges grown so far, event by event.
    near = np.full(len(points), np.inf)
    band_share, circle_share = [], []  # shares after each event
    for (a, b), reach_now in zip(grown_vertices, reach):
        for v in (a, b):
            near = np.minimum(near, np.linalg.norm(points - x[v], axis=1))
        band_share.append(weights[base | (near <= width)].sum() / total)
        circle_share.append(weights[r <= max(r_tips, reach_now + width)].sum() / total)
    t = np.linspace(front_times[0], front_times[-1], samples)
    k = np.searchsorted(times, t, side="right") - 1
    base_share = weights[base].sum() / total
    circle = np.array([circle_share[i] if i >= 0 else base_share for i in k])
    band = np.array([band_share[i] if i >= 0 else base_share for i in k])
    return 1.0 / circle.mean(), 1.0 / band.mean(), 1.0 / base_share, front_times[0], front_times[-1]


def write_grown(path, bulk):
    x, edge_vertices, _, times, edges, front_times = read_run(bulk)
    order = np.argsort(times, kind="stable")
    with open(path, "w") as out:
        out.write(f"{front_times[0]!r} {front_times[-1]!r}\n")
        for i in order:
            for v in edge_vertices[edges[i]]:
                out.write(f"{times[i]!r} {x[v, 0]!r} {x[v, 1]!r}\n")


def main(argv):
    if len(argv) == 4 and argv[1] == "--grown":
        write_grown(argv[2], argv[3])
        return 0
    if len(argv) < 3:
        print(__doc__)
        return 2
    points, weights = read_weights(argv[1])
    for width in [float(w) for w in argv[3:]] or [0.05]:
        circle, band, base, t0, t1 = bounds(points, weights, argv[2], width)
        print(f"dynamics {t0 * 1e3:.2f}-{t1 * 1e3:.2f} ms, width {width:.3f} m: speed-up at most "
              f"{circle:.2f}x (circle), {band:.2f}x (band); nucleation zone alone {base:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
