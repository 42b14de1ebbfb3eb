#!/usr/bin/env bash
# Bad campaign input: exit status 2 and one line naming file:line, key and value.
# Usage: campaign_errors.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
fail=0

base='[campaign]
master_seed = 1
realisations_per_point = 1

[mesh]
h_min = "0.05m"
h_max = "0.2m"

[numerics]
order = 1
end_time = "20us"
'

# expect <name> <line> <key> <value> : the spec in $WORK/<name>.toml must be refused so.
expect() {
  local name=$1 line=$2 key=$3 value=$4
  local spec=$WORK/$name.toml
  "$SDGFRAC" campaign "$spec" --store "$WORK/store-$name" --quiet >"$WORK/out" 2>"$WORK/err"
  local rc=$?
  local msg
  msg=$(cat "$WORK/err")
  if [ $rc -ne 2 ]; then echo "FAIL $name: exit $rc, expected 2: $msg"; fail=1; return; fi
  if [ "$(wc -l <"$WORK/err")" -ne 1 ]; then echo "FAIL $name: not one line: $msg"; fail=1; return; fi
  case "$msg" in *"$name.toml:$line"*) ;; *) echo "FAIL $name: no file:line $name.toml:$line in: $msg"; fail=1; return ;; esac
  case "$msg" in *"$key"*) ;; *) echo "FAIL $name: no key $key in: $msg"; fail=1; return ;; esac
  if [ -n "$value" ]; then
    case "$msg" in *"'$value'"*) ;; *) echo "FAIL $name: no value '$value' in: $msg"; fail=1; return ;; esac
  fi
  if [ -e "$WORK/store-$name/campaign.sqlite" ]; then echo "FAIL $name: a store was created"; fail=1; return; fi
  echo "ok   $name: $msg"
}

printf '%s' "$base" | sed 's/realisations_per_point = 1/realisations_per_piont = 1/' >"$WORK/typo.toml"
expect typo 3 campaign.realisations_per_piont 1

printf '%s[loading]\nramp_tim = "10us"\n' "$base" >"$WORK/typo_fixed.toml"
expect typo_fixed 13 ramp_tim ''

printf '%s' "$base" | sed 's/master_seed = 1/master_seed = "one"/' >"$WORK/type.toml"
expect type 2 campaign.master_seed one

printf '%s[grid]\n"loading.ramp_time" = "10us"\n' "$base" >"$WORK/grid_type.toml"
expect grid_type 13 grid.loading.ramp_time 10us

printf '%s[material]\npoisson_ratio = 0.5\n' "$base" >"$WORK/nu.toml"
expect nu 13 material.poisson_ratio 0.5

printf '%s[grid]\n"material.poisson_ratio" = [0.2, 0.55]\n' "$base" >"$WORK/nu_grid.toml"
expect nu_grid 13 material.poisson_ratio 0.55

printf '%s[grid]\n"loading.ramp_time" = ["10us", "-1ms"]\n' "$base" >"$WORK/negative_time.toml"
expect negative_time 13 loading.ramp_time -1ms

printf '%s' "$base" | sed 's/end_time = "20us"/end_time = "-20us"/' >"$WORK/negative_end.toml"
expect negative_end 11 numerics.end_time -20us

printf '%s[grid]\n"loading.ramp_time" = []\n' "$base" >"$WORK/empty_grid.toml"
expect empty_grid 13 grid.loading.ramp_time '[]'

printf '%s[linked.ramp]\n"loading.ramp_time" = ["10us", "1ms"]\n"numerics.end_time" = ["1ms"]\n' "$base" >"$WORK/linked_length.toml"
expect linked_length 14 linked.ramp.numerics.end_time '[1ms]'

printf '%squasi_static_start = "sometimes"\n' "$base" >"$WORK/qs_mode.toml"
expect qs_mode 12 numerics.quasi_static_start sometimes

printf '%squasi_static_stress = "p3"\n' "$base" >"$WORK/qs_stress.toml"
expect qs_stress 12 numerics.quasi_static_stress p3

printf '%squasi_static_lag = "half"\n' "$base" >"$WORK/qs_lag.toml"
expect qs_lag 12 numerics.quasi_static_lag half

printf '%sstop_when_quiet = "-1ms"\n' "$base" >"$WORK/quiet_negative.toml"
expect quiet_negative 12 numerics.stop_when_quiet -1ms

printf '%squiet_jump = "sometimes"\n' "$base" >"$WORK/jump_mode.toml"
expect jump_mode 12 numerics.quiet_jump sometimes

# The jump and the energy audit exclude each other (the audit covers solved tents only).
printf '%squiet_jump = "on"\nenergy_audit = true\n' "$base" >"$WORK/jump_audit.toml"
expect jump_audit 12 numerics.quiet_jump on

printf '%s[sample."loading.peak_pressure"]\ndistribution = "gaussian"\nmean = "40MPa"\n' "$base" >"$WORK/bad_distribution.toml"
expect bad_distribution 13 sample.loading.peak_pressure.distribution gaussian

printf '%s[sample."loading.peak_pressure"]\ndistribution = "uniform"\nlow = "40MPa"\nhigh = "40 furlongs"\n' "$base" >"$WORK/bad_parameter.toml"
expect bad_parameter 15 sample.loading.peak_pressure.high '40 furlongs'

printf '%s[sample."material.poisson_ratio"]\ndistribution = "uniform"\nlow = 0.5\nhigh = 0.7\n' "$base" >"$WORK/sampled_nu.toml"
expect sampled_nu 12 sample.material.poisson_ratio ''

printf '%s[store]\nbulk = "everything"\n' "$base" >"$WORK/bulk.toml"
expect bulk 13 store.bulk everything

# A key written twice (quoted and dotted) is refused naming both lines.
printf '%s[grid]\n"loading.ramp_time" = ["10us"]\nloading.ramp_time = ["20us"]\n' "$base" >"$WORK/grid_twice.toml"
expect grid_twice 14 "grid_twice.toml:13); give it once" ''
printf '%s[sample."loading.peak_pressure"]\ndistribution = "uniform"\nlow = "30MPa"\nhigh = "40MPa"\n[sample.loading.peak_pressure]\ndistribution = "uniform"\nlow = "30MPa"\nhigh = "50MPa"\n' "$base" >"$WORK/sample_twice.toml"
expect sample_twice 16 "sample_twice.toml:12); give it once" ''

# Seed keys are derived: refused as grid factors as in fixed tables.
printf '%s[grid]\n"seeds.strength" = [1, 2]\n' "$base" >"$WORK/grid_seed.toml"
expect grid_seed 13 grid.seeds.strength ''

# Levels equal in value but written differently are one level given twice.
printf '%s[grid]\n"loading.ramp_time" = ["10us", "0.00001"]\n' "$base" >"$WORK/equal_levels.toml"
expect equal_levels 13 "equal to '10us'" 0.00001
printf '%s[grid]\n"numerics.order" = [1, 2, 1]\n' "$base" >"$WORK/repeated_level.toml"
expect repeated_level 13 "level given twice" 1

# A changed spec against an existing store is refused (exit 2) unless --new,
# and --new moves the old store aside instead of deleting it.
printf '%s' "$base" >"$WORK/first.toml"
"$SDGFRAC" campaign "$WORK/first.toml" --store "$WORK/kept" --quiet >/dev/null 2>&1 || { echo "FAIL: first campaign did not run"; fail=1; }
printf '%s[loading]\nramp_time = "1ms"\n' "$base" >"$WORK/changed.toml"
"$SDGFRAC" campaign "$WORK/changed.toml" --store "$WORK/kept" --quiet >/dev/null 2>"$WORK/err"
rc=$?
if [ $rc -ne 2 ] || ! grep -q -- "--new" "$WORK/err" || [ "$(wc -l <"$WORK/err")" -ne 1 ]; then
  echo "FAIL changed spec: exit $rc: $(cat "$WORK/err")"; fail=1
else
  echo "ok   changed spec refused: $(cat "$WORK/err")"
fi
"$SDGFRAC" campaign "$WORK/changed.toml" --store "$WORK/kept" --new --quiet >/dev/null 2>&1 || { echo "FAIL: --new did not run"; fail=1; }
old=$(ls -d "$WORK"/kept/previous-* 2>/dev/null | head -1)
if [ -z "$old" ] || [ ! -f "$old/campaign.sqlite" ]; then echo "FAIL --new: old store not moved aside"; fail=1;
else echo "ok   --new moved the old store to $(basename "$old")"; fi

# A non-empty directory without a store is refused.
mkdir -p "$WORK/notastore" && echo x >"$WORK/notastore/file"
"$SDGFRAC" campaign "$WORK/first.toml" --store "$WORK/notastore" --quiet >/dev/null 2>"$WORK/err"
rc=$?
if [ $rc -ne 2 ]; then echo "FAIL non-empty dir: exit $rc"; fail=1; else echo "ok   non-empty dir refused: $(cat "$WORK/err")"; fi

# status / rerun of something that is not a store.
"$SDGFRAC" status "$WORK/nothing" >/dev/null 2>"$WORK/err"; rc=$?
if [ $rc -ne 2 ]; then echo "FAIL status of a non-store: exit $rc"; fail=1; else echo "ok   status of a non-store: $(cat "$WORK/err")"; fi
"$SDGFRAC" rerun "$WORK/kept" --realisation 999 >/dev/null 2>"$WORK/err"; rc=$?
if [ $rc -ne 2 ]; then echo "FAIL rerun of a missing id: exit $rc"; fail=1; else echo "ok   rerun of a missing id: $(cat "$WORK/err")"; fi

exit $fail
