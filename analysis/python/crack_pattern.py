"""Crack patterns of single realisations, side by side (docs figures).

Usage: crack_pattern.py OUT.png HALF_WIDTH TITLE=BULK.h5 [TITLE=BULK.h5 ...]

Each BULK.h5 is a realisation's bulk file (`sdgfrac simulate --out DIR`
writes DIR/bulk/realisation_0.h5; a campaign store keeps one per
realisation). Drawn as in the report's gallery: mesh, wall, perforations,
crack edges coloured by damage D; the view is the square of the given
half-width around the wellbore.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from report_gallery import _draw_pattern, _read_pattern  # noqa: E402


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    out, half = argv[1], float(argv[2])
    panels = [a.rsplit("=", 1) for a in argv[3:]]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.5 * len(panels), 4.8), squeeze=False)
    norm = plt.Normalize(0.0, 1.0)
    lines = None
    for ax, (title, path) in zip(axes[0], panels):
        lines = _draw_pattern(ax, *_read_pattern(path), norm) or lines
        ax.set_xlim(-half, half)
        ax.set_ylim(-half, half)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=10)
    if lines is not None:
        fig.colorbar(lines, ax=list(axes[0]), label="damage D", shrink=0.8)
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
