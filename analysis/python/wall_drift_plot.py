#!/usr/bin/env python3
"""Plot of tools/wall_drift histories (scripts/wall_drift_figure.sh):
largest wall-vertex hoop error / p against time, chord-loaded vs curved wall."""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def history(path):
    t, err = [], []
    for line in Path(path).read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        t.append(float(f[0]) * 1e3)
        err.append(float(f[f.index("max") + 1]))
    return t, err


def main(data, png):
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    styles = {"chord": "--", "curved": "-"}
    colours = {"coarse-p1": "C0", "coarse-p2": "C1", "default-p1": "C2"}
    for mesh, colour in colours.items():
        for wall, style in styles.items():
            path = Path(data) / f"wall-drift-{mesh}-{wall}.txt"
            if not path.exists():
                continue
            t, err = history(path)
            label = f"{mesh.replace('-p', ' mesh, p = ')}, {'chords under -p n' if wall == 'chord' else 'curved wall'}"
            ax.plot(t, err, style, color=colour, label=label)
    ax.axvline(5.0, color="0.6", lw=0.8)
    ax.text(5.1, ax.get_ylim()[1] * 0.92, "ramp ends", color="0.4", fontsize=8)
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("max |hoop error| at wall vertices / p")
    ax.set_yscale("log")
    ax.set_title("Wall stress under a held pressure (10 MPa, ramp 5 ms)", fontsize=10)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(png, dpi=130)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
