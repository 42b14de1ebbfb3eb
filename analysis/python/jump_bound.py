#!/usr/bin/env python3
"""Upper bound on what skipping the quiet stretches between growth events
could save (docs/performance.md, "What an ideal jump over the quiet
stretches could save"), from the growth times of finished runs.

    jump_bound.py STORE [transit settle lead]
        defaults 0.72 ms (a transit of the default domain), 1 and 0.5 transits
    jump_bound.py --run BULK_FILE METRICS_JSON [transit settle lead]
        one run of `sdgfrac simulate --json --out`: its bulk file and its metrics

For each realisation of STORE (its start_time t_0 and simulated_time t_stop
in campaign.sqlite, its growth times in bulk/realisation_<id>.h5) an ideal
scheme runs the dynamics only on the union of [t_e - lead, t_e + settle]
over the growth events t_e, clipped to [t_0, t_stop]: it would jump from
t_0 straight to lead before the first event, and from settle after each
event to lead before the next, with no cost for the jump itself and a
perfect prediction of the next event. The cost of a run is proportional
to its simulated dynamics (5.2-5.3 M tetrahedra per ms on the default mesh
with or without cracks, docs/performance.md), so the ratio of the two
durations is the largest speed-up such a scheme could give."""
import sqlite3
import sys

import h5py
import numpy as np


def needed_dynamics(events, t_0, t_stop, lead, settle):
    """Length of the union of [t_e - lead, t_e + settle] within [t_0, t_stop]."""
    total, reach = 0.0, t_0
    for t_e in np.sort(events):
        lo, hi = max(t_e - lead, reach), min(t_e + settle, t_stop)
        if hi > lo:
            total += hi - lo
            reach = hi
    return total


def realisations(store):
    db = sqlite3.connect(f"{store}/campaign.sqlite")
    rows = db.execute(
        "select r.id, a.value, b.value from realisations r "
        "join metrics a on a.realisation_id = r.id and a.name = 'start_time' "
        "join metrics b on b.realisation_id = r.id and b.name = 'simulated_time' "
        "where r.status = 'done' order by r.id").fetchall()
    for rid, t_0, t_stop in rows:
        with h5py.File(f"{store}/bulk/realisation_{rid}.h5", "r") as f:
            yield rid, t_0, t_stop, f["growth/time"][()]


def one_run(args):
    """The bound for one simulate run: its bulk file and metrics JSON."""
    import json
    with open(args[1]) as f:
        m = json.load(f)
    with h5py.File(args[0], "r") as f:
        events = f["growth/time"][()]
    transit, settle, lead = (float(a) for a in (args[2:5] if len(args) >= 5 else (0.72e-3, 1, 0.5)))
    t_0, t_stop = m["start_time"], m["simulated_time"]
    need = needed_dynamics(events, t_0, t_stop, lead * transit, settle * transit)
    print(f"{events.size} events; settle {settle:g} and lead {lead:g} transits of {transit * 1e3:g} ms: "
          f"{need * 1e3:.1f} of {(t_stop - t_0) * 1e3:.1f} ms of dynamics, speed-up {(t_stop - t_0) / need:.2f}x")


def main():
    if sys.argv[1] == "--run":
        one_run(sys.argv[2:])
        return
    store = sys.argv[1]
    transit, settle, lead = (float(a) for a in (sys.argv[2:5] if len(sys.argv) >= 5 else (0.72e-3, 1, 0.5)))
    full_sum = jump_sum = 0.0
    print(f"{'id':>4} {'t_0 ms':>8} {'stop ms':>8} {'events':>6} {'full ms':>8} {'ideal ms':>8} {'ratio':>6}")
    ratios = []
    for rid, t_0, t_stop, events in realisations(store):
        full = t_stop - t_0
        jump = needed_dynamics(events, t_0, t_stop, lead * transit, settle * transit)
        full_sum, jump_sum = full_sum + full, jump_sum + jump
        ratios.append(full / jump)
        print(f"{rid:4d} {t_0 * 1e3:8.2f} {t_stop * 1e3:8.2f} {events.size:6d} {full * 1e3:8.2f} "
              f"{jump * 1e3:8.2f} {full / jump:6.2f}")
    r = np.array(ratios)
    print(f"settle {settle:g} and lead {lead:g} transits of {transit * 1e3:g} ms: {r.size} runs, "
          f"speed-up of the whole {full_sum / jump_sum:.2f}x, per run {r.min():.2f}-{r.max():.2f}x "
          f"(median {np.median(r):.2f}x)")


if __name__ == "__main__":
    main()
