"""How far a run from rest is from the steady ramp, snapshot by snapshot
(docs/quasi-static-start.md, "How far the run from rest is from the steady
ramp at t_0").

Usage: start_transient.py FULL.h5 STEADY.h5 TRANSIT [RADIUS]

FULL.h5 is the bulk file of a run from rest (numerics.quasi_static_start =
"off"), STEADY.h5 that of the same spec started early on the steady ramp
("on", a small numerics.quasi_static_gamma), both written with
output.fields = true at the same output.snapshot_times, rock too strong to
break. TRANSIT is the wave transit time [s] (wave_transit_time in
engine/engine/quasi_static_start.cpp: (domain_size / sqrt 2 - a) / c_s).

For each common snapshot time t: the vertex strain (the state that the
nucleation rule (8) reads, docs/store.md) of the run from rest minus that of
the steady ramp, relative to the change that the load has made since t = 0
(the steady run's strain at t minus the run from rest's at t = 0), as the
root mean square over the vertices within RADIUS of the wellbore axis
(default 0.5 m), and as the largest |difference| over the largest |change|
within RADIUS.
"""
import sys

import h5py
import numpy as np


def snapshots(path):
    with h5py.File(path, "r") as f:
        xy = f["/mesh/vertices"][:]
        out = {}
        for k, t in enumerate(f["/fields/time"][:]):
            out[round(float(t), 12)] = f[f"/fields/{k}/vertex/strain"][:]
        return xy, out


def main(argv):
    if len(argv) not in (4, 5):
        sys.exit(__doc__)
    xy, full = snapshots(argv[1])
    _, steady = snapshots(argv[2])
    transit = float(argv[3])
    radius = float(argv[4]) if len(argv) == 5 else 0.5
    near = np.hypot(xy[:, 0], xy[:, 1]) <= radius
    first = min(full)
    rest = full[first]
    print("t [ms]  t/transit  rms rel. difference  max rel. difference")
    for t in sorted((set(full) & set(steady)) - {first}):
        change = (steady[t] - rest)[near]
        diff = (full[t] - steady[t])[near]
        scale = np.sqrt(np.mean(np.sum(change**2, axis=1)))
        rms = np.sqrt(np.mean(np.sum(diff**2, axis=1))) / scale
        peak = np.max(np.linalg.norm(diff, axis=1)) / np.max(np.linalg.norm(change, axis=1))
        print(f"{t * 1e3:6.3f}  {t / transit:9.2f}  {rms:19.2e}  {peak:19.2e}")


if __name__ == "__main__":
    main(sys.argv)
