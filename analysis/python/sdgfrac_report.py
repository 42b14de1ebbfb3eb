"""Figures and the HTML page of a campaign report.

Usage: sdgfrac_report.py OUT/report.json

Run by `sdgfrac report` after it wrote the statistics tables (C++) to
OUT/tables/*.csv and the manifest OUT/report.json. Draws the figures into
OUT/figures/ and writes OUT/index.html. A figure that cannot be drawn
(missing data, unreadable bulk file) becomes a note on the page instead of a
failure. Needs numpy, matplotlib (Agg) and h5py.
"""
import os
import sys
import traceback

import report_figures
import report_gallery
import report_html
from report_data import ReportData

FIGURES = [
    ("activation probability vs ramp time", report_figures.activation_vs_ramp),
    ("per-perforation activation", report_figures.perforation_activation),
    ("active-perforation count distribution", report_figures.active_count_bars),
    ("crack and length distributions", report_figures.distributions),
    ("per-perforation lengths", report_figures.perforation_lengths),
    ("Monte Carlo convergence", report_figures.convergence),
    ("crack-pattern gallery", report_gallery.gallery),
    ("energy histories", report_gallery.energy_histories),
]


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    data = ReportData(argv[1])
    figures = []
    for name, draw in FIGURES:
        try:
            result = draw(data)
        except Exception as error:  # one broken figure must not lose the report
            traceback.print_exc(file=sys.stderr)
            data.notes.append(f"figure '{name}' could not be drawn: {type(error).__name__}: {error}")
            continue
        if result is not None:
            figures.append(result)
    path = os.path.join(data.out, "index.html")
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(report_html.page(data, figures))
    os.replace(path + ".tmp", path)
    print(f"sdgfrac_report: {len(figures)} figure(s), {len(data.notes)} note(s) -> {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
