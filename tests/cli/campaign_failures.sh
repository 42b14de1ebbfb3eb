#!/usr/bin/env bash
# Failure recording: a realisation past its wall-time limit is marked failed
# with the reason; the campaign goes on (exit status 0) and the end summary
# and `sdgfrac status` list the failures.
# Usage: campaign_failures.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
small_campaign "$WORK/f.toml" 2
# A second grid factor: a 1 ns limit (every such run fails) and a generous one.
sed -i 's/^"loading.ramp_time" = .*/"loading.ramp_time" = ["10us"]\n"numerics.wall_time_limit" = ["1ns", "1000s"]/' "$WORK/f.toml"
"$SDGFRAC" campaign "$WORK/f.toml" --store "$WORK/s" --workers 2 >"$WORK/out" 2>"$WORK/err"
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: exit status $rc (expected 0: failures are recorded, not fatal)"; cat "$WORK/err"; fail=1; }
failed=$(count_where "$WORK/s" failed)
done_=$(count_where "$WORK/s" done)
[ "$failed" -eq 2 ] && [ "$done_" -eq 2 ] || { echo "FAIL: $failed failed and $done_ done, expected 2 and 2"; fail=1; }
wrong=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT COUNT(*) FROM realisations r JOIN design_point_factors f ON f.design_point_id = r.design_point_id AND f.name = 'numerics.wall_time_limit' WHERE (f.text = '1ns') != (r.status = 'failed')")
[ "$wrong" -eq 0 ] || { echo "FAIL: $wrong realisations failed or passed against their limit"; fail=1; }
reason=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT failure_reason FROM realisations WHERE status = 'failed' LIMIT 1")
case "$reason" in *"wall-time limit"*) echo "ok   failure reason: $reason" ;; *) echo "FAIL: reason '$reason'"; fail=1 ;; esac
m=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT COUNT(*) FROM metrics m JOIN realisations r ON r.id = m.realisation_id WHERE r.status = 'failed'")
[ "$m" -eq 0 ] || { echo "FAIL: failed realisations have metric rows"; fail=1; }
grep -q "^failures:" "$WORK/out" && grep -q "wall-time limit" "$WORK/out" || { echo "FAIL: summary does not list failures"; cat "$WORK/out"; fail=1; }
"$SDGFRAC" status "$WORK/s" >"$WORK/status" 2>&1 || { echo "FAIL: status exit $?"; fail=1; }
grep -q "2 failed" "$WORK/status" && grep -q "wall-time limit" "$WORK/status" || { echo "FAIL: status output"; cat "$WORK/status"; fail=1; }
# Rerunning a failed realisation fails again the same way (exit 0).
fid=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT id FROM realisations WHERE status = 'failed' LIMIT 1")
"$SDGFRAC" rerun "$WORK/s" --realisation "$fid" >"$WORK/rerun" 2>&1; rc=$?
# (the reason text includes the measured time, so only the status is compared)
grep -q "rerun:  failed: wall-time limit" "$WORK/rerun" || { echo "FAIL: rerun of failed realisation"; cat "$WORK/rerun"; fail=1; }
# --retry-failed queues them again (and with the same limits they fail again).
"$SDGFRAC" campaign "$WORK/f.toml" --store "$WORK/s" --retry-failed --quiet >"$WORK/out2" 2>&1
grep -q "(2 interrupted or failed, redone)" "$WORK/out2" || { echo "FAIL: --retry-failed"; cat "$WORK/out2"; fail=1; }
[ $fail -eq 0 ] && echo "ok   2 of 4 failed past a 1 ns limit, campaign exit 0, summary and status list them"
exit $fail
