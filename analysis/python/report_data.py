"""Loads the tables `sdgfrac report` wrote (CSV + report.json).

Every statistic here was computed by the C++ analysis library
(include/sdgfrac/analysis/statistics.hpp); this module only reads them.
"""
import csv
import json
import math
import os


def to_number(text):
    """CSV cell to float; empty cells (NaN / NULL in the store) become nan."""
    if text is None or text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


class ReportData:
    """The manifest and the tables of one report directory."""

    def __init__(self, manifest_path):
        self.out = os.path.dirname(os.path.abspath(manifest_path))
        with open(manifest_path, encoding="utf-8") as f:
            self.manifest = json.load(f)
        self.tables = {name: read_csv(os.path.join(self.out, rel))
                       for name, rel in self.manifest["tables"].items()}
        self.notes = list(self.manifest["notes"])  # figures add theirs
        self.points = self.manifest["design_points"]
        self.perforations = int(self.manifest["perforations"])
        self.roles = self.manifest["roles"]
        self.confidence = float(self.manifest["options"]["confidence"])
        self.method = self.manifest["options"]["method"]

    def interval_name(self):
        pct = f"{100 * self.confidence:g}%"
        return f"{pct} {'Wilson' if self.method == 'wilson' else 'Clopper-Pearson'}"

    def point(self, point_id):
        for p in self.points:
            if p["id"] == point_id:
                return p
        return None

    def factor_text(self, point, factor):
        f = point["factors"].get(factor)
        return f["text"] if f else "(none)"

    def factor_value(self, point, factor):
        f = point["factors"].get(factor)
        if not f or f["value"] is None:
            return math.nan
        return float(f["value"])

    def short_label(self, point):
        """The factor levels ("10us / weibull"), or the label when there are no factors."""
        parts = [self.factor_text(point, name) for name in self.manifest["factor_names"]]
        return " / ".join(parts) if parts else point["label"]

    def curve_key(self, point):
        """Levels of every factor except the ramp time: one curve per key."""
        parts = [f"{name}={self.factor_text(point, name)}"
                 for name in self.manifest["factor_names"] if name != self.roles["ramp_time"]]
        return ", ".join(parts) if parts else "all"

    def rows(self, table, **match):
        out = []
        for row in self.tables[table]:
            if all(str(row[k]) == str(v) for k, v in match.items()):
                out.append(row)
        return out

    def metric_row(self, point_id, metric):
        rows = self.rows("metric_summary", design_point_id=point_id, metric=metric)
        return rows[0] if rows else None

    def done_values(self, point_id, column):
        """Raw per-realisation values of a column of realisations.csv (finished only)."""
        values = []
        for row in self.tables["realisations"]:
            if row["design_point_id"] == str(point_id) and row["status"] == "done" and column in row:
                v = to_number(row[column])
                if not math.isnan(v):
                    values.append(v)
        return values
