"""Field snapshots of one realisation as pictures (docs/store.md, "Field snapshots").

Usage: field_snapshot.py BULK.h5 OUT.png HALF_WIDTH [TIME ...]

BULK.h5 is a bulk file written with output.fields = true (`sdgfrac simulate
--set output.fields=true --out DIR` writes DIR/bulk/realisation_0.h5). One
panel per snapshot (those nearest the given times, default all but t = 0):
the strain energy density as colour, drawn from the corner values on the
corner mesh (each triangle with its own three values, linear in between:
the front polynomial itself for p = 1, its vertex interpolant for p > 1),
the crack edges of that time in black (width by damage), in the square of
the given half-width around the wellbore. The title gives the largest
kinetic energy density, the paper's height field (Figs. 4-6), which ParaView
shows with Warp By Scalar (docs/store.md).
"""
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.tri import Triangulation  # noqa: E402


def read(path):
    with h5py.File(path, "r") as f:
        corners = f["/mesh/corner_vertices"][:]
        triangles = f["/mesh/corner_triangles"][:]
        xy = f["/mesh/vertices"][:]
        snapshots = []
        for k, t in enumerate(f["/fields/time"][:]):
            g = f[f"/fields/{k}"]
            snapshots.append({
                "time": t,
                "strain_energy": g["corner/strain_energy_density"][:],
                "kinetic_energy": g["corner/kinetic_energy_density"][:],
                "cracks": xy[g["cracks/edges"][:]] if len(g["cracks/edges"]) else np.zeros((0, 2, 2)),
                "damage": g["cracks/damage"][:],
            })
    return Triangulation(corners[:, 0], corners[:, 1], triangles), snapshots


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    path, out, half = argv[1], argv[2], float(argv[3])
    mesh, snapshots = read(path)
    if argv[4:]:
        wanted = [float(t) for t in argv[4:]]
        chosen = [min(snapshots, key=lambda s: abs(s["time"] - t)) for t in wanted]
    else:
        chosen = [s for s in snapshots if s["time"] > 0]
    # One colour scale for every panel: up to the 99.5th percentile of the chosen snapshots.
    top = np.percentile(np.concatenate([s["strain_energy"] for s in chosen]), 99.5)
    norm = plt.Normalize(0.0, top / 1e3)
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.9 * len(chosen) + 1.2, 4.0), squeeze=False, layout="constrained")
    image = None
    for ax, s in zip(axes[0], chosen):
        image = ax.tripcolor(mesh, s["strain_energy"] / 1e3, shading="gouraud", cmap="turbo", norm=norm)
        if len(s["cracks"]):
            ax.add_collection(LineCollection(s["cracks"], colors="k", linewidths=0.4 + 1.6 * s["damage"]))
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_title(f"t = {s['time'] * 1e6:.0f} us (max kinetic {s['kinetic_energy'].max() / 1e3:.2g} kJ/m³)", fontsize=9)
    axes[0][0].set_ylabel("y [m]")
    fig.colorbar(image, ax=list(axes[0]), label="strain energy density [kJ/m³]", shrink=0.9)
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
