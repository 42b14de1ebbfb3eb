#!/usr/bin/env bash
# `sdgfrac spec` (commented default spec; a campaign's design points) read by
# an independent TOML parser (Python's tomllib), and `sdgfrac export --format
# csv` checked cell by cell against the store's own tables (Python's sqlite3).
# Usage: spec_export.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
PY=$(plotting_python)
ok() { echo "ok   $*"; }
bad() { echo "FAIL: $*"; fail=1; }
one_line_exit2() {  # one_line_exit2 <what> <stderr file> <rc> <expected text>
  if [ "$3" -eq 2 ] && [ "$(wc -l <"$2")" -eq 1 ] && grep -q -- "$4" "$2"; then ok "$1 refused: $(cat "$2")";
  else bad "$1: exit $3, stderr: $(cat "$2")"; fi
}

# The default spec: every value equals the default its comment states, both read by tomllib.
"$SDGFRAC" spec >"$WORK/defaults.toml" || bad "sdgfrac spec failed"
"$PY" - "$WORK/defaults.toml" <<'PY' && ok "sdgfrac spec: parsed by tomllib, every key equal to the default in its comment" || bad "sdgfrac spec output"
import sys, tomllib
text = open(sys.argv[1]).read()
doc = tomllib.loads(text)
expected = ["geometry", "mesh", "material", "in_situ", "loading", "damage", "nucleation", "numerics", "output", "seeds", "metrics"]
assert list(doc) == expected, list(doc)
comment, n = None, 0
for line in text.splitlines():
    if line.startswith("# ") and "; default " in line:
        comment = line.rsplit("; default ", 1)[1]
    elif " = " in line and not line.startswith("#"):
        key, value = line.split(" = ", 1)
        assert comment is not None, line
        assert tomllib.loads("x = " + comment)["x"] == tomllib.loads("x = " + value)["x"], (line, comment)
        comment, n = None, n + 1
assert n > 50, n
PY
# The printed defaults start a campaign file: drop [seeds], add [campaign] and a grid.
sed '/^# For `sdgfrac simulate`/,/^mesh = /d' "$WORK/defaults.toml" >"$WORK/camp.toml"
printf '\n[campaign]\nmaster_seed = 1\nrealisations_per_point = 3\n[grid]\n"loading.ramp_time" = ["10us", "1ms"]\n' >>"$WORK/camp.toml"
if "$SDGFRAC" spec "$WORK/camp.toml" >"$WORK/camp.out" 2>"$WORK/camp.err" && [ "$(grep -c '^\[\[design_point\]\]' "$WORK/camp.out")" -eq 2 ]; then
  ok "the printed defaults without [seeds] plus [campaign] and [grid] are a valid campaign (2 design points)"
else
  bad "campaign from the printed defaults: $(cat "$WORK/camp.err")"
fi
# A campaign's design points in run order: the paper study's 24, dearest first.
"$SDGFRAC" spec "$SRC/campaigns/paper-study.toml" >"$WORK/paper.toml" || bad "sdgfrac spec paper-study.toml failed"
"$PY" - "$WORK/paper.toml" <<'PY' && ok "sdgfrac spec paper-study.toml: 24 design points, ids 0-23, relative cost descending from 1" || bad "sdgfrac spec of a campaign"
import sys, tomllib
doc = tomllib.loads(open(sys.argv[1]).read())
points = doc["design_point"]
assert sorted(p["id"] for p in points) == list(range(24)), [p["id"] for p in points]
costs = [p["relative_cost"] for p in points]
assert costs[0] == 1 and costs == sorted(costs, reverse=True), costs
# The dearest are the slowest ramps (t_r = 1 s: the longest simulated time).
assert points[0]["loading.ramp_time"] == 1.0, points[0]
assert doc["loading"]["ramp_time"] > 0 and "geometry" in doc
PY
printf '[campaign]\nmaster_seed = 1\nrealisations_per_point = 2\ntarget_half_width = 0.7\n' >"$WORK/bad.toml"
"$SDGFRAC" spec "$WORK/bad.toml" >/dev/null 2>"$WORK/e.txt"
one_line_exit2 "spec of a campaign with target_half_width = 0.7" "$WORK/e.txt" $? "campaign.target_half_width"

# Export: 4 design points (two strengths x a wall-time limit that fails two of them) x 2.
weibull_pair_campaign "$WORK/e.toml" 2 "" '"numerics.wall_time_limit" = ["1ns", "1000s"]'
"$SDGFRAC" campaign "$WORK/e.toml" --store "$WORK/e" --workers 2 --quiet >"$WORK/e.out" 2>&1 || { bad "export campaign failed"; cat "$WORK/e.out"; }
"$SDGFRAC" export "$WORK/e" --format csv >"$WORK/e.csv" || bad "export failed"
"$SDGFRAC" export "$WORK/e" --out "$WORK/e2.csv" 2>/dev/null || bad "export --out failed"
cmp -s "$WORK/e.csv" "$WORK/e2.csv" && ok "export --out FILE writes what standard output gets" || bad "export --out differs from stdout"
"$PY" - "$WORK/e.csv" "$WORK/e/campaign.sqlite" <<'PY' && ok "export: one row per realisation, every metric, perforation and factor cell equal to the store's (17 digits), failures with empty metrics and their reason" || bad "export contents"
import csv, sqlite3, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
db = sqlite3.connect(sys.argv[2])
ids = [r[0] for r in db.execute("SELECT id FROM realisations ORDER BY design_point_id, realisation_index")]
assert [int(r["realisation_id"]) for r in rows] == ids, "one row per realisation, in design point order"
def cell(x):
    return "" if x is None else repr(float(x))
def same(text, value):
    return (text == "" and value is None) or (text != "" and value is not None and float(text) == float(value))
checked = 0
for r in rows:
    rid = int(r["realisation_id"])
    status, reason, dp = db.execute("SELECT status, COALESCE(failure_reason, ''), design_point_id FROM realisations WHERE id = ?", (rid,)).fetchone()
    assert r["status"] == status and r["failure_reason"] == reason and int(r["design_point_id"]) == dp
    for name, value, text in db.execute("SELECT name, value, text FROM design_point_factors WHERE design_point_id = ?", (dp,)):
        assert same(r[name], value), (rid, name, r[name], value)
        checked += 1
    metrics = dict(db.execute("SELECT name, value FROM metrics WHERE realisation_id = ?", (rid,)))
    if status == "failed":
        assert not metrics and reason, rid
        assert all(r[m] == "" for m in ("fracture_length", "input_work")), rid
    for name, value in metrics.items():
        assert same(r[name], value), (rid, name, r[name], value)
        checked += 1
    for k, active, length, reach, at in db.execute("SELECT perforation, active, fracture_length, radial_reach, activation_time FROM perforations WHERE realisation_id = ?", (rid,)):
        p = f"perforation_{k}_"
        assert r[p + "active"] == str(active) and same(r[p + "fracture_length"], length) and same(r[p + "radial_reach"], reach) and same(r[p + "activation_time"], at), (rid, k)
        checked += 4
assert sum(r["status"] == "failed" for r in rows) == 4 and sum(r["status"] == "done" for r in rows) == 4
assert len({r["fracture_length"] for r in rows if r["status"] == "done"}) > 1, "the metric varies (a meaningful check)"
print(f"{checked} cells checked", file=sys.stderr)
PY
"$SDGFRAC" export "$WORK/e" --format json >/dev/null 2>"$WORK/x.txt"
one_line_exit2 "export --format json" "$WORK/x.txt" $? "format"
mkdir -p "$WORK/empty"
"$SDGFRAC" export "$WORK/empty" >/dev/null 2>"$WORK/x.txt"
one_line_exit2 "export of a directory without a store" "$WORK/x.txt" $? "no campaign store"
exit $fail
