#!/usr/bin/env bash
# No repeated identical runs: the deterministic model without mesh
# perturbation draws no random numbers, so the realisations of a design point
# are one run. It runs once; every realisation keeps its row (done, the same
# metrics and perforation rows, the first's bulk file) and the store's
# shared_runs table marks it as the same run. A run killed between the first's
# record and the copies is completed on resume, identical to a straight run.
# The Weibull model shares nothing.
# Usage: campaign_shared_runs.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
R=3
small_campaign "$WORK/c.toml" $R
sed -i 's/model = "weibull"/model = "deterministic"/' "$WORK/c.toml"
total=$((3 * R))

"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/s" --workers 2 --quiet >"$WORK/s.out" 2>"$WORK/s.err" \
  || { echo "FAIL: campaign failed"; cat "$WORK/s.out" "$WORK/s.err"; exit 1; }
grep -q "6 share the run" "$WORK/s.err" || { echo "FAIL: no shared-run count in: $(cat "$WORK/s.err")"; fail=1; }
d=$(count_where "$WORK/s" done)
[ "$d" -eq "$total" ] || { echo "FAIL: $d of $total done"; fail=1; }
pairs=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT group_concat(realisation_id || '->' || same_run_as, ' ') FROM shared_runs")
[ "$pairs" = "2->1 3->1 5->4 6->4 8->7 9->7" ] || { echo "FAIL: shared_runs: $pairs"; fail=1; }
# Same metrics (wall_time too: a copy) and perforation rows as the first of the group.
differ=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT COUNT(*) FROM shared_runs s JOIN metrics a ON a.realisation_id = s.realisation_id
  JOIN metrics b ON b.realisation_id = s.same_run_as AND b.name = a.name WHERE a.value IS NOT b.value")
missing=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT (SELECT COUNT(*) FROM metrics) - $R * (SELECT COUNT(*) FROM metrics m JOIN realisations r ON r.id = m.realisation_id WHERE r.realisation_index = 0)")
perf=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT COUNT(*) FROM shared_runs s JOIN perforations a ON a.realisation_id = s.realisation_id
  JOIN perforations b ON b.realisation_id = s.same_run_as AND b.perforation = a.perforation WHERE a.fracture_length IS NOT b.fracture_length OR a.active != b.active")
[ "$differ" -eq 0 ] && [ "$missing" -eq 0 ] && [ "$perf" -eq 0 ] || { echo "FAIL: copies differ ($differ metrics, $missing rows missing, $perf perforations)"; fail=1; }
nb=$(ls "$WORK/s/bulk/"*.h5 | wc -l)
[ "$nb" -eq 3 ] || { echo "FAIL: $nb bulk files, expected 3 (one per run)"; fail=1; }
zero=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT COUNT(*) FROM realisations r JOIN shared_runs s ON s.realisation_id = r.id WHERE r.wall_time = 0")
[ "$zero" -eq 6 ] || { echo "FAIL: $zero copies with wall_time 0, expected 6"; fail=1; }
[ $fail -eq 0 ] && echo "ok   3 runs for $total realisations, copies identical, one bulk file per run"

# Killed between the first's record and the copies: the copies are queued again.
cp -r "$WORK/s" "$WORK/k"
rm -f "$WORK/k/campaign.lock"
sqlite3 "$WORK/k/campaign.sqlite" "DELETE FROM metrics WHERE realisation_id IN (SELECT realisation_id FROM shared_runs WHERE same_run_as = 4);
  DELETE FROM perforations WHERE realisation_id IN (SELECT realisation_id FROM shared_runs WHERE same_run_as = 4);
  UPDATE realisations SET status = 'queued', host = NULL, rank = NULL, started_at = NULL, finished_at = NULL, wall_time = NULL, bulk_file = NULL
    WHERE id IN (SELECT realisation_id FROM shared_runs WHERE same_run_as = 4);
  DELETE FROM shared_runs WHERE same_run_as = 4;"
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/k" --quiet >"$WORK/k.out" 2>"$WORK/k.err" \
  || { echo "FAIL: resume failed"; cat "$WORK/k.err"; fail=1; }
grep -q "0 to run" "$WORK/k.err" || { echo "FAIL: the resume ran something: $(cat "$WORK/k.err")"; fail=1; }
dump_store "$WORK/s" >"$WORK/s.txt"
dump_store "$WORK/k" >"$WORK/k.txt"
if diff -q "$WORK/s.txt" "$WORK/k.txt" >/dev/null; then echo "ok   resumed copies identical to the straight run";
else echo "FAIL: resumed store differs:"; diff "$WORK/s.txt" "$WORK/k.txt" | head; fail=1; fi

# Weibull: every realisation has its own strength field, nothing is shared.
small_campaign "$WORK/w.toml" 2
"$SDGFRAC" campaign "$WORK/w.toml" --store "$WORK/w" --quiet >/dev/null 2>"$WORK/w.err" || { echo "FAIL: weibull campaign"; fail=1; }
if grep -q "share the run" "$WORK/w.err"; then echo "FAIL: weibull realisations shared: $(cat "$WORK/w.err")"; fail=1;
else echo "ok   weibull: no shared runs"; fi
exit $fail
