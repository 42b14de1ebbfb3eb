#!/usr/bin/env bash
# Parameter study of the crack patterns (docs/crack-parameter-study.md):
# one realisation per case, each varying one candidate cause of the
# distributed microcracking of docs/crack-patterns.md (p_max, beta_s,
# Weibull patch areas on the graded mesh, nucleation model, seed) from the
# baseline t_r = 100 us, t = 1 ms, default mesh, seed 1.
# Usage: scripts/parameter_study.sh [OUT_DIR [CASE ...]]
#   OUT_DIR defaults to out/parameter-study; CASE names pick the cases to
#   run, from both lists below (default: the main cases). A case whose OUT_DIR/CASE/metrics.json
#   exists is not rerun. SDGFRAC=path selects the binary (default
#   build/bin/sdgfrac). One run at a time, one thread each (numerics.threads=1),
#   so the wall times are comparable. Prints the markdown tables at the end;
#   with FIGURE=path.png also draws the doc's figure.
# Cost on the 2-core VM (one core, shared machine): about 16 min for the 17
# main cases, 35 min with all further ones (docs/crack-parameter-study.md).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/parameter-study}
shift || true
sdgfrac=${SDGFRAC:-build/bin/sdgfrac}
python=/usr/bin/python3
[ -x "$sdgfrac" ] || { echo "no sdgfrac binary at $sdgfrac (build it or set SDGFRAC)" >&2; exit 2; }
mkdir -p "$out"

# The study's model is the design's first one, the paper's (8) with beta_s = 1 and
# p_max = 40 MPa (the defaults before 2026-12-15), pinned so that it reproduces.
base="damage.shear_drive=paper damage.beta_s=1 loading.peak_pressure=40MPa loading.ramp_time=100us numerics.end_time=1ms seeds.strength=1"
# name | what varies | --set overrides on top of the baseline (later keys win)
cases=(
  "baseline|baseline: t_r = 100 us, p_max = 40 MPa, beta_s = 1, Weibull, 12.5 mm / 0.1 m, seed 1|"
  "seed_2|baseline, seed 2|seeds.strength=2"
  "seed_3|baseline, seed 3|seeds.strength=3"
  "beta_s_0.5|beta_s = 0.5|damage.beta_s=0.5"
  "beta_s_0|beta_s = 0 (tension only)|damage.beta_s=0"
  "beta_s_0_seed_2|beta_s = 0, seed 2|damage.beta_s=0 seeds.strength=2"
  "beta_s_0_seed_3|beta_s = 0, seed 3|damage.beta_s=0 seeds.strength=3"
  "p_max_20MPa|p_max = 20 MPa|loading.peak_pressure=20MPa"
  "p_max_80MPa|p_max = 80 MPa|loading.peak_pressure=80MPa"
  "deterministic|deterministic nucleation, 2.9 MPa everywhere|nucleation.model=deterministic"
  "deterministic_16MPa|deterministic nucleation, 16 MPa everywhere|nucleation.model=deterministic nucleation.deterministic_strength=16MPa"
  "deterministic_30MPa|deterministic nucleation, 30 MPa everywhere|nucleation.model=deterministic nucleation.deterministic_strength=30MPa"
  "mesh_25mm_0.2m|mesh 25 mm / 0.2 m|mesh.h_min=25mm mesh.h_max=0.2m"
  "mesh_uniform_25mm|uniform mesh 25 mm|mesh.h_min=25mm mesh.h_max=25mm"
  "baseline_500us|baseline to t = 500 us|numerics.end_time=500us"
  "mesh_25mm_0.2m_500us|mesh 25 mm / 0.2 m to t = 500 us|mesh.h_min=25mm mesh.h_max=0.2m numerics.end_time=500us"
  "mesh_6.25mm_0.1m_500us|mesh 6.25 mm / 0.1 m to t = 500 us|mesh.h_min=6.25mm numerics.end_time=500us"
)
# Further cases, run only when named on the command line: beta_s = 0 on other
# meshes, pressures and ramp times; edge directions (perturbed mesh, largest
# edge misalignment); other ramp times; slower loading (breakdown pressure);
# no fracture at all (the energy balance of the elastic solve alone).
extra=(
  "beta_s_0_mesh_25mm_0.2m|beta_s = 0, mesh 25 mm / 0.2 m|damage.beta_s=0 mesh.h_min=25mm mesh.h_max=0.2m"
  "beta_s_0_mesh_uniform_25mm|beta_s = 0, uniform mesh 25 mm|damage.beta_s=0 mesh.h_min=25mm mesh.h_max=25mm"
  "beta_s_0_500us|beta_s = 0 to t = 500 us|damage.beta_s=0 numerics.end_time=500us"
  "beta_s_0_p_max_20MPa|beta_s = 0, p_max = 20 MPa|damage.beta_s=0 loading.peak_pressure=20MPa"
  "beta_s_0_p_max_80MPa|beta_s = 0, p_max = 80 MPa|damage.beta_s=0 loading.peak_pressure=80MPa"
  "beta_s_0_p_max_80MPa_seed_2|beta_s = 0, p_max = 80 MPa, seed 2|damage.beta_s=0 loading.peak_pressure=80MPa seeds.strength=2"
  "beta_s_0_p_max_80MPa_seed_3|beta_s = 0, p_max = 80 MPa, seed 3|damage.beta_s=0 loading.peak_pressure=80MPa seeds.strength=3"
  "mesh_6.25mm_0.1m|mesh 6.25 mm / 0.1 m|mesh.h_min=6.25mm"
  "beta_s_0_mesh_6.25mm_0.1m|beta_s = 0, mesh 6.25 mm / 0.1 m|damage.beta_s=0 mesh.h_min=6.25mm"
  "beta_s_0_mesh_6.25mm_0.1m_500us|beta_s = 0, mesh 6.25 mm / 0.1 m to t = 500 us|damage.beta_s=0 mesh.h_min=6.25mm numerics.end_time=500us"
  "mesh_perturbed|perturbed mesh (seeds.mesh = 1)|seeds.mesh=1"
  "beta_s_0_mesh_perturbed|beta_s = 0, perturbed mesh (seeds.mesh = 1)|damage.beta_s=0 seeds.mesh=1"
  "beta_s_0_misalignment_15deg|beta_s = 0, edges at most 15 deg off the request|damage.beta_s=0 nucleation.max_misalignment=15deg"
  "beta_s_0_misalignment_45deg|beta_s = 0, edges at most 45 deg off the request|damage.beta_s=0 nucleation.max_misalignment=45deg"
  "tr10us|t_r = 10 us, t = 800 us|loading.ramp_time=10us numerics.end_time=800us"
  "beta_s_0_tr10us|beta_s = 0, t_r = 10 us, t = 800 us|damage.beta_s=0 loading.ramp_time=10us numerics.end_time=800us"
  "tr1ms|t_r = 1 ms, t = 1.1 ms|loading.ramp_time=1ms numerics.end_time=1.1ms"
  "beta_s_0_tr1ms|beta_s = 0, t_r = 1 ms, t = 1.1 ms|damage.beta_s=0 loading.ramp_time=1ms numerics.end_time=1.1ms"
  "beta_s_0_tr1ms_p_max_80MPa|beta_s = 0, t_r = 1 ms, t = 1.1 ms, p_max = 80 MPa|damage.beta_s=0 loading.ramp_time=1ms numerics.end_time=1.1ms loading.peak_pressure=80MPa"
  "beta_s_0_tr1ms_mesh_25mm_0.2m|beta_s = 0, t_r = 1 ms, t = 1.1 ms, mesh 25 mm / 0.2 m|damage.beta_s=0 loading.ramp_time=1ms numerics.end_time=1.1ms mesh.h_min=25mm mesh.h_max=0.2m"
  "beta_s_0_tr10us_p_max_80MPa|beta_s = 0, t_r = 10 us, t = 800 us, p_max = 80 MPa|damage.beta_s=0 loading.ramp_time=10us numerics.end_time=800us loading.peak_pressure=80MPa"
  "beta_s_0_tr10ms_p_max_80MPa_mesh_25mm_0.2m|beta_s = 0, t_r = 10 ms, t = 10 ms, p_max = 80 MPa, mesh 25 mm / 0.2 m|damage.beta_s=0 loading.ramp_time=10ms numerics.end_time=10ms loading.peak_pressure=80MPa mesh.h_min=25mm mesh.h_max=0.2m"
  "beta_s_0_tr100ms_p_max_80MPa_mesh_25mm_0.2m|beta_s = 0, t_r = 100 ms, t = 50 ms, p_max = 80 MPa, mesh 25 mm / 0.2 m|damage.beta_s=0 loading.ramp_time=100ms numerics.end_time=50ms loading.peak_pressure=80MPa mesh.h_min=25mm mesh.h_max=0.2m"
  "elastic|no fracture (uniform strength 10 GPa)|nucleation.model=deterministic nucleation.deterministic_strength=10GPa"
  "elastic_mesh_25mm_0.2m|no fracture, mesh 25 mm / 0.2 m|nucleation.model=deterministic nucleation.deterministic_strength=10GPa mesh.h_min=25mm mesh.h_max=0.2m"
  "elastic_500us|no fracture, to t = 500 us|nucleation.model=deterministic nucleation.deterministic_strength=10GPa numerics.end_time=500us"
  "elastic_mesh_6.25mm_0.1m_500us|no fracture, mesh 6.25 mm / 0.1 m to t = 500 us|nucleation.model=deterministic nucleation.deterministic_strength=10GPa mesh.h_min=6.25mm numerics.end_time=500us"
  "elastic_tr10ms_mesh_25mm_0.2m|no fracture, t_r = 10 ms, t = 10 ms, mesh 25 mm / 0.2 m|nucleation.model=deterministic nucleation.deterministic_strength=10GPa loading.ramp_time=10ms numerics.end_time=10ms mesh.h_min=25mm mesh.h_max=0.2m"
  "tr10ms_mesh_25mm_0.2m|t_r = 10 ms, t = 10 ms, mesh 25 mm / 0.2 m|loading.ramp_time=10ms numerics.end_time=10ms mesh.h_min=25mm mesh.h_max=0.2m"
  "beta_s_0_tr10ms_mesh_25mm_0.2m|beta_s = 0, t_r = 10 ms, t = 10 ms, mesh 25 mm / 0.2 m|damage.beta_s=0 loading.ramp_time=10ms numerics.end_time=10ms mesh.h_min=25mm mesh.h_max=0.2m"
)

wanted=("$@")
selected=()
for c in "${cases[@]}" "${extra[@]}"; do
  name=${c%%|*}
  if [ ${#wanted[@]} -eq 0 ]; then
    for d in "${cases[@]}"; do [ "${d%%|*}" = "$name" ] && selected+=("$c"); done
  else
    for w in "${wanted[@]}"; do [ "$w" = "$name" ] && selected+=("$c"); done
  fi
done

for c in "${selected[@]}"; do
  IFS='|' read -r name what overrides <<< "$c"
  [ -f "$out/$name/metrics.json" ] && continue
  sets=()
  for kv in $base $overrides; do sets+=(--set "$kv"); done
  echo "== $name ($what)" >&2
  rm -rf "$out/$name.partial" && mkdir -p "$out/$name.partial"
  echo "$sdgfrac simulate --quiet --json --out $out/$name ${sets[*]} --set numerics.threads=1" \
    > "$out/$name.partial/command.txt"
  "$sdgfrac" simulate --quiet --json --out "$out/$name.partial" "${sets[@]}" --set numerics.threads=1 \
    > "$out/$name.partial/metrics.json.tmp" 2> "$out/$name.partial/log.txt" || { cat "$out/$name.partial/log.txt" >&2; exit 1; }
  mv "$out/$name.partial/metrics.json.tmp" "$out/$name.partial/metrics.json"
  rm -rf "${out:?}/$name" && mv "$out/$name.partial" "$out/$name"
  echo "   $(date -u +%H:%M:%S) done" >&2
done

# Table of every case that has finished (whether run now or before).
rows=()
for c in "${cases[@]}" "${extra[@]}"; do
  IFS='|' read -r name what _ <<< "$c"
  [ -f "$out/$name/metrics.json" ] && rows+=("$name|$what")
done
"$python" analysis/python/parameter_study_table.py "$out" "${rows[@]}"

# The figure of docs/crack-parameter-study.md, when FIGURE=path.png is set
# (needs these cases, some of them further ones: name them on the command line).
if [ -n "${FIGURE:-}" ]; then
  h=bulk/realisation_0.h5
  "$python" analysis/python/crack_pattern_grid.py "$FIGURE" 0.8 4 \
    "(a) baseline (beta_s = 1), seed 1=$out/baseline/$h" "(b) baseline, seed 2=$out/seed_2/$h" \
    "(c) beta_s = 0.5=$out/beta_s_0.5/$h" "(d) beta_s = 0=$out/beta_s_0/$h" \
    "(e) p_max = 20 MPa=$out/p_max_20MPa/$h" "(f) p_max = 80 MPa=$out/p_max_80MPa/$h" \
    "(g) uniform strength 30 MPa=$out/deterministic_30MPa/$h" "(h) beta_s = 0, p_max = 80 MPa=$out/beta_s_0_p_max_80MPa/$h" \
    "(i) mesh 25 mm / 0.2 m=$out/mesh_25mm_0.2m/$h" "(j) uniform mesh 25 mm=$out/mesh_uniform_25mm/$h" \
    "(k) mesh 6.25 mm / 0.1 m=$out/mesh_6.25mm_0.1m/$h" "(l) beta_s = 0, mesh 6.25 mm / 0.1 m=$out/beta_s_0_mesh_6.25mm_0.1m/$h" \
    "(m) t_r = 10 us, t = 800 us=$out/tr10us/$h" "(n) beta_s = 0, t_r = 10 us, t = 800 us=$out/beta_s_0_tr10us/$h" \
    "(o) t_r = 1 ms, t = 1.1 ms=$out/tr1ms/$h" \
    "(p) beta_s = 0, p_max = 80 MPa, t_r = 1 ms, t = 1.1 ms=$out/beta_s_0_tr1ms_p_max_80MPa/$h"
  echo "figure: $FIGURE" >&2
fi
