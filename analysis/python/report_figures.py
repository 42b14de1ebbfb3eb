"""Statistics figures of a campaign report, drawn from the C++ tables.

Each function returns (file name, caption) or raises; returning None means
there was nothing to draw (the reason is added to data.notes).
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from report_data import to_number  # noqa: E402

DPI = 110


def _save(fig, data, name):
    os.makedirs(os.path.join(data.out, "figures"), exist_ok=True)
    path = os.path.join("figures", name)
    fig.savefig(os.path.join(data.out, path), dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return path


def _grid(count, columns=3, size=(4.2, 3.2)):
    columns = max(1, min(columns, count))
    rows = int(math.ceil(count / columns))
    fig, axes = plt.subplots(rows, columns, figsize=(size[0] * columns, size[1] * rows), squeeze=False)
    flat = axes.ravel()
    for ax in flat[count:]:
        ax.set_visible(False)
    return fig, flat[:count]


def _short(label, width=28):
    return label if len(label) <= width else label[: width - 1] + "~"


def _probability_panels(data, table, index_column, indices, title_of, name, caption):
    """One panel per index (k or perforation): estimate vs ramp time, a curve per other-factor key."""
    if not data.points:
        data.notes.append(f"{name}: no design points")
        return None
    ramp = data.roles["ramp_time"]
    fig, axes = _grid(len(indices))
    keys = []
    for p in data.points:
        key = data.curve_key(p)
        if key not in keys:
            keys.append(key)
    colours = plt.cm.tab10(np.linspace(0, 1, 10))
    drawn = 0
    for ax, index in zip(axes, indices):
        for ci, key in enumerate(keys):
            xs, est, lo, hi = [], [], [], []
            for p in data.points:
                if data.curve_key(p) != key:
                    continue
                row = data.rows(table, design_point_id=p["id"], **{index_column: index})
                if not row or to_number(row[0]["trials"]) <= 0:
                    continue
                x = data.factor_value(p, ramp) if ramp else float(p["id"])
                if math.isnan(x):
                    continue
                xs.append(x)
                est.append(to_number(row[0]["estimate"]))
                lo.append(to_number(row[0]["lower"]))
                hi.append(to_number(row[0]["upper"]))
            if not xs:
                continue
            order = np.argsort(xs)
            xs, est, lo, hi = (np.asarray(v)[order] for v in (xs, est, lo, hi))
            colour = colours[ci % 10]
            ax.plot(xs, est, "o-", color=colour, label=key, ms=4)
            ax.fill_between(xs, lo, hi, color=colour, alpha=0.18, lw=0)
            drawn += 1
        ax.set_ylim(-0.03, 1.03)
        ax.set_title(title_of(index))
        if ramp:
            ax.set_xscale("log")
            ax.set_xlabel(f"{ramp} [s]")
        else:
            ax.set_xlabel("design point")
        ax.set_ylabel("probability")
        ax.grid(alpha=0.3, which="both")
    if drawn == 0:
        plt.close(fig)
        data.notes.append(f"{name}: no finished realisation with a known outcome")
        return None
    handles, labels = axes[0].get_legend_handles_labels()
    for ax in axes[1:]:
        h, l = ax.get_legend_handles_labels()
        for hh, ll in zip(h, l):
            if ll not in labels:
                handles.append(hh)
                labels.append(ll)
    fig.legend(handles, labels, loc="lower center", ncol=min(3, len(labels)), fontsize=8,
               bbox_to_anchor=(0.5, -0.02 - 0.03 * math.ceil(len(labels) / 3)))
    fig.tight_layout()
    return _save(fig, data, name), caption


def activation_vs_ramp(data):
    P = data.perforations
    axis = "the ramp time t_r (log axis)" if data.roles["ramp_time"] else "the design point (no ramp-time factor)"
    return _probability_panels(
        data, "active_count", "k", list(range(P + 1)), lambda k: f"P(K = {k} active perforations)",
        "activation_vs_ramp.png",
        f"Probability of exactly K active perforations against {axis}, one curve per level of the other "
        f"factors (nucleation model, anisotropy, ...); bands are {data.interval_name()} intervals.")


def perforation_activation(data):
    P = data.perforations
    return _probability_panels(
        data, "perforation_activation", "perforation", list(range(P)),
        lambda j: f"P(perforation {j} active)", "perforation_activation.png",
        f"Probability that each perforation (0: +x, 1: +y, 2: -x, 3: -y) is active, with "
        f"{data.interval_name()} bands.")


def active_count_bars(data):
    P = data.perforations
    labels, fractions = [], []
    for p in data.points:
        rows = data.rows("active_count", design_point_id=p["id"])
        if not rows or to_number(rows[0]["trials"]) <= 0:
            continue
        labels.append(f"{p['id']}: {_short(data.short_label(p), 36)}")
        fractions.append([to_number(r["estimate"]) for r in sorted(rows, key=lambda r: int(r["k"]))])
    if not labels:
        data.notes.append("active_count_bars.png: no finished realisation with a known K")
        return None
    fractions = np.asarray(fractions)
    fig, ax = plt.subplots(figsize=(max(5.0, 0.55 * len(labels) + 2), 4.2))
    bottom = np.zeros(len(labels))
    colours = plt.cm.viridis(np.linspace(0.1, 0.95, P + 1))
    for k in range(P + 1):
        ax.bar(range(len(labels)), fractions[:, k], bottom=bottom, color=colours[k], label=f"K = {k}")
        bottom += fractions[:, k]
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, rotation=60, ha="right", fontsize=7)
    ax.set_ylabel("fraction of finished realisations")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=8, bbox_to_anchor=(1.01, 1), loc="upper left")
    fig.tight_layout()
    return _save(fig, data, "active_count_bars.png"), \
        "Distribution of the number K of active perforations per design point (stacked fractions)."


def _box_panels(data, metrics, name, caption):
    fig, axes = _grid(len(metrics), columns=3, size=(max(4.2, 0.5 * len(data.points) + 1.5), 3.4))
    drawn = 0
    rng = np.random.default_rng(0)  # jitter of the raw points only
    for ax, metric in zip(axes, metrics):
        stats, positions, ticks = [], [], []
        for i, p in enumerate(data.points):
            row = data.metric_row(p["id"], metric)
            if not row or to_number(row["count"]) <= 0:
                continue
            stats.append({"med": to_number(row["median"]), "q1": to_number(row["q25"]), "q3": to_number(row["q75"]),
                          "whislo": to_number(row["q05"]), "whishi": to_number(row["q95"]),
                          "mean": to_number(row["mean"]), "fliers": [], "label": str(p["id"])})
            positions.append(i)
            ticks.append(str(p["id"]))
            values = data.done_values(p["id"], metric)
            if values:
                ax.plot(i + rng.uniform(-0.18, 0.18, len(values)), values, ".", color="0.35", ms=2.5, alpha=0.6)
        if stats:
            ax.bxp(stats, positions=positions, showmeans=True, widths=0.5,
                   meanprops={"marker": "D", "markerfacecolor": "tab:red", "markeredgecolor": "tab:red", "ms": 3})
            drawn += 1
        else:
            ax.text(0.5, 0.5, "no values", transform=ax.transAxes, ha="center")
        ax.set_title(metric, fontsize=9)
        ax.set_xlabel("design point")
        ax.grid(alpha=0.3, axis="y")
    if drawn == 0:
        plt.close(fig)
        data.notes.append(f"{name}: no metric values to draw")
        return None
    fig.tight_layout()
    return _save(fig, data, name), caption


def distributions(data):
    metrics = [m for m in data.manifest["key_metrics"]] + ["active_perforations"]
    return _box_panels(
        data, metrics, "distributions.png",
        "Crack count, microcracks, branching events, total fracture length [m], radial reach [m] and active "
        "perforations per design point: box = quartiles, whiskers = 5% and 95% quantiles, line = median, "
        "red diamond = mean (all from the C++ tables); grey dots are the individual realisations.")


def perforation_lengths(data):
    metrics = [f"perforation_{j}.{field}" for field in ("fracture_length", "radial_reach")
               for j in range(data.perforations)]
    return _box_panels(
        data, metrics, "perforation_lengths.png",
        "Per-perforation fracture length [m] and radial reach [m] (box = quartiles, whiskers = 5% / 95%).")


def convergence(data, limit=12):
    points = [p for p in data.points if data.rows("convergence", design_point_id=p["id"])]
    if not points:
        data.notes.append("convergence.png: no finished realisation with a known K")
        return None
    if len(points) > limit:
        data.notes.append(f"convergence.png shows the first {limit} of {len(points)} design points "
                          "(tables/convergence.csv holds all)")
        points = points[:limit]
    fig, axes = _grid(len(points), columns=3, size=(4.2, 3.0))
    colours = plt.cm.viridis(np.linspace(0.1, 0.95, data.perforations + 1))
    for ax, p in zip(axes, points):
        rows = data.rows("convergence", design_point_id=p["id"])
        for k in range(data.perforations + 1):
            series = [r for r in rows if r["k"] == str(k)]
            if not series or to_number(series[-1]["successes"]) == 0:
                continue  # never observed: its running estimate is identically 0
            n = np.array([to_number(r["n"]) for r in series])
            ax.plot(n, [to_number(r["estimate"]) for r in series], color=colours[k], label=f"K = {k}")
            ax.fill_between(n, [to_number(r["lower"]) for r in series], [to_number(r["upper"]) for r in series],
                            color=colours[k], alpha=0.18, lw=0)
        ax.set_ylim(-0.03, 1.03)
        ax.set_title(f"{p['id']}: {_short(data.short_label(p), 40)}", fontsize=8)
        ax.set_xlabel("finished realisations n")
        ax.set_ylabel("running P(K = k)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    return _save(fig, data, "convergence.png"), \
        (f"Monte Carlo convergence: running estimate of P(K = k) after the first n finished realisations "
         f"(realisation-index order) with its {data.interval_name()} interval.")
