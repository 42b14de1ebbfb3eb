#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy: a few bug-finding checks, warnings are errors)
# on C++ sources, with the compile commands of ./build (configure it first:
# scripts/build.sh or cmake -S . -B build).
# Usage: scripts/tidy.sh               the .cpp files changed against main (git merge-base;
#                                       on main itself: those of the last commit)
#        scripts/tidy.sh --all         every .cpp of engine/, driver/, tests/, tools/, bench/, examples/
#        scripts/tidy.sh FILE...       these files
# A file takes about 5 s (Eigen and CGAL headers): the whole tree (140
# files) about 12 min on one core, so CI checks the changed files only.
set -euo pipefail
cd "$(dirname "$0")/.."
tidy="${SDGFRAC_CLANG_TIDY:-$(command -v clang-tidy || command -v clang-tidy-14 || true)}"
[ -n "$tidy" ] || { echo "tidy: clang-tidy not found (apt-get install clang-tidy)" >&2; exit 2; }
[ -f build/compile_commands.json ] || { echo "tidy: no build/compile_commands.json (configure ./build first)" >&2; exit 2; }
dirs=(engine driver tests tools bench examples analysis)
if [ "${1:-}" = "--all" ]; then
  mapfile -t files < <(git ls-files "${dirs[@]/%//*.cpp}")
elif [ $# -gt 0 ]; then
  files=("$@")
else
  base=$(git merge-base HEAD "${SDGFRAC_TIDY_BASE:-main}" 2>/dev/null || true)
  [ "$base" = "$(git rev-parse HEAD)" ] && base=$(git rev-parse -q --verify HEAD~1 || true)
  [ -n "$base" ] || { echo "tidy: nothing to compare with (no ${SDGFRAC_TIDY_BASE:-main}, no parent); pass files or --all"; exit 0; }
  mapfile -t files < <(git diff --name-only --diff-filter=AMR "$base" -- "${dirs[@]/%//*.cpp}")
fi
# Only sources the build knows (a file of a target not configured has no compile command).
known=()
for f in "${files[@]}"; do
  grep -q "\"file\": \"[^\"]*/$f\"" build/compile_commands.json && known+=("$f")
done
[ ${#known[@]} -gt 0 ] || { echo "tidy: no files to check"; exit 0; }
echo "tidy: ${#known[@]} files"
status=0
for f in "${known[@]}"; do
  # (GCC-only warning flags in the compile commands are not clang's business)
  "$tidy" -p build --quiet --extra-arg=-Wno-unknown-warning-option "$f" 2> >(grep -v 'warnings generated' >&2) || status=1
done
exit "$status"
