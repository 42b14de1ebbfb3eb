"""Crack-pattern gallery and energy histories from the per-realisation HDF5
bulk files (docs/store.md): /mesh/vertices, /mesh/edge_vertices,
/mesh/edge_tags (1 outer, 2 wellbore wall, 3 perforation), /cracks/edges,
/cracks/damage, /energy/{time,input_work,kinetic,strain,dissipated}.
"""
import math

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from report_figures import _grid, _save, _short  # noqa: E402

TAG_OUTER, TAG_WELLBORE, TAG_PERFORATION = 1, 2, 3


def _segments(vertices, pairs):
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    return vertices[pairs]  # (n, 2, 2)


def _read_pattern(path):
    with h5py.File(path, "r") as f:
        vertices = np.asarray(f["/mesh/vertices"], dtype=float).reshape(-1, 2)
        edges = np.asarray(f["/mesh/edge_vertices"]).reshape(-1, 2)
        tags = np.asarray(f["/mesh/edge_tags"]).ravel()
        cracks = np.asarray(f["/cracks/edges"]).reshape(-1, 2) if "/cracks/edges" in f else np.zeros((0, 2), int)
        damage = np.asarray(f["/cracks/damage"], dtype=float).ravel() if "/cracks/damage" in f else \
            np.ones(len(cracks))
    return vertices, edges, tags, cracks, damage


def _draw_pattern(ax, vertices, edges, tags, cracks, damage, norm):
    interior = edges[tags == 0]
    if 0 < len(interior) <= 200000:
        ax.add_collection(LineCollection(_segments(vertices, interior), colors="0.85", linewidths=0.15))
    for tag, colour, width in ((TAG_OUTER, "black", 1.0), (TAG_WELLBORE, "navy", 1.2),
                               (TAG_PERFORATION, "tab:green", 2.4)):
        chosen = edges[tags == tag]
        if len(chosen):
            ax.add_collection(LineCollection(_segments(vertices, chosen), colors=colour, linewidths=width))
    lines = None
    if len(cracks):
        lines = LineCollection(_segments(vertices, cracks), cmap="plasma", norm=norm, linewidths=1.4)
        lines.set_array(damage)
        ax.add_collection(lines)
    return lines


def gallery(data):
    picks = data.manifest["gallery"]
    if not picks:
        return None  # the C++ notes say why
    fig, axes = _grid(len(picks), columns=3, size=(4.0, 4.0))
    norm = plt.Normalize(0.0, 1.0)
    mappable, drawn = None, 0
    for ax, pick in zip(axes, picks):
        rid = pick["realisation_id"]
        try:
            vertices, edges, tags, cracks, damage = _read_pattern(pick["bulk_file"])
        except Exception as error:  # unreadable or incomplete bulk file: say so, keep going
            data.notes.append(f"gallery: realisation {rid}: cannot read {pick['bulk_file']} ({error})")
            ax.text(0.5, 0.5, f"realisation {rid}\nbulk file unreadable", transform=ax.transAxes, ha="center")
            ax.set_axis_off()
            continue
        lines = _draw_pattern(ax, vertices, edges, tags, cracks, damage, norm)
        mappable = lines or mappable
        # Zoom on the wellbore, perforations and cracks; the inset shows the whole domain.
        focus = [vertices[edges[np.isin(tags, (TAG_WELLBORE, TAG_PERFORATION))].ravel()]]
        if len(cracks):
            focus.append(vertices[cracks.ravel()])
        focus = np.concatenate([f for f in focus if len(f)]) if any(len(f) for f in focus) else vertices
        lo, hi = focus.min(axis=0), focus.max(axis=0)
        centre, half = 0.5 * (lo + hi), 0.5 * max((hi - lo).max(), 1e-9) * 1.15
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_aspect("equal")
        point = data.point(pick["design_point_id"])
        k = pick["active_perforations"]
        ax.set_title(f"realisation {rid} (dp {pick['design_point_id']}, #{pick['realisation_index']})\n"
                     f"{_short(data.short_label(point) if point else '', 36)}; K = "
                     f"{'?' if k is None or (isinstance(k, float) and math.isnan(k)) else int(k)}", fontsize=8)
        ax.tick_params(labelsize=7)
        inset = ax.inset_axes([0.70, 0.70, 0.29, 0.29])
        outer = edges[tags == TAG_OUTER]
        if len(outer):
            inset.add_collection(LineCollection(_segments(vertices, outer), colors="black", linewidths=0.6))
        if len(cracks):
            inset.add_collection(LineCollection(_segments(vertices, cracks), colors="tab:orange", linewidths=0.6))
        inset.add_patch(Rectangle(centre - half, 2 * half, 2 * half, fill=False, ec="tab:blue", lw=0.6))
        vlo, vhi = vertices.min(axis=0), vertices.max(axis=0)
        inset.set_xlim(vlo[0], vhi[0])
        inset.set_ylim(vlo[1], vhi[1])
        inset.set_aspect("equal")
        inset.set_xticks([])
        inset.set_yticks([])
        drawn += 1
    if drawn == 0:
        plt.close(fig)
        data.notes.append("gallery: no bulk file could be read")
        return None
    if mappable is not None:
        fig.colorbar(mappable, ax=list(axes), shrink=0.6, label="damage D")
    return _save(fig, data, "gallery.png"), \
        ("Crack patterns of chosen realisations (the most frequent K of each design point first): mesh outline "
         "(black), wellbore wall (navy), perforations (green), crack edges coloured by damage D; zoomed on the "
         "wellbore region, the inset shows the whole domain with the zoom window.")


def energy_histories(data):
    picks = data.manifest["gallery"]
    if not picks:
        return None
    fig, axes = _grid(len(picks), columns=3, size=(4.2, 3.0))
    drawn = 0
    for ax, pick in zip(axes, picks):
        rid = pick["realisation_id"]
        try:
            with h5py.File(pick["bulk_file"], "r") as f:
                if "/energy/time" not in f:
                    raise KeyError("no /energy group")
                t = np.asarray(f["/energy/time"], dtype=float).ravel()
                series = {name: np.asarray(f[f"/energy/{name}"], dtype=float).ravel()
                          for name in ("input_work", "kinetic", "strain", "dissipated") if f"/energy/{name}" in f}
        except Exception as error:
            data.notes.append(f"energy history of realisation {rid} unavailable ({error})")
            ax.text(0.5, 0.5, f"realisation {rid}\nno energy history", transform=ax.transAxes, ha="center")
            ax.set_axis_off()
            continue
        if len(t) == 0:
            data.notes.append(f"energy history of realisation {rid} is empty")
            ax.set_axis_off()
            continue
        for name, values in series.items():
            ax.plot(t * 1e3, values, label=name)
        parts = [series[n] for n in ("kinetic", "strain", "dissipated") if n in series]
        if parts and "input_work" in series:
            ax.plot(t * 1e3, np.sum(parts, axis=0), "k--", lw=0.8, label="K + U + D")
        ax.set_xlabel("time [ms]")
        ax.set_ylabel("energy [J/m]")
        ax.set_title(f"realisation {rid} (dp {pick['design_point_id']})", fontsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
        drawn += 1
    if drawn == 0:
        plt.close(fig)
        data.notes.append("energy histories: none of the gallery realisations has one")
        return None
    fig.tight_layout()
    return _save(fig, data, "energy.png"), \
        ("Energy histories of the gallery realisations: input work W, kinetic K, strain U and dissipated D; "
         "the dashed K + U + D should follow W (energy balance).")
