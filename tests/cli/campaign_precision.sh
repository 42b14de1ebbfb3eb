#!/usr/bin/env bash
# Stopping at a target precision: the count each design point stops at equals
# an independent evaluation of the rule (Clopper-Pearson and Student-t by
# bisection in Python) on the rows of an unstopped run; it is the same with 1
# thread, 2 threads killed with SIGKILL and resumed, under mpirun, and in two
# merged shards; the stopped rows
# are the unstopped run's; running without the target extends the store to
# exactly the unstopped run.
# Usage: campaign_precision.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
PY=$(plotting_python)
ok() { echo "ok   $*"; }
bad() { echo "FAIL: $*"; fail=1; }
R=16
write_campaign() {  # write_campaign <file> [extra [campaign] lines]
  weibull_pair_campaign "$1" "$R" "name = \"precision\"
${2:-}"
}
TARGET='target_half_width = 0.45
target_length_half_width = "0.04m"
min_realisations = 4
check_every = 4'
write_campaign "$WORK/full.toml"
write_campaign "$WORK/stop.toml" "$TARGET"

"$SDGFRAC" campaign "$WORK/full.toml" --store "$WORK/full" --workers 2 --quiet >"$WORK/full.out" 2>&1 \
  || { echo "FAIL: unstopped run failed"; cat "$WORK/full.out"; exit 1; }
# The rule evaluated independently on the unstopped rows: looks 4, 8, 12, 16
# (J = 4, level 1 - 0.05/4), every perforation's CP half-width <= 0.45 and
# the Student half-width of the mean fracture_length <= 0.04 m.
expected=$("$PY" - "$WORK/full/campaign.sqlite" <<'PY'
import math, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
R, looks = 16, [4, 8, 12, 16]
level = 1 - 0.05 / len(looks)
alpha = 1 - level
def bisect(f, lo, hi):
    for _ in range(200):
        mid = (lo + hi) / 2
        if f(mid): hi = mid
        else: lo = mid
    return (lo + hi) / 2
def binom_cdf(k, n, p):
    return sum(math.comb(n, i) * p**i * (1 - p)**(n - i) for i in range(k + 1))
def clopper_pearson(k, n):
    lo = 0.0 if k == 0 else bisect(lambda p: 1 - binom_cdf(k - 1, n, p) >= alpha / 2, 0.0, 1.0)
    hi = 1.0 if k == n else bisect(lambda p: binom_cdf(k, n, p) <= alpha / 2, 0.0, 1.0)
    return lo, hi
def t_cdf(x, nu, steps=20000):
    c = math.gamma((nu + 1) / 2) / (math.sqrt(nu * math.pi) * math.gamma(nu / 2))
    f = lambda t: c * (1 + t * t / nu) ** (-(nu + 1) / 2)
    h = x / steps
    s = f(0) + f(x) + sum((4 if i % 2 else 2) * f(i * h) for i in range(1, steps))
    return 0.5 + s * h / 3
def t_quantile(q, nu):
    return bisect(lambda x: t_cdf(x, nu) >= q, 0.0, 100.0)
out = []
for dp in (0, 1):
    rows = db.execute("SELECT id, status FROM realisations WHERE design_point_id = ? ORDER BY realisation_index", (dp,)).fetchall()
    stop = 0
    for n in looks:
        done = [rid for rid, status in rows[:n] if status == "done"]
        ok = len(done) > 0
        for k in (0, 1):
            active = sum(db.execute("SELECT active FROM perforations WHERE realisation_id = ? AND perforation = ?", (rid, k)).fetchone()[0] for rid in done)
            lo, hi = clopper_pearson(active, len(done))
            ok = ok and (hi - lo) / 2 <= 0.45
        lengths = [db.execute("SELECT value FROM metrics WHERE realisation_id = ? AND name = 'fracture_length'", (rid,)).fetchone()[0] for rid in done]
        m = sum(lengths) / len(lengths)
        s = math.sqrt(sum((x - m) ** 2 for x in lengths) / (len(lengths) - 1))
        ok = ok and t_quantile(1 - alpha / 2, len(lengths) - 1) * s / math.sqrt(len(lengths)) <= 0.04
        if ok:
            stop = n
            break
    out.append(f"{dp}|{stop}" if stop else "")
print(" ".join(x for x in out if x))
PY
)
echo "independent evaluation on the unstopped rows: stops (design point|count): ${expected:-none}"
[ -n "$expected" ] || bad "no design point stops: the test is not meaningful"
stops() { sqlite3 "$1/campaign.sqlite" "SELECT design_point_id || '|' || realisations FROM stopped_points ORDER BY 1" | tr '\n' ' ' | sed 's/ $//'; }
# Rows that must agree: those below each design point's stop (all realisations where it did not stop).
dump_below() {  # dump_below <store> <stops>
  local where="1"
  for s in $2; do where="$where AND NOT (design_point_id = ${s%|*} AND realisation_index >= ${s#*|})"; done
  sqlite3 "$1/campaign.sqlite" "SELECT id, status, seeds_json FROM realisations WHERE $where ORDER BY id;
    SELECT realisation_id, name, printf('%!.17g', value) FROM metrics WHERE name != 'wall_time' AND realisation_id IN (SELECT id FROM realisations WHERE $where) ORDER BY 1, 2;
    SELECT * FROM perforations WHERE realisation_id IN (SELECT id FROM realisations WHERE $where) ORDER BY 1, 2;"
}

"$SDGFRAC" campaign "$WORK/stop.toml" --store "$WORK/one" --workers 1 --quiet >"$WORK/one.out" 2>&1 || { bad "stopped run failed"; cat "$WORK/one.out"; }
[ "$(stops "$WORK/one")" = "$expected" ] && ok "1 thread stops at $(stops "$WORK/one") (= the independent evaluation)" \
  || bad "1 thread stops at '$(stops "$WORK/one")', expected '$expected'"
n_done=$(count_where "$WORK/one" done)
want=$(dump_below "$WORK/full" "$expected" | sed -n '/^[0-9]*|done|/p' | wc -l)
[ "$n_done" -eq "$want" ] && ok "$n_done realisations ran (those below the stops), of $((2 * R))" || bad "$n_done realisations done, expected $want"
dump_below "$WORK/one" "$expected" >"$WORK/one.txt"
dump_below "$WORK/full" "$expected" | diff -q - "$WORK/one.txt" >/dev/null && ok "the stopped run's rows are the unstopped run's" \
  || bad "the stopped run's rows differ from the unstopped run's"
grep -q "stopped at" "$WORK/one.out" || bad "the summary does not show the stops"

# Killed with SIGKILL mid-way and resumed: the same stops.
"$SDGFRAC" campaign "$WORK/stop.toml" --store "$WORK/killed" --workers 2 --quiet >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 6000); do
  if [ -f "$WORK/killed/campaign.sqlite" ]; then
    n=$(count_where "$WORK/killed" done 2>/dev/null || echo 0)
    [ "${n:-0}" -ge 3 ] && break
  fi
  kill -0 $pid 2>/dev/null || break
  sleep 0.02
done
kill -KILL $pid 2>/dev/null
wait $pid 2>/dev/null
at_kill=$(count_where "$WORK/killed" done)
[ "$at_kill" -lt "$n_done" ] || bad "the stopped campaign finished before the kill (test not meaningful)"
"$SDGFRAC" campaign "$WORK/stop.toml" --store "$WORK/killed" --workers 2 --quiet >"$WORK/killed.out" 2>&1 || bad "resume failed"
[ "$(stops "$WORK/killed")" = "$expected" ] && dump_below "$WORK/killed" "$expected" | diff -q - "$WORK/one.txt" >/dev/null \
  && [ "$(count_where "$WORK/killed" done)" -eq "$n_done" ] \
  && ok "killed with $at_kill done and resumed: the same stops ($(stops "$WORK/killed")) and rows" \
  || bad "killed + resumed stops at '$(stops "$WORK/killed")', $(count_where "$WORK/killed" done) done"

if command -v mpirun >/dev/null 2>&1; then
  root=""
  [ "$(id -u)" -eq 0 ] && root="--allow-run-as-root"
  if mpirun $root --oversubscribe -np 3 "$SDGFRAC" campaign "$WORK/stop.toml" --store "$WORK/mpi" --workers 0 --quiet >"$WORK/mpi.out" 2>&1; then
    [ "$(stops "$WORK/mpi")" = "$expected" ] && dump_below "$WORK/mpi" "$expected" | diff -q - "$WORK/one.txt" >/dev/null \
      && [ "$(count_where "$WORK/mpi" done)" -eq "$n_done" ] \
      && ok "mpirun -np 3 (rank 0 coordinating only): the same stops and rows" || bad "mpirun stops at '$(stops "$WORK/mpi")'"
  else
    bad "mpirun stopped campaign failed: $(cat "$WORK/mpi.out")"
  fi
else
  echo "SKIP: no mpirun"
fi

# Two shards (whole design points each) merged: the same stops and rows.
for i in 1 2; do
  "$SDGFRAC" campaign "$WORK/stop.toml" --store "$WORK/sh$i" --shard $i/2 --workers 1 --quiet >/dev/null 2>&1 || bad "stopped shard $i failed"
done
"$SDGFRAC" merge "$WORK/shm" "$WORK/sh1" "$WORK/sh2" >/dev/null 2>&1 || bad "merging the stopped shards failed"
[ "$(stops "$WORK/shm")" = "$expected" ] && dump_below "$WORK/shm" "$expected" | diff -q - "$WORK/one.txt" >/dev/null   && [ "$(count_where "$WORK/shm" done)" -eq "$n_done" ] && ok "2 shards merged: the same stops and rows"   || bad "2 shards merged stop at '$(stops "$WORK/shm")', $(count_where "$WORK/shm" done) done"
"$SDGFRAC" status "$WORK/shm" >"$WORK/status.txt" 2>&1
grep -q "precision target met at 2 design point(s): $((2 * R - n_done)) queued realisations not needed" "$WORK/status.txt"   && grep -q "^complete" "$WORK/status.txt" && ok "status: $(grep 'precision target' "$WORK/status.txt"), complete"   || bad "status of a stopped store: $(head -8 "$WORK/status.txt")"

"$SDGFRAC" report "$WORK/shm" --no-figures >"$WORK/report.txt" 2>&1 || bad "report of a stopped store failed"
grep -q "$((2 * R - n_done)) realisation(s) not run: the precision target stopped 2 design point(s)" "$WORK/report.txt" \
  && ! grep -q "queued or running" "$WORK/report.txt" && ok "report: the stopped realisations noted as not run (not as pending)" \
  || bad "report of a stopped store: $(grep -E 'not run|queued' "$WORK/report.txt")"

# Extended without the target (the same spec hash): exactly the unstopped run.
"$SDGFRAC" campaign "$WORK/full.toml" --store "$WORK/one" --workers 2 --quiet >"$WORK/ext.out" 2>&1 || bad "extension failed: $(head -3 "$WORK/ext.out")"
dump_store "$WORK/full" | diff -q - <(dump_store "$WORK/one") >/dev/null && [ -z "$(stops "$WORK/one")" ] \
  && ok "extended without the target: identical to the unstopped run ($(dump_store "$WORK/full" | wc -l) rows), no stops left" \
  || bad "the extended store differs from the unstopped run"

# Bad keys: one line, exit 2.
for line in 'target_half_width = 0.5' 'target_length_half_width = "-1m"' 'min_realisations = 1
target_half_width = 0.1' 'check_every = 0
target_half_width = 0.1' 'min_realisations = 4' 'check_every = 40
target_half_width = 0.1'; do
  write_campaign "$WORK/bad.toml" "$line"
  "$SDGFRAC" campaign "$WORK/bad.toml" --store "$WORK/bad" --quiet >/dev/null 2>"$WORK/e.txt"
  rc=$?
  if [ $rc -eq 2 ] && [ "$(wc -l <"$WORK/e.txt")" -eq 1 ] && grep -q "bad.toml:[0-9]*: campaign\." "$WORK/e.txt" && [ ! -e "$WORK/bad" ]; then
    ok "refused: $(cat "$WORK/e.txt")"
  else
    bad "'$line': exit $rc: $(cat "$WORK/e.txt")"
  fi
done
exit $fail
