"""Markdown tables of the crack-pattern parameter study (docs/crack-parameter-study.md).

Usage: parameter_study_table.py OUT_DIR NAME|DESCRIPTION [NAME|DESCRIPTION ...]

For each case reads OUT_DIR/NAME/metrics.json (the `sdgfrac simulate --json`
output) and measures OUT_DIR/NAME/bulk/realisation_0.h5 with
crack_geometry.py (bands of distance from the wellbore wall: near < 0.1 m,
mid 0.1-0.3 m, far >= 0.3 m). Prints two tables: the engine's metrics
(docs/design.md, "Metrics"; "unbalanced" is input work - kinetic - strain -
dissipated, the numerator of energy_balance_error, per metre of thickness) and where the cracks are
and nucleated.
"""
import json
import os
import sys

from crack_geometry import crack_geometry


def _fmt(value, spec="{}"):
    return "-" if value is None else spec.format(value)


def _pct(value):
    return "-" if value is None else f"{100 * value:.0f} %"


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out = argv[1]
    cases = [a.split("|", 1) for a in argv[2:]]
    metrics, geometry = {}, {}
    for name, _ in cases:
        with open(os.path.join(out, name, "metrics.json")) as f:
            metrics[name] = json.load(f)
        geometry[name] = crack_geometry(os.path.join(out, name, "bulk", "realisation_0.h5"))

    def metrics_row(name, what):
        m = metrics[name]
        bp = m.get("breakdown_pressure")
        unbalanced = m["input_work"] - (m["kinetic_energy"] + m["strain_energy"] + m["dissipated_energy"])
        return (f"| {what} | {m['triangles']:,} | {1e3 * m['simulated_time']:.2f} | {m['active_perforations']} "
                f"| {m['crack_count']} | {m['microcracks']} | {m['branching_events']} "
                f"| {m['fracture_length']:.1f} | {m['damage_weighted_length']:.1f} | {m['radial_reach']:.2f} "
                f"| {'-' if bp is None else f'{bp / 1e6:.1f}'} | {m['energy_balance_error']:.3f} "
                f"| {unbalanced / 1e3:.1f} / {m['dissipated_energy'] / 1e3:.1f} "
                f"| {m['wall_time']:.0f} |")

    def geometry_row(name, what):
        g = geometry[name]
        mpa = lambda v: _fmt(None if v is None else v / 1e6, "{:.1f}")  # noqa: E731
        bands = ("near", "mid", "far")
        return (f"| {what} | {g['crack_edges']} | {g['crack_length']:.1f} "
                f"| {' / '.join(_pct(g[b + '_fraction']) for b in bands)} | {_pct(g['perforation_fraction'])} "
                f"| {_pct(g['sector_fraction'])} "
                f"| {' / '.join(str(g['nucleations_' + b]) for b in bands)} | {mpa(g['nucleation_strength_median'])} "
                f"| {' / '.join(mpa(g['strength_' + b + '_median']) for b in bands)} |")

    tables = [
        ("| case | triangles | t [ms] | active perf. | cracks | microcracks | branchings "
         "| fully damaged length [m] | damage-weighted length [m] | radial reach [m] "
         "| breakdown p [MPa] | energy balance error | unbalanced / dissipated [kJ/m] | wall [s] |", 13, metrics_row),
        ("| case | crack edges | crack length [m] | length near / mid / far | connected to a perforation "
         "| within 10 deg of a perforation | nucleations near / mid / far | median s_bar of nuclei [MPa] "
         "| median s_bar near / mid / far [MPa] |", 8, geometry_row),
    ]
    for k, (header, columns, row) in enumerate(tables):
        if k:
            print()
        print(header)
        print("| --- |" + " --- |" * columns)
        for name, what in cases:
            print(row(name, what))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
