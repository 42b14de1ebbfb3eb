#!/usr/bin/env bash
# Job arrays: `campaign --shard i/n` runs disjoint subsets into their own
# stores and `merge` combines them into a store whose tables are identical
# bit for bit to one straight run (one shard killed with SIGKILL and resumed
# first); merge refuses other specs, a non-empty OUT and conflicting results,
# and keeps a duplicate once.
# Usage: campaign_shards.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
R=2
N=3
small_campaign "$WORK/c.toml" $R
total=$((3 * R))
ok() { echo "ok   $*"; }
bad() { echo "FAIL: $*"; fail=1; }
one_line_exit2() {  # one_line_exit2 <what> <stderr file> <rc> <expected text>
  if [ "$3" -eq 2 ] && [ "$(wc -l <"$2")" -eq 1 ] && grep -q -- "$4" "$2"; then ok "$1 refused: $(cat "$2")";
  else bad "$1: exit $3, stderr: $(cat "$2")"; fi
}

"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/straight" --workers 1 --quiet >"$WORK/straight.out" 2>&1 \
  || { echo "FAIL: straight run failed"; cat "$WORK/straight.out"; exit 1; }

for i in 1 2; do
  "$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/s$i" --shard $i/$N --workers 1 --quiet >"$WORK/s$i.out" 2>&1 \
    || { bad "shard $i failed"; cat "$WORK/s$i.out"; }
done
# Shard 3 is killed once one of its realisations is done, then resumed.
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/s3" --shard 3/$N --workers 1 --quiet >"$WORK/s3.out" 2>&1 &
pid=$!
for _ in $(seq 1 6000); do
  if [ -f "$WORK/s3/campaign.sqlite" ]; then
    n=$(count_where "$WORK/s3" done 2>/dev/null || echo 0)
    [ "${n:-0}" -ge 1 ] && break
  fi
  kill -0 $pid 2>/dev/null || break
  sleep 0.02
done
kill -KILL $pid 2>/dev/null
wait $pid 2>/dev/null
at_kill=$(count_where "$WORK/s3" done)
mine=$(grep -o "shard 3/3: [0-9]*" "$WORK/s3.out" | awk '{print $3}')
echo "shard 3 at SIGKILL: $at_kill done of its ${mine:-?}"
[ "$at_kill" -lt "${mine:-0}" ] || bad "shard 3 finished before the kill (test not meaningful)"
# Resuming it as another shard, or as the whole campaign, is refused.
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/s3" --shard 2/$N --quiet >/dev/null 2>"$WORK/e.txt"
one_line_exit2 "resuming shard 3 as 2/3" "$WORK/e.txt" $? "runs shard 3/3"
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/s3" --quiet >/dev/null 2>"$WORK/e.txt"
one_line_exit2 "resuming shard 3 without --shard" "$WORK/e.txt" $? "runs shard 3/3"
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/s3" --shard 3/$N --workers 1 --quiet >"$WORK/s3b.out" 2>&1 \
  || { bad "resuming shard 3 failed"; cat "$WORK/s3b.out"; }
grep -q resuming "$WORK/s3b.out" || bad "shard 3 did not resume"

# The shards are disjoint and together the whole campaign.
sum=0
for i in 1 2 3; do
  d=$(count_where "$WORK/s$i" done)
  q=$(count_where "$WORK/s$i" queued)
  [ $((d + q)) -eq $total ] || bad "shard $i store holds $((d + q)) realisations, expected $total"
  sum=$((sum + d))
  sqlite3 "$WORK/s$i/campaign.sqlite" "SELECT id FROM realisations WHERE status = 'done'" >>"$WORK/ids.txt"
done
dups=$(sort "$WORK/ids.txt" | uniq -d | wc -l)
[ "$sum" -eq $total ] && [ "$dups" -eq 0 ] && ok "3 shards ran $sum realisations, disjoint" \
  || bad "shards ran $sum realisations ($dups in two shards), expected $total disjoint"

"$SDGFRAC" merge "$WORK/merged" "$WORK/s1" "$WORK/s2" "$WORK/s3" >"$WORK/merge.out" 2>&1 \
  || { bad "merge failed: $(cat "$WORK/merge.out")"; }
dump_store "$WORK/straight" >"$WORK/straight.txt"
dump_store "$WORK/merged" >"$WORK/merged.txt"
if diff -q "$WORK/straight.txt" "$WORK/merged.txt" >/dev/null; then
  ok "merged store identical to the straight run ($(wc -l <"$WORK/straight.txt") rows compared): $(cat "$WORK/merge.out")"
else
  bad "merged store differs from the straight run"; diff "$WORK/straight.txt" "$WORK/merged.txt" | head -10
fi
nb=$(ls "$WORK/merged/bulk/"*.h5 2>/dev/null | wc -l)
nx=$(ls "$WORK/merged/bulk/"*.xdmf 2>/dev/null | wc -l)
[ "$nb" -eq $total ] && [ "$nx" -eq $total ] && ok "merged store has $nb bulk files and $nx XDMF files" \
  || bad "merged store has $nb bulk / $nx XDMF files, expected $total"
missing=$(sqlite3 "$WORK/merged/campaign.sqlite" "SELECT bulk_file FROM realisations" | while read -r f; do [ -f "$WORK/merged/$f" ] || echo "$f"; done | wc -l)
[ "$missing" -eq 0 ] || bad "$missing bulk files named by the merged store are missing"
# The merged store is a complete campaign: resuming it runs nothing; rerun reproduces a realisation.
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/merged" --quiet >"$WORK/m2.out" 2>&1 || bad "resuming the merged store failed"
grep -q "0 to run" "$WORK/m2.out" && ok "resuming the merged store: 0 to run" || bad "merged store: $(head -1 "$WORK/m2.out")"
"$SDGFRAC" rerun "$WORK/merged" --realisation 4 >"$WORK/rerun.out" 2>&1 && grep -q MATCH "$WORK/rerun.out" \
  && ok "rerun of merged realisation 4: $(grep MATCH "$WORK/rerun.out")" || bad "rerun of the merged store: $(cat "$WORK/rerun.out")"

# A duplicate (the same shard twice) is kept once; the result is unchanged.
cp -r "$WORK/s1" "$WORK/s1copy"
"$SDGFRAC" merge "$WORK/merged2" "$WORK/s1" "$WORK/s2" "$WORK/s1copy" "$WORK/s3" >"$WORK/merge2.out" 2>&1 || bad "merge with a duplicate failed"
d1=$(count_where "$WORK/s1" done)
grep -q "$d1 duplicate" "$WORK/merge2.out" && dump_store "$WORK/merged2" | diff -q - "$WORK/straight.txt" >/dev/null \
  && ok "duplicate shard: $(cat "$WORK/merge2.out")" || bad "duplicate shard: $(cat "$WORK/merge2.out")"

# A conflict (one realisation with another result) is refused, nothing written.
cp -r "$WORK/s1" "$WORK/s1bad"
id=$(sqlite3 "$WORK/s1bad/campaign.sqlite" "SELECT MIN(id) FROM realisations WHERE status = 'done'")
sqlite3 "$WORK/s1bad/campaign.sqlite" "UPDATE metrics SET value = value * (1 + 1e-15) + 1e-300 WHERE realisation_id = $id AND name = 'input_work'"
"$SDGFRAC" merge "$WORK/merged3" "$WORK/s1" "$WORK/s1bad" >/dev/null 2>"$WORK/e.txt"
one_line_exit2 "conflicting results of realisation $id" "$WORK/e.txt" $? "conflicts"
[ -e "$WORK/merged3" ] && bad "a refused merge left $WORK/merged3"

# Another spec (master seed changed) is refused.
sed 's/master_seed = 314159/master_seed = 314160/' "$WORK/c.toml" >"$WORK/other.toml"
"$SDGFRAC" campaign "$WORK/other.toml" --store "$WORK/o1" --shard 1/50 --workers 1 --quiet >/dev/null 2>&1 || bad "the other spec's shard failed"
"$SDGFRAC" merge "$WORK/merged4" "$WORK/s1" "$WORK/o1" >/dev/null 2>"$WORK/e.txt"
one_line_exit2 "a store of another spec" "$WORK/e.txt" $? "spec_hash"
[ -e "$WORK/merged4" ] && bad "a refused merge left $WORK/merged4"
# OUT must be new; inputs must be stores; --shard must be i/n.
"$SDGFRAC" merge "$WORK/s2" "$WORK/s1" >/dev/null 2>"$WORK/e.txt"
one_line_exit2 "merge into a non-empty OUT" "$WORK/e.txt" $? "OUT"
"$SDGFRAC" merge "$WORK/merged5" "$WORK/s1" "$WORK" >/dev/null 2>"$WORK/e.txt"
one_line_exit2 "merge of a directory without a store" "$WORK/e.txt" $? "no campaign store"
for s in 0/3 4/3 3 a/b 1/0; do
  "$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/x" --shard "$s" --quiet >/dev/null 2>"$WORK/e.txt"
  one_line_exit2 "--shard $s" "$WORK/e.txt" $? "shard"
  [ -e "$WORK/x" ] && bad "--shard $s created the store"
done

# Shared runs (the deterministic model: one run per design point) stay in one
# shard with their copies; the merge equals the straight run, shared_runs included.
small_campaign "$WORK/d.toml" 3
sed -i 's/model = "weibull"/model = "deterministic"/' "$WORK/d.toml"
"$SDGFRAC" campaign "$WORK/d.toml" --store "$WORK/dstraight" --workers 1 --quiet >/dev/null 2>&1 || bad "deterministic straight run failed"
for i in 1 2; do
  "$SDGFRAC" campaign "$WORK/d.toml" --store "$WORK/d$i" --shard $i/2 --workers 1 --quiet >/dev/null 2>&1 || bad "deterministic shard $i failed"
done
"$SDGFRAC" merge "$WORK/dmerged" "$WORK/d1" "$WORK/d2" >"$WORK/dmerge.out" 2>&1 || bad "deterministic merge failed: $(cat "$WORK/dmerge.out")"
shared_dump() { dump_store "$1"; sqlite3 "$1/campaign.sqlite" "SELECT * FROM shared_runs ORDER BY 1"; }
if shared_dump "$WORK/dstraight" | diff -q - <(shared_dump "$WORK/dmerged") >/dev/null; then
  ok "deterministic shards merged identical to the straight run, shared_runs included ($(sqlite3 "$WORK/dmerged/campaign.sqlite" "SELECT COUNT(*) FROM shared_runs") copies)"
else
  bad "deterministic shards merged differ from the straight run"
fi

# Longest first: with one worker the dearer design point (the longer end time) starts first.
small_campaign "$WORK/l.toml" 2
sed -i 's/"loading.ramp_time" = \["10us", "100us", "1ms"\]/"numerics.end_time" = ["5us", "20us"]/; /^end_time = "20us"$/d' "$WORK/l.toml"
"$SDGFRAC" campaign "$WORK/l.toml" --store "$WORK/l" --workers 1 --quiet >/dev/null 2>&1 || bad "longest-first campaign failed"
order=$(sqlite3 "$WORK/l/campaign.sqlite" "SELECT group_concat(id, ' ') FROM (SELECT id FROM realisations ORDER BY started_at, id)")
[ "$order" = "3 4 1 2" ] && ok "longest first: realisations started in the order $order (end time 20 us before 5 us)" \
  || bad "start order '$order', expected '3 4 1 2'"
exit $fail
