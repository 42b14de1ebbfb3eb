"""Builds a small campaign store following the store contract (docs/store.md)
directly with sqlite3 and h5py, for the report tests.

Usage: make_fixture_store.py DIR [--variant full|broken|single] [--per-point N] [--seed S]

full:   ramp time {10us, 100us, 1ms} x nucleation {deterministic, weibull} x anisotropy {1, 1.5}.
broken: ramp time x nucleation only (anisotropy absent), with failed, queued and
        running realisations, NULL metrics, missing / corrupt bulk files and a
        bulk file without an energy history.
single: one design point, no factors.
The outcomes are drawn from a seeded generator; the tests compare the report
with SQL queries on this store, never with values written here.
"""
import argparse
import itertools
import json
import math
import os
import sqlite3

import h5py
import numpy as np

SCHEMA = """
CREATE TABLE campaign (id INTEGER PRIMARY KEY CHECK (id = 1), name TEXT NOT NULL, spec_path TEXT, spec_text TEXT NOT NULL,
  spec_hash TEXT NOT NULL, master_seed INTEGER NOT NULL, program_version TEXT NOT NULL, git_revision TEXT NOT NULL,
  created_at TEXT NOT NULL, realisations_per_point INTEGER NOT NULL);
CREATE TABLE design_points (id INTEGER PRIMARY KEY, label TEXT NOT NULL);
CREATE TABLE design_point_factors (design_point_id INTEGER NOT NULL REFERENCES design_points(id), name TEXT NOT NULL,
  value REAL, text TEXT, PRIMARY KEY (design_point_id, name));
CREATE TABLE realisations (id INTEGER PRIMARY KEY, design_point_id INTEGER NOT NULL REFERENCES design_points(id),
  realisation_index INTEGER NOT NULL, status TEXT NOT NULL CHECK (status IN ('queued','running','done','failed')),
  parameters_json TEXT NOT NULL, seeds_json TEXT NOT NULL,
  host TEXT, rank INTEGER, started_at TEXT, finished_at TEXT, wall_time REAL, failure_reason TEXT, bulk_file TEXT,
  UNIQUE (design_point_id, realisation_index));
CREATE TABLE metrics (realisation_id INTEGER NOT NULL REFERENCES realisations(id), name TEXT NOT NULL, value REAL,
  PRIMARY KEY (realisation_id, name));
CREATE TABLE perforations (realisation_id INTEGER NOT NULL REFERENCES realisations(id), perforation INTEGER NOT NULL,
  active INTEGER NOT NULL, fracture_length REAL, radial_reach REAL, activation_time REAL,
  PRIMARY KEY (realisation_id, perforation));
"""

METRICS = ["active_perforations", "crack_count", "microcracks", "branching_events", "fracture_length",
           "damage_weighted_length", "radial_reach", "breakdown_pressure", "input_work", "kinetic_energy",
           "strain_energy", "dissipated_energy", "energy_balance_error", "weakest_strength", "tents",
           "tetrahedra", "triangles", "simulated_time", "wall_time"]

WELLBORE_RADIUS, PERFORATION_LENGTH, N_THETA = 0.1, 0.1, 32
RADII = np.concatenate([np.linspace(0.1, 0.2, 5), 0.2 * 5.0 ** (np.arange(1, 9) / 8.0)])


def ring_mesh():
    """Polar mesh of the annulus r in [0.1, 1] m: vertices, triangles, edges, tags."""
    theta = 2 * np.pi * np.arange(N_THETA) / N_THETA
    vid = lambda i, j: i * N_THETA + (j % N_THETA)  # noqa: E731
    vertices = np.array([[r * math.cos(t), r * math.sin(t)] for r in RADII for t in theta])
    triangles = []
    for i in range(len(RADII) - 1):
        for j in range(N_THETA):
            a, b, c, d = vid(i, j), vid(i, j + 1), vid(i + 1, j), vid(i + 1, j + 1)
            triangles += [(a, b, d), (a, d, c)]
    edges = sorted({tuple(sorted((t[x], t[(x + 1) % 3]))) for t in triangles for x in range(3)})
    tags = []
    for a, b in edges:
        ia, ib = a // N_THETA, b // N_THETA
        ja, jb = a % N_THETA, b % N_THETA
        if ia == ib == 0:
            tags.append(2)
        elif ia == ib == len(RADII) - 1:
            tags.append(1)
        elif ja == jb and ja % (N_THETA // 4) == 0 and max(ia, ib) <= 4:
            tags.append(3)  # the perforation slits along +x, +y, -x, -y
        else:
            tags.append(0)
    return vertices, np.array(triangles, np.int32), np.array(edges, np.int32), np.array(tags, np.int32)


def crack_edges(lengths, rng):
    """Radial crack edges continuing each perforation by its length, plus microcracks."""
    edges, perforation = [], []
    for p, length in enumerate(lengths):
        j = p * N_THETA // 4
        for i in range(4, len(RADII) - 1):
            if RADII[i + 1] - 0.2 > length + 1e-12:
                break
            edges.append((i * N_THETA + j, (i + 1) * N_THETA + j))
            perforation.append(p)
    for _ in range(int(rng.integers(0, 3))):
        i, j = int(rng.integers(6, len(RADII) - 2)), int(rng.integers(0, N_THETA))
        edges.append((i * N_THETA + j, i * N_THETA + (j + 1) % N_THETA))
        perforation.append(-1)
    return edges, perforation


def write_bulk(path, rid, dp, mesh, lengths, rng, with_energy=True):
    vertices, triangles, edges, tags = mesh
    cracks, perforation = crack_edges(lengths, rng)
    with h5py.File(path, "w") as f:
        f.attrs["realisation_id"] = rid
        f.attrs["design_point_id"] = dp
        f["/mesh/vertices"] = vertices
        f["/mesh/triangles"] = triangles
        f["/mesh/edge_vertices"] = edges
        f["/mesh/edge_tags"] = tags
        f["/strength"] = rng.weibull(4.0, len(vertices)) * 3.8e6
        f["/cracks/edges"] = np.array(cracks, np.int32).reshape(-1, 2)
        f["/cracks/damage"] = rng.uniform(0.6, 1.0, len(cracks))
        f["/cracks/opening"] = rng.uniform(0.0, 1e-4, len(cracks))
        f["/cracks/perforation"] = np.array(perforation, np.int32)
        if with_energy:
            t = np.linspace(0, 1.7e-3, 30)
            w = 400.0 * np.minimum(t / 1e-3, 1.0) ** 2
            f["/energy/time"] = t
            f["/energy/input_work"] = w
            f["/energy/kinetic"] = 0.2 * w
            f["/energy/strain"] = 0.5 * w
            f["/energy/dissipated"] = 0.3 * w


def build(directory, variant, per_point, seed):
    rng = np.random.default_rng(seed)
    os.makedirs(os.path.join(directory, "bulk"), exist_ok=True)
    db = sqlite3.connect(os.path.join(directory, "campaign.sqlite"))
    db.execute("PRAGMA journal_mode=WAL")
    db.executescript(SCHEMA)
    db.execute("INSERT INTO campaign VALUES (1, ?, 'campaigns/fixture.toml', ?, 'f1x7ure', ?, '0.1.0', 'fixture', "
               "'2026-12-13T16:00:00Z', ?)", (f"fixture-{variant}", "# fixture spec\n", seed, per_point))
    ramps = [(1e-5, "10us"), (1e-4, "100us"), (1e-3, "1ms")]
    models = ["deterministic", "weibull"]
    if variant == "full":
        grid = list(itertools.product(ramps, models, [(1.0, "1"), (1.5, "1.5")]))
    elif variant == "broken":
        grid = [(r, m, None) for r, m in itertools.product(ramps, models)]
    else:
        grid = [None]
    mesh = ring_mesh()
    rid = 0
    for dp, levels in enumerate(grid):
        factors = []
        if levels is not None:
            (ramp, ramp_text), model, aniso = levels
            factors = [("loading.ramp_time", ramp, ramp_text), ("nucleation.model", None, model)]
            if aniso is not None:
                factors.append(("in_situ.anisotropy", aniso[0], aniso[1]))
        label = ", ".join(f"{n.split('.')[-1]}={t}" for n, _, t in factors) or "default"
        db.execute("INSERT INTO design_points VALUES (?, ?)", (dp, label))
        for name, value, text in factors:
            db.execute("INSERT INTO design_point_factors VALUES (?, ?, ?, ?)", (dp, name, value, text))
        ramp = factors[0][1] if factors else 1e-4
        aniso = factors[2][1] if len(factors) > 2 else 1.0
        deterministic = bool(factors) and factors[1][2] == "deterministic"
        for index in range(per_point):
            rid += 1
            status, reason = "done", None
            if variant == "broken" and dp == 1 and index in (0, 3):
                status, reason = "failed", "RunAborted: wall-time limit"
            elif variant == "broken" and dp == 2 and index == 1:
                status, reason = "failed", "runtime_error: NaN in tent solve"
            elif variant == "broken" and dp == 5 and index == per_point - 1:
                status = "queued"
            elif variant == "broken" and dp == 5 and index == per_point - 2:
                status = "running"
            bulk = f"bulk/realisation_{rid}.h5"
            params = {"loading.ramp_time": ramp, "in_situ.anisotropy": aniso}
            db.execute("INSERT INTO realisations (id, design_point_id, realisation_index, status, parameters_json, "
                       "seeds_json, host, rank, wall_time, failure_reason, bulk_file) VALUES (?,?,?,?,?,?,?,?,?,?,?)",
                       (rid, dp, index, status, json.dumps(params), json.dumps({"strength": str(rid * 7919)}),
                        "fixture-host", 0, float(rng.uniform(1, 5)) if status != "queued" else None, reason,
                        bulk if status == "done" else None))
            if status != "done":
                continue
            # Faster ramps activate more perforations; anisotropy favours the x pair (0, 2).
            p_active = 1.0 / (1.0 + (ramp / 1e-4) ** 0.7)
            probs = np.full(4, p_active)
            probs[[0, 2]] = min(1.0, p_active * aniso)
            active = (probs > 0.5) if deterministic else (rng.uniform(size=4) < probs)
            lengths = np.where(active, rng.uniform(0.06, 0.6, 4), rng.uniform(0.0, 0.04, 4))
            reach = lengths + PERFORATION_LENGTH
            micro = int(rng.integers(0, 3))
            values = {"active_perforations": int(active.sum()), "crack_count": int(active.sum() + micro +
                                                                                rng.integers(0, 3)),
                      "microcracks": micro, "branching_events": int(rng.integers(0, 4)),
                      "fracture_length": float(lengths[active].sum()),
                      "damage_weighted_length": float(0.9 * lengths.sum()), "radial_reach": float(reach.max()),
                      "breakdown_pressure": float(rng.uniform(20e6, 40e6)), "input_work": 400.0,
                      "kinetic_energy": 80.0, "strain_energy": 200.0, "dissipated_energy": 119.0,
                      "energy_balance_error": 0.0025, "weakest_strength": 0.9e6, "tents": 1000 + rid,
                      "tetrahedra": 3000 + rid, "triangles": 800, "simulated_time": 1.7e-3, "wall_time": 3.0}
            if variant == "broken" and index % 3 == 2:
                values["radial_reach"] = None  # not computed: NULL
            if variant == "broken" and dp == 3 and index == 0:
                values["active_perforations"] = None
            for name in METRICS:
                db.execute("INSERT INTO metrics VALUES (?, ?, ?)", (rid, name, values[name]))
            skip_perforations = variant == "broken" and dp == 3 and index == 0
            for p in range(4):
                if skip_perforations:
                    break
                db.execute("INSERT INTO perforations VALUES (?, ?, ?, ?, ?, ?)",
                           (rid, p, int(active[p]), float(lengths[p]) if active[p] else 0.0, float(reach[p]),
                            float(ramp * rng.uniform(0.2, 1.0)) if active[p] else None))
            path = os.path.join(directory, bulk)
            if variant == "broken" and dp == 0 and index in (0, 1):
                continue  # bulk file missing
            if variant == "broken" and dp == 4 and index == 0:
                with open(path, "wb") as f:
                    f.write(b"this is not an HDF5 file")
                continue
            write_bulk(path, rid, dp, mesh, lengths * active, rng,
                       with_energy=not (variant == "broken" and dp == 2 and index == 0))
    db.commit()
    db.close()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("directory")
    parser.add_argument("--variant", choices=["full", "broken", "single"], default="full")
    parser.add_argument("--per-point", type=int, default=8)
    parser.add_argument("--seed", type=int, default=12345)
    args = parser.parse_args()
    build(args.directory, args.variant, args.per_point, args.seed)


if __name__ == "__main__":
    main()
