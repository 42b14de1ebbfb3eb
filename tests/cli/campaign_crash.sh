#!/usr/bin/env bash
# A realisation that traps or outlives its wall-time limit fails as that
# realisation, with its reason; the rest of the campaign is unaffected.
# Usage: campaign_crash.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
. "$2/tests/cli/campaign_common.sh"
campaign_scratch

# 1. Realisation 2 raises SIGFPE (fault injection): the process dies with that
#    signal, the next run marks realisation 2 failed and runs the others.
small_campaign "$WORK/crash.toml" 1
SDGFRAC_TRAP_REALISATION=2 "$SDGFRAC" campaign "$WORK/crash.toml" --store "$WORK/s" --workers 1 --quiet >/dev/null 2>"$WORK/err"
rc=$?
if [ $rc -ne 136 ]; then echo "FAIL trap: exit $rc, expected 136 (SIGFPE): $(cat "$WORK/err")"; fail=1; fi
grep -q '^2 SIGFPE' "$WORK/s/crashed-realisations" 2>/dev/null || { echo "FAIL trap: no crash record of realisation 2"; fail=1; }
"$SDGFRAC" campaign "$WORK/crash.toml" --store "$WORK/s" --workers 1 --quiet >/dev/null 2>"$WORK/err"
rc=$?
reason=$(sqlite3 "$WORK/s/campaign.sqlite" "SELECT status || ': ' || failure_reason FROM realisations WHERE id = 2")
case "$rc/$reason" in
  0/"failed: the process died with SIGFPE"*) echo "ok   trap: realisation 2 $reason" ;;
  *) echo "FAIL trap: resume exit $rc, realisation 2: $reason; $(cat "$WORK/err")"; fail=1 ;;
esac
[ "$(count_where "$WORK/s" done)" = 2 ] || { echo "FAIL trap: the other realisations are not done"; fail=1; }
[ ! -e "$WORK/s/crashed-realisations" ] || { echo "FAIL trap: crash record left behind"; fail=1; }

# 2. The wall-time limit covers meshing: a mesh of ~150k triangles (about a
#    second to build) with a 1 ms limit fails while meshing.
cat >"$WORK/slow_mesh.toml" <<'TOML'
[campaign]
master_seed = 1
realisations_per_point = 1
wall_time_limit = "1ms"
[mesh]
h_min = "0.004m"
h_max = "0.02m"
[numerics]
end_time = "20us"
TOML
"$SDGFRAC" campaign "$WORK/slow_mesh.toml" --store "$WORK/m" --workers 1 --quiet >/dev/null 2>"$WORK/err"
rc=$?
reason=$(sqlite3 "$WORK/m/campaign.sqlite" "SELECT status || ': ' || failure_reason FROM realisations WHERE id = 1")
case "$rc/$reason" in
  0/"failed: wall-time limit"*meshing*) echo "ok   wall time while meshing: $reason" ;;
  *) echo "FAIL wall time while meshing: exit $rc, $reason; $(cat "$WORK/err")"; fail=1 ;;
esac
exit $fail
