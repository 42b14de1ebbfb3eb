#!/usr/bin/env bash
# The quiet-stretch jump's record (docs/quiet-jump.md, "What holds the jump
# back"): `simulate --out` with numerics.quiet_jump = "on" writes
# /quiet_jump (time, limit, landing) into the bulk file;
# analysis/python/jump_limits.py shares the dynamics out over the limits.
# The jumps in the record are the run's own (metrics quiet_jumps and
# jumped_time), and the shares add up to the dynamics between the record's
# first and last fronts less the jumped time. A run without the jump has no
# record. The run is the crack-free ramp of QuietJump.* (tests/engine/test_quiet_jump.cpp).
# Usage: quiet_jump_limits.sh <sdgfrac> <source-dir>   (SDGFRAC_PYTHON: python with h5py)
set -u
SDGFRAC=$1 SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
need_h5py
fail() { echo "FAIL: $*"; exit 1; }

ramp=(--set mesh.h_min=0.05m --set mesh.h_max=0.3m --set nucleation.model=deterministic
  --set nucleation.deterministic_strength=1GPa --set loading.ramp_time=20ms --set numerics.end_time=9ms
  --set numerics.quasi_static_start=on --set numerics.quasi_static_gamma=0.0125 --set damage.friction=0)
for jump in on off; do
  "$SDGFRAC" simulate --quiet --json "${ramp[@]}" --set numerics.quiet_jump=$jump --out "$WORK/$jump" \
    > "$WORK/$jump.json" 2> "$WORK/$jump.err" || fail "simulate quiet_jump=$jump: $(cat "$WORK/$jump.err")"
done
"$PY" "$SRC/analysis/python/jump_limits.py" "$WORK/on/bulk/realisation_0.h5" > "$WORK/limits.txt" ||
  fail "jump_limits.py: $(cat "$WORK/limits.txt")"
cat "$WORK/limits.txt"
"$PY" - "$SRC" "$WORK" <<'PY' || exit 1
import json, sys
import h5py
sys.path.insert(0, sys.argv[1] + "/analysis/python")
import jump_limits
work = sys.argv[2]
m = json.load(open(work + "/on.json"))
with h5py.File(work + "/on/bulk/realisation_0.h5", "r") as f:
    t, l, to = f["quiet_jump/time"][:], f["quiet_jump/limit"][:], f["quiet_jump/landing"][:]
held, landed, jumps, after = jump_limits.shares(t, l, to)
assert m["quiet_jumps"] >= 1, m["quiet_jumps"]
assert jumps == m["quiet_jumps"], (jumps, m["quiet_jumps"])
assert abs(sum(landed.values()) - m["jumped_time"]) < 1e-12, (sum(landed.values()), m["jumped_time"])
assert abs(sum(held.values()) - (t[-1] - t[0] - m["jumped_time"])) < 1e-12
assert abs(sum(after.values()) - held["window"]) < 1e-12, (after, held["window"])
assert all(t[i] < t[i + 1] for i in range(len(t) - 1))
assert set(l) <= set(range(len(jump_limits.LIMITS))), set(l)
print("ok: the record's", jumps, "jumps are the run's")
PY
"$PY" -c "import h5py, sys; sys.exit('quiet_jump' in h5py.File(sys.argv[1], 'r'))" "$WORK/off/bulk/realisation_0.h5" ||
  fail "a run without the jump has a /quiet_jump record"
echo "ok: no record without the jump"
