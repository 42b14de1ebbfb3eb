#!/usr/bin/env bash
# The engine's layers may include only their own headers and those of the
# layers below them (docs/design.md, "Layers"). The order, lowest first:
#
#   common < io < mesh < sdg < fracture < statics < engine
#
# A file of layer L is engine/L/*.{hpp,cpp} or include/sdgfrac/L/*.hpp; an
# include "sdgfrac/M/..." in it must have rank(M) <= rank(L). The driver's
# folders (spec, store, campaign, analysis, cli) and the generated
# sdgfrac/version.hpp are above the engine: no engine file may include them.
# Sources live in engine/L (the io sources in engine/io, the engine layer's in engine/engine).
# Usage: scripts/check_layering.sh [source dir]   (exit 1 on a violation)
set -euo pipefail
root="${1:-$(dirname "$0")/..}"
cd "$root"
layers=(common io mesh sdg fracture statics engine)

rank_of() {  # rank of a layer name, or 99 for anything above the engine
  local i
  for i in "${!layers[@]}"; do
    [ "${layers[$i]}" = "$1" ] && { echo "$i"; return; }
  done
  echo 99
}

status=0
checked=0
for layer in "${layers[@]}"; do
  own=$(rank_of "$layer")
  src_dir="engine/$layer"
  for dir in "$src_dir" "include/sdgfrac/$layer"; do
    [ -d "$dir" ] || continue
    while IFS= read -r file; do
      checked=$((checked + 1))
      while IFS= read -r line; do
        target=$(sed -E 's|^[0-9]+:#include [<"]sdgfrac/([^"/>]+)/?.*|\1|' <<<"$line")
        case "$target" in *.hpp) target=version ;; esac  # sdgfrac/version.hpp (generated)
        if [ "$(rank_of "$target")" -gt "$own" ]; then
          echo "layering: $file:${line%%:*} ($layer) includes a header of '$target', a layer above it" >&2
          status=1
        fi
      done < <(grep -nE '^#include [<"]sdgfrac/' "$file" || true)
    done < <(find "$dir" -type f \( -name '*.hpp' -o -name '*.cpp' \) | sort)
  done
done
[ "$checked" -gt 0 ] || { echo "layering: no engine files found under $PWD" >&2; exit 1; }
[ "$status" -eq 0 ] && echo "layering: $checked files of ${layers[*]} include only their layer and those below"
exit "$status"
