#!/usr/bin/env bash
# Crack patterns of single realisations for the ramp times of the paper's
# Fig. 7 (random nucleation, seed 1), drawn side by side as in
# docs/crack-patterns.md.
# Usage: scripts/crack_patterns.sh [OUT_DIR [FIGURE.png]]
#   (defaults: out/crack-patterns, docs/figures/crack-patterns-ramp-times.png)
# Cost on the 2-core machine: see docs/crack-patterns.md (the t_r = 100 ms
# case simulates 26.5 ms and dominates).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/crack-patterns}
figure=${2:-docs/figures/crack-patterns-ramp-times.png}
python=/usr/bin/python3
[ -x build/bin/sdgfrac ] || bash scripts/build.sh sdgfrac
mkdir -p "$out"

# name | ramp time | end time | mesh h_min | mesh h_max
cases=(
  "tr10us|10us|800us|12.5mm|0.1m"
  "tr1ms|1ms|1.1ms|12.5mm|0.1m"
  "tr100ms_74ms|100ms|74ms|25mm|0.2m"
  "tr100ms|100ms|78ms|25mm|0.2m"
)
panels=()
for c in "${cases[@]}"; do
  IFS='|' read -r name ramp end hmin hmax <<< "$c"
  if [ ! -f "$out/$name/metrics.json" ]; then
    echo "== $name: t_r = $ramp, t = $end, h_min = $hmin, h_max = $hmax"
    start=$(date +%s)
    mkdir -p "$out/$name.partial"
    ./build/bin/sdgfrac simulate --quiet --json --out "$out/$name.partial" \
      --set loading.ramp_time="$ramp" --set numerics.end_time="$end" \
      --set mesh.h_min="$hmin" --set mesh.h_max="$hmax" --set numerics.threads=2 \
      > "$out/$name.partial/metrics.json.tmp" 2> "$out/$name.log" || { cat "$out/$name.log"; exit 1; }
    mv "$out/$name.partial/metrics.json.tmp" "$out/$name.partial/metrics.json"
    rm -rf "$out/$name" && mv "$out/$name.partial" "$out/$name"
    echo "   $(( $(date +%s) - start )) s wall"
  fi
  panels+=("t_r = $ramp, t = $end=$out/$name/bulk/realisation_0.h5")
done
"$python" analysis/python/crack_pattern.py "$figure" 0.6 "${panels[@]}"
"$python" - "$out" "${cases[@]}" <<'EOF'
import json, sys
out = sys.argv[1]
print("| case | triangles | tetrahedra | active perforations | crack edges | microcracks | branching events "
      "| fully damaged length [m] | radial reach [m] | breakdown pressure [MPa] | wall [s] |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for case in sys.argv[2:]:
    name = case.split("|")[0]
    m = json.load(open(f"{out}/{name}/metrics.json"))
    g = lambda k, f="{}": f.format(m[k]) if k in m and m[k] is not None else "-"
    bp = m.get("breakdown_pressure")
    print(f"| {name} | {g('triangles')} | {g('tetrahedra')} | {g('active_perforations')} | {g('crack_count')} "
          f"| {g('microcracks')} | {g('branching_events')} | {g('fracture_length', '{:.3f}')} "
          f"| {g('radial_reach', '{:.3f}')} | {'-' if bp is None else f'{bp / 1e6:.2f}'} | {g('wall_time', '{:.0f}')} |")
EOF
echo "figure: $figure"
