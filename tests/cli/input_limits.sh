#!/usr/bin/env bash
# Input that used to be silently wrong or crash: every case must be refused
# with exit status 2 and one line naming the key (and, where given, the file
# line). Usage: input_limits.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
fail=0

# refuse <name> <text the line must hold> -- <sdgfrac arguments...>
refuse() {
  local name=$1 want=$2
  shift 3
  "$SDGFRAC" "$@" >"$WORK/out" 2>"$WORK/err"
  local rc=$?
  local msg
  msg=$(cat "$WORK/err")
  if [ $rc -ne 2 ]; then echo "FAIL $name: exit $rc, expected 2: $msg"; fail=1; return; fi
  if [ "$(wc -l <"$WORK/err")" -ne 1 ]; then echo "FAIL $name: not one line: $msg"; fail=1; return; fi
  case "$msg" in *"$want"*) ;; *) echo "FAIL $name: no '$want' in: $msg"; fail=1; return ;; esac
  echo "ok   $name: $msg"
}

mesh() { echo mesh --out "$WORK/never.h5" "$@"; }

# --- integer keys: range-checked before they are stored (no 32-bit wrap) ---
refuse order_wraps "numerics.order = '4294967297'" -- $(mesh --set numerics.order=4294967297)
refuse perforations_wrap "geometry.perforation_count = '4294967297'" -- $(mesh --set geometry.perforation_count=4294967297)
refuse threads_wrap "numerics.threads = '4294967296'" -- $(mesh --set numerics.threads=4294967296)
refuse order_64bit "outside the 64-bit integer range" -- $(mesh --set numerics.order=99999999999999999999)
refuse seed_negative "seeds.strength = '-1'" -- $(mesh --set seeds.strength=-1)
refuse seed_2_64 "outside the 64-bit integer range" -- $(mesh --set seeds.strength=18446744073709551616)
# A campaign's derived seeds fill the unsigned 64-bit range (seeds_json); they must be accepted.
if "$SDGFRAC" mesh --set seeds.mesh=18446744073709551615 --out "$WORK/big_seed.h5" >/dev/null 2>"$WORK/err"; then
  echo "ok   seeds.mesh = 2^64 - 1 accepted"
else echo "FAIL big_seed: $(cat "$WORK/err")"; fail=1; fi
printf '[numerics]\norder = 4294967297\n' >"$WORK/order.toml"
refuse order_toml "order.toml:2" -- mesh "$WORK/order.toml" --out "$WORK/never.h5"
[ ! -e "$WORK/never.h5" ] || { echo "FAIL: a refused command wrote output"; fail=1; }

# --- unit arithmetic: non-finite and subnormal results refused at parse time, naming the key ---
refuse subnormal "loading.ramp_time = '1e-310s'" -- $(mesh --set loading.ramp_time=1e-310s)
refuse overflow_unit "numerics.end_time = '1e308h'" -- $(mesh --set numerics.end_time=1e308h)
refuse overflow_stress "material.youngs_modulus = '1e308GPa'" -- $(mesh --set material.youngs_modulus=1e308GPa)
refuse huge_number "material.youngs_modulus = '1e300'" -- $(mesh --set material.youngs_modulus=1e300)
refuse tiny_interval "output.energy_interval = '5e-324'" -- $(mesh --set output.energy_interval=5e-324)
printf '[numerics]\nend_time = "1e308h"\n' >"$WORK/overflow.toml"
refuse overflow_toml "overflow.toml:2: numerics.end_time" -- mesh "$WORK/overflow.toml" --out "$WORK/never.h5"

# --- angles bounded; geometry magnitudes checked against each other before meshing ---
refuse angle_huge "geometry.perforation_angle = '18446744073709551616'" -- $(mesh --set geometry.perforation_angle=18446744073709551616)
refuse angle_deg "geometry.perforation_angle = '400deg'" -- $(mesh --set geometry.perforation_angle=400deg)
refuse domain_1e308 "geometry.domain_size = '1e308'" -- $(mesh --set geometry.domain_size=1e308)
refuse domain_1000m "the mesh would have about" -- $(mesh --set geometry.domain_size=1000m)
refuse radius_tiny "geometry.wellbore_radius" -- $(mesh --set geometry.wellbore_radius=1e-9 --set mesh.h_min=1e-10)
refuse end_time_layers "tent layers" -- $(mesh --set numerics.end_time=1e6s)
refuse flat_fronts "flat fronts (numerics.end_time / output.energy_interval)" -- $(mesh --set output.energy_interval=1e-12)
# --- the adaptive mesh's keys (docs/adaptivity.md) ---
refuse adaptive_margin "numerics.adaptive_margin = '2'" -- $(mesh --set numerics.adaptive_margin=2)
refuse adaptive_rate "numerics.adaptive_rate = '0'" -- $(mesh --set numerics.adaptive_rate=0)
refuse adaptive_rings "numerics.adaptive_rings = '0'" -- $(mesh --set numerics.adaptive_rings=0)
refuse adaptive_band "numerics.adaptive_band = '-1'" -- $(mesh --set numerics.adaptive_band=-1)
refuse adaptive_interval "numerics.adaptive_interval" -- $(mesh --set numerics.adaptive_mesh=true --set numerics.adaptive_interval=1e-12)
refuse adaptive_with_jump "cannot be used with numerics.quiet_jump" -- $(mesh --set numerics.adaptive_mesh=true --set numerics.quiet_jump=on)

# --- messages stay on one line: control characters escaped ---
refuse newline_set 'loading.ramp_time = '"'"'10\nus'"'" -- $(mesh) --set "loading.ramp_time=10
us"
printf '[loading]\nramp_time = "10\\u0000us"\n' >"$WORK/nul.toml"
refuse nul_string 'ramp_time = '"'"'10\x00us'"'" -- mesh "$WORK/nul.toml" --out "$WORK/never.h5"
printf '[campaign]\nmaster_seed = 1\nrealisations_per_point = 1\n[campaign.extra]\na = 1\nb = 2\n' >"$WORK/inline.toml"
refuse unknown_table "inline.toml:4: campaign.extra" -- campaign "$WORK/inline.toml" --store "$WORK/store-inline" --quiet

# --- the largest campaign: design points counted in 64 bits, refused above the documented maximum ---
levels() {  # levels <n> <unit>: n distinct levels
  local out="" k
  for ((k = 1; k <= $1; ++k)); do out+="${out:+, }\"$k$2\""; done
  echo "[$out]"
}
{
  printf '[campaign]\nmaster_seed = 1\nrealisations_per_point = 1\n[grid]\n'
  printf '"loading.ramp_time" = %s\n' "$(levels 2048 us)"
  printf '"loading.peak_pressure" = %s\n' "$(levels 2048 MPa)"
  printf '"damage.relaxation_time" = %s\n' "$(levels 1024 us)"
} >"$WORK/huge.toml"
refuse huge_grid "4294967296 design points" -- campaign "$WORK/huge.toml" --store "$WORK/store-huge" --quiet
[ ! -e "$WORK/store-huge" ] || { echo "FAIL huge_grid: the store directory was created"; fail=1; }

exit $fail
