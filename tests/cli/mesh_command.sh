#!/usr/bin/env bash
# sdgfrac mesh: writes HDF5 + XDMF; bad input gives one line and exit status 2.
set -u
exe="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$exe" mesh --set mesh.h_min=0.02 --set mesh.h_max=0.15 --out "$tmp/m/mesh.h5" > "$tmp/out.txt" || fail "mesh run failed"
[ -s "$tmp/m/mesh.h5" ] || fail "no mesh.h5"
[ -s "$tmp/m/mesh.xdmf" ] || fail "no mesh.xdmf"
grep -q 'TopologyType="Triangle"' "$tmp/m/mesh.xdmf" || fail "xdmf lacks the triangle grid"
grep -q "triangles" "$tmp/out.txt" || fail "no summary"

expect_bad() {  # expected key, then arguments
  local key="$1"; shift
  "$exe" mesh "$@" --out "$tmp/bad.h5" > "$tmp/o.txt" 2> "$tmp/e.txt"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "exit $rc (want 2) for $*"
  [ "$(wc -l < "$tmp/e.txt")" -eq 1 ] || fail "not one line for $*: $(cat "$tmp/e.txt")"
  grep -q "$key" "$tmp/e.txt" || fail "message does not name $key: $(cat "$tmp/e.txt")"
  [ ! -e "$tmp/bad.h5" ] || fail "wrote output despite bad input"
}
expect_bad geometry.wellbore_radius --set geometry.wellbore_radius=0
expect_bad geometry.wellbore_radius --set geometry.wellbore_radius=-0.1
expect_bad geometry.perforation_length --set geometry.perforation_length=0.9
expect_bad geometry.perforation_count --set geometry.perforation_count=40
expect_bad mesh.h_min --set mesh.h_min=0.2 --set mesh.h_max=0.1
expect_bad mesh.h_min --set mesh.h_min=abc
printf '[mesh]\nh_min = "ten"\n' > "$tmp/bad.toml"
expect_bad "bad.toml:2" "$tmp/bad.toml"
echo "mesh command: all checks passed"
