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
printf '[numerics]\norder = 4294967297\n' >"$WORK/order.toml"
refuse order_toml "order.toml:2" -- mesh "$WORK/order.toml" --out "$WORK/never.h5"
[ ! -e "$WORK/never.h5" ] || { echo "FAIL: a refused command wrote output"; fail=1; }

exit $fail
