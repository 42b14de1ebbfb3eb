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


files=()
for layer in "${layers[@]}"; do
  for dir in "engine/$layer" "include/sdgfrac/$layer"; do
    [ -d "$dir" ] || continue
    while IFS= read -r file; do files+=("$file"); done < <(find "$dir" -type f \( -name '*.hpp' -o -name '*.cpp' \) | sort)
  done
done
[ "${#files[@]}" -gt 0 ] || { echo "layering: no engine files found under $PWD" >&2; exit 1; }
# One pass over every file (a subprocess per include line took minutes on a
# loaded machine): the file's layer is its folder under engine/ or
# include/sdgfrac/; sdgfrac/version.hpp (generated) and the driver's folders
# rank above the engine.
status=0
awk -v order="${layers[*]}" '
  BEGIN { n = split(order, names, " "); for (i = 1; i <= n; ++i) rank[names[i]] = i - 1 }
  function rank_of(name) { return (name in rank) ? rank[name] : 99 }
  FNR == 1 { split(FILENAME, part, "/"); layer = (part[1] == "include") ? part[3] : part[2] }
  /^#include [<"]sdgfrac\// {
    target = $0
    sub(/^#include [<"]sdgfrac\//, "", target)
    if (target ~ /^[^\/">]+\.hpp/) target = "version"
    else sub(/\/.*/, "", target)
    if (rank_of(target) > rank_of(layer)) {
      printf "layering: %s:%d (%s) includes a header of \x27%s\x27, a layer above it\n", FILENAME, FNR, layer, target > "/dev/stderr"
      bad = 1
    }
  }
  END { exit bad }
' "${files[@]}" || status=1
[ "$status" -eq 0 ] && echo "layering: ${#files[@]} files of ${layers[*]} include only their layer and those below"
exit "$status"
