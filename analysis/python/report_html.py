"""The HTML page of a campaign report: tables from the C++ CSVs, figures
beside the page, the notes on missing data, and a small script that sets
document.title to "figures-ok N/M" once every figure has loaded (checked by
the browser test)."""
import html
import math

from report_data import to_number


def fmt(x, digits=3):
    x = to_number(x) if isinstance(x, str) else x
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "&mdash;"
    if x == 0:
        return "0"
    if abs(x) >= 1e5 or abs(x) < 1e-3:
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}" if abs(x) >= 1 else f"{x:.{digits}f}"


def prob_cell(row):
    if row is None or to_number(row["trials"]) <= 0:
        return "&mdash;"
    return (f"{fmt(row['estimate'])} <span class=ci>[{fmt(row['lower'])}, {fmt(row['upper'])}]</span>")


def table(header, rows, cls=""):
    out = [f"<table class='{cls}'><thead><tr>" + "".join(f"<th>{h}</th>" for h in header) + "</tr></thead><tbody>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def e(text):
    return html.escape(str(text))


STYLE = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1250px; color: #222; }
h1 { font-size: 1.5em; } h2 { border-bottom: 1px solid #bbb; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.82em; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: right; }
th { background: #eef; } td:nth-child(2) { text-align: left; }
.ci { color: #666; font-size: 0.9em; }
.notes { background: #fff7d6; border: 1px solid #e0c060; padding: 0.5em 1em; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.85em; color: #444; max-width: 1100px; }
code { background: #f3f3f3; padding: 0 3px; }
"""

SCRIPT = """
<script>
window.addEventListener('load', function () {
  var images = document.images, ok = 0;
  for (var i = 0; i < images.length; ++i)
    if (images[i].complete && images[i].naturalWidth > 0) ++ok;
  document.title = 'figures-ok ' + ok + '/' + images.length;
  document.body.setAttribute('data-figures-loaded', ok + '/' + images.length);
});
</script>
"""


def provenance(data):
    c = data.manifest["campaign"]
    if not c["present"]:
        return "<p>Campaign provenance: <b>missing</b> (the campaign table has no row).</p>"
    items = [("campaign", c["name"]), ("spec", c["spec_path"]), ("spec hash", c["spec_hash"]),
             ("master seed", c["master_seed"]), ("program", c["program_version"]),
             ("git revision", c["git_revision"]), ("created", c["created_at"]),
             ("realisations per point", c["realisations_per_point"]), ("store", data.manifest["store"])]
    return table(["", ""], [(f"<b>{e(k)}</b>", e(v)) for k, v in items], "provenance")


def overview(data):
    factors = data.manifest["factor_names"]
    rows = []
    for row in data.tables["design_points"]:
        rows.append([row["design_point_id"], e(row["label"])] + [e(row[f]) for f in factors] +
                    [f"{row['done']}/{row['total']}", row["failed"],
                     str(int(to_number(row["queued"]) + to_number(row["running"])))])
    return table(["dp", "label"] + [e(f) for f in factors] + ["done", "failed", "queued/running"], rows)


def activation(data):
    P = data.perforations
    rows = []
    for p in data.points:
        cells = [str(p["id"]), e(p["label"])]
        for k in range(P + 1):
            r = data.rows("active_count", design_point_id=p["id"], k=k)
            cells.append(prob_cell(r[0] if r else None))
        m = data.metric_row(p["id"], "active_perforations")
        cells.append(f"{fmt(m['mean'])} &plusmn; {fmt(m['standard_error'])}" if m and to_number(m["count"]) > 0
                     else "&mdash;")
        r = data.rows("active_count", design_point_id=p["id"], k=0)
        cells.append(r[0]["trials"] if r else "0")
        rows.append(cells)
    head = ["dp", "label"] + [f"P(K = {k})" for k in range(P + 1)] + ["mean K &plusmn; s.e.", "n"]
    part1 = table(head, rows)
    rows = []
    for p in data.points:
        cells = [str(p["id"]), e(p["label"])]
        for j in range(P):
            r = data.rows("perforation_activation", design_point_id=p["id"], perforation=j)
            cells.append(prob_cell(r[0] if r else None))
        rows.append(cells)
    part2 = table(["dp", "label"] + [f"P(perforation {j} active)" for j in range(P)], rows)
    return (part1 + "\n<p>Each perforation's activation probability:</p>\n" + part2 +
            "\n<p>By perforation direction (sigma_H along x; the stress-anisotropy effect): P(a perforation "
            "of the group active), pooled over the group's perforations (the interval treats them as "
            "independent draws), and P(every / no perforation of the group active) over realisations:</p>\n" +
            direction_table(data))


def direction_table(data):
    rows = []
    for p in data.points:
        for r in data.rows("perforation_direction", design_point_id=p["id"]):
            sub = lambda prefix: {k: r[prefix + k] for k in ("successes", "trials", "estimate", "lower", "upper")}
            rows.append([str(p["id"]), e(p["label"]), e(r["direction"]), e(r["perforations"]), prob_cell(r),
                         prob_cell(sub("all_")), prob_cell(sub("none_"))])
    return table(["dp", "label", "direction", "perforations", "P(perforation active)", "P(all active)",
                  "P(none active)"], rows)


def _metric_cell(m):
    if m is None or to_number(m["count"]) <= 0:
        return "&mdash;"
    missing = f", {m['missing']} missing" if to_number(m["missing"]) > 0 else ""
    return (f"{fmt(m['mean'])} &plusmn; {fmt(m['standard_error'])}<br><span class=ci>sd {fmt(m['standard_deviation'])}"
            f"; median {fmt(m['median'])} [{fmt(m['q05'])}, {fmt(m['q95'])}]; n={m['count']}{missing}</span>")


def metrics(data):
    """Wide tables: a row per design point, a cell per metric (mean +- s.e., sd, median, 5-95% range)."""
    groups = [list(data.manifest["key_metrics"]),
              [f"perforation_{j}.fracture_length" for j in range(data.perforations)],
              [f"perforation_{j}.radial_reach" for j in range(data.perforations)]]
    parts = []
    for names in groups:
        rows = [[str(p["id"]), e(p["label"])] + [_metric_cell(data.metric_row(p["id"], n)) for n in names]
                for p in data.points]
        parts.append(table(["dp", "label"] + [e(n) for n in names], rows))
    return "\n".join(parts)


def comparisons(data):
    rows = data.tables["comparisons"]
    parts = []
    wanted = [("nucleation", "Deterministic vs stochastic nucleation"), ("anisotropy", "Anisotropy")]
    for role, title in wanted:
        factor = data.roles[role]
        if not factor:
            parts.append(f"<h3>{title}</h3><p><b>Not available:</b> factor <code>{e(role)}</code> is absent "
                         f"from the store.</p>")
        elif factor not in data.manifest["compared_factors"]:
            parts.append(f"<h3>{title}</h3><p><b>Not available:</b> factor <code>{e(factor)}</code> has a single "
                         f"level (or no matching design points).</p>")
    P = data.perforations
    headline = ["mean active_perforations", "P(K = 0)", f"P(K = {P})", "mean crack_count", "mean fracture_length",
                "mean radial_reach"]
    for factor in data.manifest["compared_factors"]:
        title = {data.roles["nucleation"]: "Deterministic vs stochastic nucleation",
                 data.roles["anisotropy"]: "Anisotropy"}.get(factor, "Factor")
        sel = [r for r in rows if r["factor"] == factor]
        groups, levels = [], []
        for r in sel:
            if r["group"] not in groups:
                groups.append(r["group"])
            if r["level"] not in levels:
                levels.append(r["level"])
        quantities = [q for q in headline if any(r["quantity"] == q for r in sel)]
        head1 = "<tr><th rowspan=2>other factors</th>" + "".join(
            f"<th colspan={len(levels)}>{e(q)}</th>" for q in quantities) + "</tr>"
        head2 = "<tr>" + "".join(f"<th>{e(lv)}</th>" for _ in quantities for lv in levels) + "</tr>"
        body = []
        for g in groups:
            cells = [f"<td style='text-align:left'>{e(g)}</td>"]
            for q in quantities:
                for lv in levels:
                    c = [r for r in sel if r["group"] == g and r["quantity"] == q and r["level"] == lv]
                    if c and to_number(c[0]["n"]) > 0:
                        cells.append(f"<td>{fmt(c[0]['estimate'])}<br><span class=ci>[{fmt(c[0]['lower'])}, "
                                     f"{fmt(c[0]['upper'])}]</span></td>")
                    else:
                        cells.append("<td>&mdash;</td>")
            body.append("<tr>" + "".join(cells) + "</tr>")
        parts.append(f"<h3>{title}: <code>{e(factor)}</code></h3>")
        parts.append(f"<p>Columns: {e(factor)} = {', '.join(e(lv) for lv in levels)}; rows: the levels of the other "
                     f"factors held fixed. Every quantity (all P(K = k)) is in <code>tables/comparisons.csv</code>."
                     f"</p>")
        parts.append("<table><thead>" + head1 + head2 + "</thead><tbody>" + "".join(body) + "</tbody></table>")
    return "\n".join(parts)


def requirements(data):
    """One row per design point: the binding probability, then the realisations each key mean needs."""
    means = [f"mean {m}" for m in data.manifest["key_metrics"]]
    rows = []
    for p in data.points:
        reqs = data.rows("required_realisations", design_point_id=p["id"])
        props = [r for r in reqs if r["kind"] == "proportion" and r["required"] != ""]
        cells = [str(p["id"]), e(p["label"])]
        if props:
            worst = max(props, key=lambda r: to_number(r["required"]))
            cells += [worst["n"], f"{e(worst['quantity'])} = {fmt(worst['estimate'])}", fmt(worst["half_width_now"]),
                      worst["required"], f"<b>{worst['additional']}</b>"]
        else:
            cells += ["0", "&mdash;", "&mdash;", "&mdash;", "&mdash;"]
        for m in means:
            r = [x for x in reqs if x["quantity"] == m]
            cells.append(f"{r[0]['additional']} <span class=ci>(of {r[0]['required']})</span>"
                         if r and r[0]["required"] != "" else "&mdash;")
        rows.append(cells)
    return table(["dp", "label", "n", "binding probability", "half-width now", "required n", "more needed"] +
                 [f"more for {e(m)}" for m in means], rows)


def page(data, figures):
    c = data.manifest["campaign"]
    o = data.manifest["options"]
    title = f"sdgfrac report: {c['name'] or 'campaign'}"
    notes = data.notes
    out = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'>", f"<title>{e(title)}</title>",
           f"<style>{STYLE}</style></head><body>", f"<h1>{e(title)}</h1>", provenance(data)]
    out.append("<h2>What is missing</h2>")
    if notes:
        out.append("<div class='notes'><ul>" + "".join(f"<li>{e(n)}</li>" for n in notes) + "</ul></div>")
    else:
        out.append("<p>Nothing: every realisation finished with all metrics and bulk files.</p>")
    out += ["<h2>Design points</h2>", overview(data)]
    out += ["<h2>Active perforations</h2>",
            f"<p>K is the number of active perforations of a realisation. Cells: estimate "
            f"<span class=ci>[{e(data.interval_name())} interval]</span> over the finished realisations.</p>",
            activation(data)]
    out.append("<h2>Figures</h2>")
    for path, caption in figures:
        out.append(f"<figure><img src='{e(path)}' alt='{e(path)}'><figcaption>{e(caption)}</figcaption></figure>")
    out += ["<h2>Cracks and lengths</h2>",
            "<p>Cells: mean &plusmn; standard error (s.d. / sqrt(n)), then the standard deviation, the median and "
            "the 5%&ndash;95% quantile range (linear interpolation between order statistics). Lengths and reaches "
            "in metres. Every metric of the store, with quartiles, is in <code>tables/metric_summary.csv</code>."
            "</p>", metrics(data)]
    out += ["<h2>Comparisons</h2>", comparisons(data)]
    out += ["<h2>Realisations needed</h2>",
            f"<p>Realisations each design point needs so that every probability's {e(data.interval_name())} "
            f"interval has half-width &le; {fmt(o['half_width'])} (the binding one shown), and each mean's "
            f"Student-t interval half-width &le; {fmt(100 * o['mean_relative_half_width'])}% of the mean; computed "
            f"at the current estimates.</p>", requirements(data)]
    out += ["<h2>How to read the intervals</h2>",
            "<p>A 95% interval for a probability is a range built so that, over repeated campaigns, 95% of such "
            "ranges cover the true probability. The Wilson score interval (default) is close to that coverage "
            "even for few realisations and for probabilities near 0 or 1, where the textbook p &plusmn; "
            "1.96&middot;sqrt(p(1-p)/n) fails (it gives [0, 0] for 0 of n). Clopper&ndash;Pearson "
            "(<code>--clopper-pearson</code>) inverts the binomial tails exactly and is conservative: at least "
            "95% coverage, wider. Two design points whose intervals do not overlap differ clearly; overlapping "
            "intervals do not prove equality. Interval width shrinks like 1/sqrt(n): halving it needs four "
            "times the realisations (see <i>Realisations needed</i>).</p>"]
    out.append("<h2>Tables</h2><ul>" + "".join(
        f"<li><a href='{e(rel)}'>{e(rel)}</a></li>" for rel in data.manifest["tables"].values()) + "</ul>")
    out.append(SCRIPT)
    out.append("</body></html>")
    return "\n".join(out)
