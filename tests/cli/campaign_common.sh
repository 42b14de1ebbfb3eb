# Shared helpers of the campaign_*.sh and report_*.sh tests (sourced, not a test itself:
# ctest runs every tests/cli/*.sh, and this one just exits 0 when run alone).

# A small campaign: 3 design points x $2 realisations, cheap mesh and end time.
small_campaign() {  # small_campaign <file> <realisations_per_point> [extra toml]
  cat >"$1" <<TOML
[campaign]
name = "small"
master_seed = 314159
realisations_per_point = $2

[grid]
"loading.ramp_time" = ["10us", "100us", "1ms"]

[store]
bulk = "cracks"

[nucleation]
model = "weibull"

[mesh]
h_min = "0.075m"
h_max = "0.4m"

[numerics]
order = 1
end_time = "20us"
${3:-}
TOML
}

# Two Weibull strength scales x $2 realisations, two perforations, breaking
# within 60 us on a cheap mesh (the precision-target and export tests).
weibull_pair_campaign() {  # weibull_pair_campaign <file> <realisations_per_point> [extra [campaign] lines] [extra [grid] lines]
  cat >"$1" <<TOML
[campaign]
master_seed = 7
realisations_per_point = $2
${3:-}
[grid]
"nucleation.weibull_scale" = ["1.2MPa", "2MPa"]
${4:-}
[store]
bulk = "none"
[nucleation]
model = "weibull"
weibull_min = "0.3MPa"
[geometry]
perforation_count = 2
[loading]
ramp_time = "5us"
peak_pressure = "200MPa"
[mesh]
h_min = "0.075m"
h_max = "0.4m"
[numerics]
order = 1
end_time = "60us"
TOML
}

# Everything of a store that must not depend on scheduling: realisations
# (ids, status, parameters, seeds), metrics except wall_time at full
# precision, perforation rows. Not compared: host, rank, times, wall_time.
dump_store() {
  sqlite3 "$1/campaign.sqlite" <<'SQL'
SELECT id, design_point_id, realisation_index, status, parameters_json, seeds_json, COALESCE(failure_reason, '') FROM realisations ORDER BY id;
SELECT realisation_id, name, CASE WHEN value IS NULL THEN 'NULL' ELSE printf('%!.17g', value) END FROM metrics WHERE name != 'wall_time' ORDER BY 1, 2;
SELECT realisation_id, perforation, active, CASE WHEN fracture_length IS NULL THEN 'NULL' ELSE printf('%!.17g', fracture_length) END,
  CASE WHEN radial_reach IS NULL THEN 'NULL' ELSE printf('%!.17g', radial_reach) END,
  CASE WHEN activation_time IS NULL THEN 'NULL' ELSE printf('%!.17g', activation_time) END FROM perforations ORDER BY 1, 2;
SQL
}

count_where() {  # count_where <store> <status>
  sqlite3 "$1/campaign.sqlite" "SELECT COUNT(*) FROM realisations WHERE status = '$2'"
}

# The Python with numpy, matplotlib and h5py that CMake found (SDGFRAC_PYTHON), or fail.
plotting_python() {
  if [ -z "${SDGFRAC_PYTHON:-}" ]; then
    echo "SDGFRAC_PYTHON is not set (CMake found no Python with numpy, matplotlib and h5py)" >&2
    exit 1
  fi
  echo "$SDGFRAC_PYTHON"
}

# A scratch directory $WORK removed on exit, and the failure flag $fail.
campaign_scratch() {
  WORK=$(mktemp -d)
  trap 'rm -rf "$WORK"' EXIT
  fail=0
}

# PY: a python with h5py (SDGFRAC_PYTHON, else /usr/bin/python3); without one the test is skipped.
need_h5py() {
  PY=${SDGFRAC_PYTHON:-/usr/bin/python3}
  if ! "$PY" -c "import h5py" 2>/dev/null; then echo "SKIP: no python with h5py"; exit 0; fi
}

return 0 2>/dev/null || exit 0
