#!/usr/bin/env python3
"""What held the quiet-stretch jump back (docs/quiet-jump.md, "What holds the
jump back"): the dynamics time of jumped runs, shared out over the planner's
limits, from the /quiet_jump record of their bulk files.

    jump_limits.py BULK_FILE...     bulk files of runs with numerics.quiet_jump

Each planner front (/quiet_jump/time) carries the dynamics since the front
before it, or since the landing when a jump was armed there; that time goes
to the front's limit (/quiet_jump/limit, the codes of JumpLimit in
include/sdgfrac/engine/jump_decision.hpp). A front where a jump was armed
(/quiet_jump/landing >= 0) counts its dynamics under "jumped" and its
jump under the limit that set the landing. The window's dynamics are also
split by the settle (or the landing, or the start) that came before it.
The first front adds nothing (nothing before it is recorded). Only the stretch the planner sees is covered: from the start to
t_r or to the breakdown, whichever comes first."""
import sys

import h5py
import numpy as np

LIMITS = ["settle_growth", "settle_full_damage", "settle_landing", "settle_contact", "window", "pending_growth",
          "growth_ahead", "contact_ahead", "damage_step", "full_damage_ahead", "horizon"]


def shares(time, limit, landing):
    """Dynamics per limit [s], jumps' time per landing limit [s], number of
    jumps, and the window's dynamics by the settle (or landing) it followed [s]."""
    held = dict.fromkeys(LIMITS + ["jumped"], 0.0)
    landed = dict.fromkeys(LIMITS, 0.0)
    window_after = {}
    jumps = 0
    since = time[0] if len(time) else 0.0
    settled = "start"
    for t, l, to in zip(time, limit, landing):
        dt = t - since
        if to >= 0:
            held["jumped"] += dt
            landed[LIMITS[l]] += to - t
            jumps += 1
            since = to
            settled = "a landing"
        else:
            held[LIMITS[l]] += dt
            since = t
            if LIMITS[l].startswith("settle_"):
                settled = LIMITS[l]
            elif LIMITS[l] == "window":
                window_after[settled] = window_after.get(settled, 0.0) + dt
    return held, landed, jumps, window_after


def main(paths):
    if not paths:
        sys.exit(__doc__)
    total_held = dict.fromkeys(LIMITS + ["jumped"], 0.0)
    total_landed = dict.fromkeys(LIMITS, 0.0)
    total_jumps = 0
    total_after = {}
    for path in paths:
        with h5py.File(path, "r") as f:
            if "quiet_jump" not in f:
                print(f"{path}: no /quiet_jump record (the jump was off)")
                continue
            held, landed, jumps, after = shares(f["quiet_jump/time"][:], f["quiet_jump/limit"][:],
                                                f["quiet_jump/landing"][:])
        dynamics = sum(held.values())
        top = sorted(((v, k) for k, v in held.items() if v > 0), reverse=True)[:4]
        print(f"{path}: {dynamics * 1e3:.1f} ms of dynamics seen by the planner, {jumps} jumps over "
              f"{sum(landed.values()) * 1e3:.1f} ms; most held by " +
              ", ".join(f"{k} {v / dynamics:.0%}" for v, k in top))
        for k in total_held:
            total_held[k] += held[k]
        for k in total_landed:
            total_landed[k] += landed[k]
        total_jumps += jumps
        for k, v in after.items():
            total_after[k] = total_after.get(k, 0.0) + v
    dynamics = sum(total_held.values())
    if dynamics <= 0:
        return
    print(f"\nall {len(paths)} runs: {dynamics * 1e3:.1f} ms of dynamics, {total_jumps} jumps over "
          f"{sum(total_landed.values()) * 1e3:.1f} ms")
    print("| limit | dynamics held [ms] | share | jumps' time it ended [ms] |")
    print("|---|---|---|---|")
    for k in LIMITS + ["jumped"]:
        if total_held[k] > 0 or total_landed.get(k, 0) > 0:
            print(f"| {k} | {total_held[k] * 1e3:.1f} | {total_held[k] / dynamics:.1%} | "
                  f"{total_landed.get(k, 0) * 1e3:.1f} |")
    print("\nthe window's dynamics by what it followed: " +
          ", ".join(f"{k} {v * 1e3:.1f} ms" for k, v in sorted(total_after.items(), key=lambda kv: -kv[1])))


if __name__ == "__main__":
    main(sys.argv[1:])
