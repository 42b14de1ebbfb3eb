"""Checks the CSV tables of `sdgfrac report` against direct SQL queries on
the store, and the intervals / sample sizes against their closed forms.

Usage: check_report_tables.py STORE REPORT_DIR [--half-width W]
Exit status 0 when every check passes; prints each failure.
"""
import argparse
import csv
import math
import os
import sqlite3
import sys

Z95 = 1.959963984540054
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def close(a, b, tol=1e-9):
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def num(text):
    return None if text == "" else float(text)


def rows(report, name):
    with open(os.path.join(report, "tables", name + ".csv"), newline="") as f:
        return list(csv.DictReader(f))


def wilson(k, n, z=Z95):
    """Wilson score interval, written out from its definition."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    denominator = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)


def wilson_sample_size(p, w, z=Z95):
    """Larger root of W^2 (n + z^2)^2 = z^2 (p (1 - p) n + z^2 / 4), rounded up."""
    a, b = w * w, 2 * w * w * z * z - z * z * p * (1 - p)
    c = w * w * z ** 4 - z ** 4 / 4
    return math.ceil((-b + math.sqrt(b * b - 4 * a * c)) / (2 * a))


def binomial_cdf(k, n, p):
    """P(X <= k) for X ~ Binomial(n, p), summed term by term."""
    return sum(math.comb(n, i) * p ** i * (1 - p) ** (n - i) for i in range(k + 1))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("store")
    parser.add_argument("report")
    parser.add_argument("--half-width", type=float, default=0.05)
    args = parser.parse_args()
    db = sqlite3.connect(f"file:{os.path.join(args.store, 'campaign.sqlite')}?mode=ro", uri=True)
    q = lambda sql, *p: db.execute(sql, p).fetchall()  # noqa: E731

    # Status counts per design point.
    for r in rows(args.report, "design_points"):
        dp = int(r["design_point_id"])
        for status in ("done", "failed", "queued", "running"):
            (count,), = q("SELECT COUNT(*) FROM realisations WHERE design_point_id = ? AND status = ?", dp, status)
            check(int(r[status]) == count, f"dp {dp}: {status} = {r[status]}, SQL says {count}")

    # P(K = k): the metric where present, else the number of active perforation rows.
    k_sql = """SELECT COUNT(*) FROM realisations r
               LEFT JOIN metrics m ON m.realisation_id = r.id AND m.name = 'active_perforations'
               WHERE r.status = 'done' AND r.design_point_id = ? AND
                 COALESCE(m.value, (SELECT CASE WHEN COUNT(*) = 4 THEN SUM(active) END FROM perforations p
                                    WHERE p.realisation_id = r.id)) {}"""
    for r in rows(args.report, "active_count"):
        dp, k = int(r["design_point_id"]), int(r["k"])
        (successes,), = q(k_sql.format("= ?"), dp, k)
        (trials,), = q(k_sql.format("IS NOT NULL"), dp)
        check(int(r["successes"]) == successes, f"dp {dp} K={k}: successes {r['successes']}, SQL {successes}")
        check(int(r["trials"]) == trials, f"dp {dp} K={k}: trials {r['trials']}, SQL {trials}")
        if r["method"] == "wilson":
            lo, hi = wilson(successes, trials)
            check(close(num(r["lower"]), lo) and close(num(r["upper"]), hi),
                  f"dp {dp} K={k}: interval [{r['lower']}, {r['upper']}] vs Wilson [{lo}, {hi}]")
        elif r["method"] == "clopper-pearson" and trials > 0:
            # Exact interval: P(X >= k | lower) = 0.025 = P(X <= k | upper), at the ends 0 and 1.
            lo, hi = num(r["lower"]), num(r["upper"])
            check(lo == 0.0 if successes == 0 else abs(1 - binomial_cdf(successes - 1, trials, lo) - 0.025) < 1e-8,
                  f"dp {dp} K={k}: Clopper-Pearson lower bound {lo} is not where P(X >= k) = 0.025")
            check(hi == 1.0 if successes == trials else abs(binomial_cdf(successes, trials, hi) - 0.025) < 1e-8,
                  f"dp {dp} K={k}: Clopper-Pearson upper bound {hi} is not where P(X <= k) = 0.025")
        check(num(r["lower"]) <= num(r["estimate"]) <= num(r["upper"]) if trials else True,
              f"dp {dp} K={k}: estimate outside its interval")

    for r in rows(args.report, "perforation_activation"):
        dp, j = int(r["design_point_id"]), int(r["perforation"])
        (active, trials), = q("""SELECT COALESCE(SUM(p.active), 0), COUNT(*) FROM perforations p
                                 JOIN realisations r ON r.id = p.realisation_id
                                 WHERE r.status = 'done' AND r.design_point_id = ? AND p.perforation = ?""", dp, j)
        check((int(r["successes"]), int(r["trials"])) == (active, trials),
              f"dp {dp} perforation {j}: {r['successes']}/{r['trials']}, SQL {active}/{trials}")

    # Metric summaries: count, mean, sd, min, max by SQL aggregates.
    checked = 0
    for r in rows(args.report, "metric_summary"):
        dp, metric = int(r["design_point_id"]), r["metric"]
        if metric.startswith("perforation_"):
            j, field = metric[len("perforation_"):].split(".")
            source = f"""SELECT p.{field} FROM perforations p JOIN realisations r ON r.id = p.realisation_id
                         WHERE r.status = 'done' AND r.design_point_id = ? AND p.perforation = {int(j)}"""
        else:
            source = f"""SELECT m.value FROM metrics m JOIN realisations r ON r.id = m.realisation_id
                         WHERE r.status = 'done' AND r.design_point_id = ? AND m.name = '{metric}'"""
        (n, mean, lo, hi), = q(f"WITH x(v) AS ({source}) SELECT COUNT(v), AVG(v), MIN(v), MAX(v) FROM x", dp)
        check(int(r["count"]) == n, f"dp {dp} {metric}: count {r['count']}, SQL {n}")
        if n == 0:
            continue
        check(close(num(r["mean"]), mean), f"dp {dp} {metric}: mean {r['mean']}, SQL {mean}")
        check(close(num(r["min"]), lo) and close(num(r["max"]), hi), f"dp {dp} {metric}: min/max differ from SQL")
        if n >= 2:
            (ss,), = q(f"WITH x(v) AS ({source}) SELECT SUM((v - ?) * (v - ?)) FROM x WHERE v IS NOT NULL",
                       dp, mean, mean)
            sd = math.sqrt(ss / (n - 1))
            check(close(num(r["standard_deviation"]), sd, 1e-7), f"dp {dp} {metric}: sd {r['standard_deviation']}, "
                                                                  f"SQL {sd}")
            check(close(num(r["standard_error"]), sd / math.sqrt(n), 1e-7), f"dp {dp} {metric}: standard error")
        checked += 1
    (finished,), = q("SELECT COUNT(*) FROM realisations WHERE status = 'done'")
    check(checked > 0 or finished == 0, "no metric summary was checked")

    # Realisations needed: the Wilson sample-size quadratic at each estimate.
    for r in rows(args.report, "required_realisations"):
        if r["kind"] != "proportion":
            continue
        p = num(r["estimate"]) if int(r["n"]) > 0 else 0.5
        need = wilson_sample_size(p, args.half_width)
        check(int(r["required"]) == need, f"dp {r['design_point_id']} {r['quantity']}: required {r['required']}, "
                                          f"closed form {need}")
        check(int(r["additional"]) == max(0, need - int(r["n"])), f"{r['quantity']}: additional")

    if failures:
        print("\n".join(failures))
        print(f"{len(failures)} check(s) failed")
        return 1
    print("report tables agree with SQL on the store")
    return 0


if __name__ == "__main__":
    sys.exit(main())
