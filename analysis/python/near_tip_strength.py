#!/usr/bin/env python3
"""Strength of the weakest vertex in each perforation's near-tip process zone
(docs/validation.md, row 3 notes), over the bulk files of a campaign store,
and the energy history of one realisation: dissipated, strain and input work
(docs/performance.md, docs/quiet-jump.md).

    near_tip_strength.py STORE [tip_radius zone_length half_width]
        defaults 0.2 m (perforation tips), 0.05 m (l_pz), 0.026 m
    near_tip_strength.py --energy BULK_FILE

Perforations along +x, +y, -x, -y (the default geometry)."""
import glob
import sys

import h5py
import numpy as np


def zone_minima(store, tip, length, half_width):
    minima = []
    for name in sorted(glob.glob(f"{store}/bulk/realisation_*.h5")):
        with h5py.File(name, "r") as f:
            x, s = f["mesh/vertices"][()], f["strength"][()]
        for d in ([1, 0], [0, 1], [-1, 0], [0, -1]):
            d = np.array(d, float)
            along, across = x @ d, np.abs(x @ np.array([-d[1], d[0]]))
            zone = (along >= tip - 1e-6) & (along <= tip + length + 1e-6) & (across <= half_width)
            minima.append(s[zone].min())
    return np.array(minima) / 1e6


def main():
    if sys.argv[1] == "--energy":
        with h5py.File(sys.argv[2], "r") as f:
            t, d, g = f["energy/time"][()], f["energy/dissipated"][()], f["growth/time"][()]
            strain, work = f["energy/strain"][()], f["energy/input_work"][()]
        for ti, di, si, wi in zip(t, d, strain, work):
            print(f"t {ti:.4f} s  growth events so far {int((g <= ti).sum()):3d}  dissipated {di:.5e} J/m"
                  f"  strain {si:.5e} J/m  input work {wi:.5e} J/m")
        return
    tip, length, half = (float(a) for a in (sys.argv[2:5] if len(sys.argv) >= 5 else (0.2, 0.05, 0.026)))
    m = zone_minima(sys.argv[1], tip, length, half)
    print(f"{m.size} perforations: weakest near-tip strength mean {m.mean():.1f} MPa, "
          f"sd {m.std():.1f} MPa, cov {m.std() / m.mean():.2f}")


if __name__ == "__main__":
    main()
