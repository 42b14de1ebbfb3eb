#!/usr/bin/env python3
"""Wall hoop stress of the pressurised wellbore (no perforations, no in-situ
stress, wall pressure ramped over 0.5 a/c_d) from tools/cavity_dynamic against
the exact cavity response (docs/verification-sdg.md, "Pressurised cavity:
dynamic response").

    plot_cavity_dynamic.py DIR OUT.png

DIR holds the outputs of cavity_dynamic named coarse_p1.txt, coarse_p2.txt,
default_p1.txt, default_p2.txt and (optional) coarse_chord_p1.txt,
coarse_chord_p2.txt.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLUMNS = ["t", "exact", "mean", "min", "max", "maxerr", "srr", "stt", "srr_err", "stt_err"]


def load(path):
    rows = np.loadtxt(path, comments="#")
    return {name: rows[:, k] for k, name in enumerate(COLUMNS)}


def main(directory, out):
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True)
    colours = {1: "tab:blue", 2: "tab:red"}
    for col, (mesh, label) in enumerate([("coarse", "coarse mesh (h_min 25 mm, h_max 0.2 m)"),
                                         ("default", "default mesh (h_min 12.5 mm, h_max 0.1 m)")]):
        top, bottom = axes[0, col], axes[1, col]
        exact_drawn = False
        for order in (1, 2):
            d = load(os.path.join(directory, f"{mesh}_p{order}.txt"))
            if not exact_drawn:
                t = np.concatenate([[0.0], d["t"]])
                top.plot(t, np.concatenate([[0.0], d["exact"]]), "k-", lw=1.5, label="exact (Laplace inversion)")
                exact_drawn = True
            c = colours[order]
            top.plot(d["t"], d["mean"], "-", color=c, lw=1, label=f"SDG p = {order}: mean over wall vertices")
            top.fill_between(d["t"], d["min"], d["max"], color=c, alpha=0.2, lw=0,
                             label=f"SDG p = {order}: min..max over wall vertices")
            bottom.plot(d["t"], d["maxerr"], "o-", color=c, ms=2.5, lw=1, label=f"p = {order}, curved wall")
            chord = os.path.join(directory, f"{mesh}_chord_p{order}.txt")
            if os.path.exists(chord):
                e = load(chord)
                bottom.plot(e["t"], e["maxerr"], "--", color=c, lw=1, label=f"p = {order}, chords loaded with -p n")
        bottom.axhline(0.02, color="grey", lw=0.8, ls=":", label="2 %")
        top.set_title(label, fontsize=10)
        top.set_ylabel(r"wall hoop stress $\sigma_{\theta\theta}(a, t)$ / P")
        bottom.set_ylabel("largest wall-vertex hoop error / P")
        bottom.set_xlabel(r"$t\, c_d / a$")
        bottom.set_yscale("log")
        top.grid(alpha=0.3)
        bottom.grid(alpha=0.3, which="both")
        top.legend(fontsize=7, loc="lower right")
        bottom.legend(fontsize=7, loc="lower right")
    fig.suptitle("Pressurised wellbore, wall pressure ramped to P over 0.5 a/c_d: SDG vertex values vs exact", fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_cavity_dynamic.py DIR OUT.png")
    main(sys.argv[1], sys.argv[2])
