#!/usr/bin/env bash
# Resume: a campaign killed with SIGKILL midway and resumed ends with the
# same store content (metrics, seeds, counts) as one run straight through,
# with no duplicates and nothing lost.
# Usage: campaign_resume.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
R=3
small_campaign "$WORK/c.toml" $R
total=$((3 * R))

"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/straight" --workers 1 --quiet >"$WORK/straight.out" 2>&1 \
  || { echo "FAIL: straight run failed"; cat "$WORK/straight.out"; exit 1; }

"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/killed" --workers 2 --quiet >"$WORK/killed.out" 2>&1 &
pid=$!
# Kill once a few realisations are done (the store is polled read-only).
for _ in $(seq 1 6000); do
  if [ -f "$WORK/killed/campaign.sqlite" ]; then
    n=$(count_where "$WORK/killed" done 2>/dev/null || echo 0)
    [ "${n:-0}" -ge 2 ] && break
  fi
  kill -0 $pid 2>/dev/null || break
  sleep 0.02
done
# A second campaign on the same store while the first runs is refused (exit 2).
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/killed" --quiet >/dev/null 2>"$WORK/second.err"
rc=$?
if [ $rc -eq 2 ] && grep -q "another" "$WORK/second.err"; then echo "ok   concurrent campaign on the store refused: $(cat "$WORK/second.err")";
else echo "FAIL: concurrent campaign on the store: exit $rc: $(cat "$WORK/second.err")"; fail=1; fi
kill -KILL $pid 2>/dev/null
wait $pid 2>/dev/null
done_at_kill=$(count_where "$WORK/killed" done)
running_at_kill=$(count_where "$WORK/killed" running)
echo "at SIGKILL: $done_at_kill done, $running_at_kill running of $total"
if [ "$done_at_kill" -ge "$total" ]; then echo "FAIL: the campaign finished before the kill (test too fast to be meaningful)"; fail=1; fi
# The killed store is consistent: every done realisation has its metrics, nothing else has any.
bad=$(sqlite3 "$WORK/killed/campaign.sqlite" "SELECT COUNT(*) FROM metrics m JOIN realisations r ON r.id = m.realisation_id WHERE r.status != 'done'")
[ "$bad" -eq 0 ] || { echo "FAIL: $bad metric rows of unfinished realisations"; fail=1; }

"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/killed" --workers 2 --quiet >"$WORK/resumed.out" 2>&1 \
  || { echo "FAIL: resume failed"; cat "$WORK/resumed.out"; fail=1; }
grep -q "resuming" "$WORK/resumed.out" || { echo "FAIL: resume did not say so"; fail=1; }

dump_store "$WORK/straight" >"$WORK/straight.txt"
dump_store "$WORK/killed" >"$WORK/killed.txt"
if ! diff -q "$WORK/straight.txt" "$WORK/killed.txt" >/dev/null; then
  echo "FAIL: killed + resumed store differs from the straight run:"; diff "$WORK/straight.txt" "$WORK/killed.txt" | head -20; fail=1
else
  echo "ok   killed + resumed store identical to the straight run ($(wc -l <"$WORK/straight.txt") rows compared)"
fi
for s in straight killed; do
  d=$(count_where "$WORK/$s" done)
  [ "$d" -eq "$total" ] || { echo "FAIL $s: $d of $total done"; fail=1; }
  dup=$(sqlite3 "$WORK/$s/campaign.sqlite" "SELECT COUNT(*) - COUNT(DISTINCT realisation_id || '/' || name) FROM metrics")
  [ "$dup" -eq 0 ] || { echo "FAIL $s: $dup duplicate metric rows"; fail=1; }
  nm=$(sqlite3 "$WORK/$s/campaign.sqlite" "SELECT COUNT(DISTINCT realisation_id) FROM metrics")
  [ "$nm" -eq "$total" ] || { echo "FAIL $s: metrics for $nm of $total realisations"; fail=1; }
  nb=$(ls "$WORK/$s/bulk/"*.h5 | wc -l)
  [ "$nb" -eq "$total" ] || { echo "FAIL $s: $nb bulk files for $total realisations"; fail=1; }
  ls "$WORK/$s/bulk/" | grep -q partial && { echo "FAIL $s: partial bulk files left"; fail=1; }
done
sessions=$(sqlite3 "$WORK/killed/campaign.sqlite" "SELECT COUNT(*) FROM sessions")
[ "$sessions" -eq 2 ] || { echo "FAIL: $sessions sessions recorded, expected 2"; fail=1; }
# Resuming a complete campaign runs nothing and changes nothing.
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/killed" --quiet >/dev/null 2>&1
dump_store "$WORK/killed" | diff -q - "$WORK/killed.txt" >/dev/null || { echo "FAIL: a complete campaign changed on resume"; fail=1; }
[ $fail -eq 0 ] && echo "ok   counts: $total done in both, no duplicates, all bulk files present"
exit $fail
