#!/usr/bin/env bash
# scripts/check_layering.sh passes on the tree, and fails (naming the file)
# on a copy of the engine's folders where a lower layer includes a header of
# a layer above it, or of the driver.
set -u
src="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

bash "$src/scripts/check_layering.sh" "$src" || fail "the tree breaks the layering"

mkdir -p "$tmp/scripts"
cp "$src/scripts/check_layering.sh" "$tmp/scripts/"
cp -r "$src/engine" "$src/include" "$tmp/"
bash "$tmp/scripts/check_layering.sh" "$tmp" > /dev/null || fail "the copy breaks the layering"

check_violation() {  # file, include line
  local file="$1" line="$2"
  cp "$tmp/$file" "$tmp/$file.orig"
  printf '%s\n' "$line" >> "$tmp/$file"
  bash "$tmp/scripts/check_layering.sh" "$tmp" > /dev/null 2> "$tmp/err.txt" && fail "missed '$line' in $file"
  grep -q "$file" "$tmp/err.txt" || fail "message does not name $file: $(cat "$tmp/err.txt")"
  mv "$tmp/$file.orig" "$tmp/$file"
}
check_violation include/sdgfrac/sdg/elastic_state.hpp '#include "sdgfrac/engine/realisation_spec.hpp"'
check_violation include/sdgfrac/sdg/front.hpp '#include "sdgfrac/fracture/damage.hpp"'
check_violation engine/fracture/damage.cpp '#include "sdgfrac/engine/realisation.hpp"'
check_violation engine/mesh/mesh_topology.cpp '#include "sdgfrac/sdg/tent.hpp"'
check_violation include/sdgfrac/common/errors.hpp '#include "sdgfrac/io/xdmf.hpp"'
check_violation engine/statics/static_load.cpp '#include "sdgfrac/store/store.hpp"'
check_violation engine/engine/stop_rules.cpp '#include "sdgfrac/campaign/seeds.hpp"'
check_violation engine/sdg/front.cpp '#include <sdgfrac/version.hpp>'
echo "layering check: passes on the tree, catches 8 planted violations"
