#!/usr/bin/env bash
# A realisation's metrics are identical run alone (`sdgfrac rerun`), in a
# 1- and a 2-thread pool, and under `mpirun -np 2` (rank 0 coordinating,
# rank 1 working); rerun detects a changed stored metric (exit 1).
# Usage: campaign_determinism.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
small_campaign "$WORK/d.toml" 2

"$SDGFRAC" campaign "$WORK/d.toml" --store "$WORK/one" --workers 1 --quiet >/dev/null 2>&1 || { echo "FAIL: 1 worker"; fail=1; }
"$SDGFRAC" campaign "$WORK/d.toml" --store "$WORK/two" --workers 2 --quiet >/dev/null 2>&1 || { echo "FAIL: 2 workers"; fail=1; }
dump_store "$WORK/one" >"$WORK/one.txt"
dump_store "$WORK/two" >"$WORK/two.txt"
if diff -q "$WORK/one.txt" "$WORK/two.txt" >/dev/null; then echo "ok   1-thread and 2-thread pools identical ($(wc -l <"$WORK/one.txt") rows)";
else echo "FAIL: 1 vs 2 threads differ"; diff "$WORK/one.txt" "$WORK/two.txt" | head; fail=1; fi

if command -v mpirun >/dev/null 2>&1; then
  root=""
  [ "$(id -u)" -eq 0 ] && root="--allow-run-as-root"
  if mpirun $root --oversubscribe -np 2 "$SDGFRAC" campaign "$WORK/d.toml" --store "$WORK/mpi" --quiet >"$WORK/mpi.out" 2>&1; then
    dump_store "$WORK/mpi" >"$WORK/mpi.txt"
    if diff -q "$WORK/one.txt" "$WORK/mpi.txt" >/dev/null; then echo "ok   mpirun -np 2 identical to the 1-thread run";
    else echo "FAIL: mpirun -np 2 differs"; diff "$WORK/one.txt" "$WORK/mpi.txt" | head; fail=1; fi
    on_rank1=$(sqlite3 "$WORK/mpi/campaign.sqlite" "SELECT COUNT(*) FROM realisations WHERE rank = 1")
    [ "$on_rank1" -ge 1 ] && echo "ok   $on_rank1 realisations ran on rank 1" || { echo "FAIL: nothing ran on rank 1"; fail=1; }
  else
    echo "FAIL: mpirun -np 2 campaign failed"; cat "$WORK/mpi.out"; fail=1
  fi
else
  echo "SKIP: no mpirun"
fi

# Alone: rerun recomputes from the stored spec text and seeds.
last=$(sqlite3 "$WORK/two/campaign.sqlite" "SELECT MAX(id) FROM realisations")
for id in 1 $last; do
  if "$SDGFRAC" rerun "$WORK/two" --realisation $id >"$WORK/rerun" 2>&1 && grep -q "^MATCH" "$WORK/rerun"; then
    echo "ok   rerun $id: $(grep '^MATCH' "$WORK/rerun")"
  else echo "FAIL: rerun $id"; cat "$WORK/rerun"; fail=1; fi
done
# Alone with `simulate`: the realisation whose derived strength seed is the
# largest (above 2^63 - 1 for this master seed) from its seed and ramp time.
read -r big_id big_seed ramp <<<"$(sqlite3 -separator ' ' "$WORK/two/campaign.sqlite" "SELECT id,
  json_extract(seeds_json, '$.strength'), json_extract(parameters_json, '$.\"loading.ramp_time\"') FROM realisations
  ORDER BY length(json_extract(seeds_json, '$.strength')) DESC, json_extract(seeds_json, '$.strength') DESC LIMIT 1")"
if [ "${#big_seed}" -lt 19 ] || { [ "${#big_seed}" -eq 19 ] && [[ "$big_seed" < "9223372036854775808" ]]; }; then
  echo "FAIL: no strength seed above 2^63 - 1 among the realisations ($big_seed)"; fail=1
fi
# The realisation spec: the campaign file's own tables, without [campaign], [grid] and [store].
awk '/^\[/ { keep = ($0 !~ /^\[(campaign|grid|store)\]/) } keep' "$WORK/d.toml" >"$WORK/alone.toml"
"$SDGFRAC" simulate "$WORK/alone.toml" --quiet --json --out "$WORK/alone" --set seeds.strength="$big_seed" \
  --set loading.ramp_time="$ramp" >"$WORK/alone.json" 2>"$WORK/alone.err" || { echo "FAIL: simulate with seed $big_seed: $(cat "$WORK/alone.err")"; fail=1; }
for name in tetrahedra weakest_strength dissipated_energy; do
  stored=$(sqlite3 "$WORK/two/campaign.sqlite" "SELECT printf('%.17g', value) FROM metrics WHERE realisation_id = $big_id AND name = '$name'")
  alone=$(sqlite3 :memory: "SELECT printf('%.17g', json_extract(readfile('$WORK/alone.json'), '$.$name'))" 2>/dev/null)
  if [ -n "$stored" ] && [ "$stored" = "$alone" ]; then echo "ok   simulate seed $big_seed (realisation $big_id): $name $alone as stored";
  else echo "FAIL: simulate seed $big_seed: $name $alone, stored $stored"; fail=1; fi
done
# A stored metric changed by one ulp is reported (exit 1).
cp -r "$WORK/two" "$WORK/tampered"
sqlite3 "$WORK/tampered/campaign.sqlite" "UPDATE metrics SET value = value * (1 + 2.3e-16) + 1e-300 WHERE realisation_id = 1 AND name = 'triangles'"
"$SDGFRAC" rerun "$WORK/tampered" --realisation 1 >"$WORK/rerun" 2>&1; rc=$?
if [ $rc -eq 1 ] && grep -q "metric triangles: stored" "$WORK/rerun"; then echo "ok   tampered metric detected: $(grep 'metric triangles' "$WORK/rerun")";
else echo "FAIL: tampered metric not detected (exit $rc)"; cat "$WORK/rerun"; fail=1; fi
exit $fail
