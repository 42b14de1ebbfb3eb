"""Crack patterns of several realisations on a grid of panels (docs/crack-parameter-study.md).

Usage: crack_pattern_grid.py OUT.png HALF_WIDTH COLUMNS TITLE=BULK.h5 [TITLE=BULK.h5 ...]

As crack_pattern.py (same drawing: mesh, wall, perforations, crack edges
coloured by damage D, view = square of the given half-width around the
wellbore), but with the panels in rows of COLUMNS, for more cases than fit
in one row. A dashed circle marks 0.1 m from the wall (the "near" band of
crack_geometry.py). The PNG is written with a 96-colour palette (small
enough for docs/figures).
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402
from PIL import Image  # noqa: E402

from report_gallery import _draw_pattern, _read_pattern  # noqa: E402

NEAR_RADIUS = 0.2  # wall radius 0.1 m (default geometry) + the 0.1 m near band


def main(argv):
    if len(argv) < 5:
        print(__doc__, file=sys.stderr)
        return 2
    out, half, columns = argv[1], float(argv[2]), int(argv[3])
    panels = [a.rsplit("=", 1) for a in argv[4:]]
    rows = math.ceil(len(panels) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(3.2 * columns + 1.0, 3.3 * rows), squeeze=False,
                             layout="constrained")
    norm = plt.Normalize(0.0, 1.0)
    lines = None
    for ax, (title, path) in zip(axes.ravel(), panels):
        lines = _draw_pattern(ax, *_read_pattern(path), norm) or lines
        ax.add_patch(Circle((0.0, 0.0), NEAR_RADIUS, fill=False, linestyle="--", linewidth=0.6, color="0.4"))
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=9)
        ax.tick_params(labelsize=7)
    for ax in axes.ravel()[len(panels):]:
        ax.set_axis_off()
    if lines is not None:
        fig.colorbar(lines, ax=axes, label="damage D", shrink=0.5)
    fig.savefig(out, dpi=100)
    # Many panels of thin lines: a 96-colour palette keeps the PNG at a third of its size.
    Image.open(out).convert("RGB").quantize(colors=96).save(out, optimize=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
