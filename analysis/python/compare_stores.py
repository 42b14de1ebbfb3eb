#!/usr/bin/env python3
"""Per-seed agreement of two stores of the same campaign run two ways
(docs/quiet-jump.md: with and without the quiet-stretch jump).

    compare_stores.py STORE_A STORE_B [tolerance]      default tolerance 0.02

Realisations are matched by id (the same master seed and design gives the
same seeds; the script checks the seeds). For each pair done in both it
prints breakdown pressure, active perforations, fracture length and
tetrahedra; then the count of breakdowns within the tolerance, of equal
active counts, the fracture-length means with their standard errors, and
the ratio of the summed tetrahedra."""
import math
import sqlite3
import sys


def load(store):
    db = sqlite3.connect(f"{store}/campaign.sqlite")
    seeds = dict(db.execute("select id, seeds_json from realisations where status = 'done'").fetchall())
    rows = db.execute("select realisation_id, name, value from metrics").fetchall()
    metrics = {}
    for rid, name, value in rows:
        if rid in seeds:
            metrics.setdefault(rid, {})[name] = value
    return seeds, metrics


def mean_and_error(values):
    n = len(values)
    m = sum(values) / n
    var = sum((v - m) ** 2 for v in values) / (n - 1) if n > 1 else float("nan")
    return m, math.sqrt(var / n)


def main():
    a_store, b_store = sys.argv[1], sys.argv[2]
    tolerance = float(sys.argv[3]) if len(sys.argv) > 3 else 0.02
    seeds_a, a = load(a_store)
    seeds_b, b = load(b_store)
    ids = sorted(set(a) & set(b))
    for rid in ids:
        if seeds_a[rid] != seeds_b[rid]:
            sys.exit(f"realisation {rid}: the seeds differ ({seeds_a[rid]} / {seeds_b[rid]})")
    print(f"{'id':>3} {'breakdown A / B [MPa]':>22} {'diff':>7} {'active':>7} {'length A / B [m]':>17} {'tets A / B':>20}")
    within = equal = 0
    length_a, length_b, tets_a, tets_b = [], [], 0.0, 0.0
    for rid in ids:
        x, y = a[rid], b[rid]
        pa, pb = x["breakdown_pressure"], y["breakdown_pressure"]
        diff = (pa - pb) / pb
        within += abs(diff) <= tolerance
        equal += x["active_perforations"] == y["active_perforations"]
        length_a.append(x["fracture_length"])
        length_b.append(y["fracture_length"])
        tets_a += x["tetrahedra"]
        tets_b += y["tetrahedra"]
        print(f"{rid:3d} {pa / 1e6:10.3f} / {pb / 1e6:9.3f} {100 * diff:+6.2f}% "
              f"{int(x['active_perforations']):3d} / {int(y['active_perforations'])} "
              f"{x['fracture_length']:8.4f} / {y['fracture_length']:.4f} "
              f"{x['tetrahedra'] / 1e6:8.1f}M / {y['tetrahedra'] / 1e6:.1f}M")
    n = len(ids)
    ma, ea = mean_and_error(length_a)
    mb, eb = mean_and_error(length_b)
    print(f"{n} pairs: breakdown within {100 * tolerance:g} % in {within}, active equal in {equal}; "
          f"fracture length {ma:.4f} +- {ea:.4f} (A) against {mb:.4f} +- {eb:.4f} (B); "
          f"tetrahedra A / B = {tets_a / tets_b:.3f}")


if __name__ == "__main__":
    main()
