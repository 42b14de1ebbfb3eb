"""Draws a run's mesh and the mesh fine only along its cracks side by side
(docs/performance.md, "What a real fine-along-the-cracks mesh costs").

Usage: adaptive_mesh_plot.py BULK ADAPTIVE_MESH.h5 OUT.png [HALF_WIDTH]

BULK is the run's bulk file (its mesh and growth events); ADAPTIVE_MESH.h5
is what `tools/adaptive_mesh_cost ... mesh=ADAPTIVE_MESH.h5` wrote for the
run's last crack set. Both are drawn out to HALF_WIDTH metres (default 0.8)
from the axis, with the edges grown by the run's stop in red.
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def mesh_of(path):
    with h5py.File(path, "r") as f:
        return f["mesh/vertices"][:], f["mesh/triangles"][:]


def main(argv):
    if len(argv) not in (4, 5):
        print(__doc__)
        return 2
    half = float(argv[4]) if len(argv) == 5 else 0.8
    x, triangles = mesh_of(argv[1])
    with h5py.File(argv[1], "r") as f:
        grown = f["mesh/edge_vertices"][:][f["growth/edge"][:]]
    y, adaptive = mesh_of(argv[2])
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.6))
    for ax, (points, tris, title) in zip(
        axes,
        [(x, triangles, f"default mesh: {len(triangles)} triangles"),
         (y, adaptive, f"fine along the cracks: {len(adaptive)} triangles")],
    ):
        ax.triplot(points[:, 0], points[:, 1], tris, lw=0.25, color="0.35")
        ax.add_collection(LineCollection(x[grown], colors="red", linewidths=1.2))
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(argv[3], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
