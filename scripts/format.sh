#!/usr/bin/env bash
# Formats the C++ sources of the tree with .clang-format (clang-format 14 or
# newer; SDGFRAC_CLANG_FORMAT picks the binary).
# Usage: scripts/format.sh            format every tracked .cpp / .hpp in place
#        scripts/format.sh --check    list the files that would change (exit 1 if any)
#        scripts/format.sh FILE...    format only these
set -euo pipefail
cd "$(dirname "$0")/.."
fmt="${SDGFRAC_CLANG_FORMAT:-$(command -v clang-format || command -v clang-format-14 || true)}"
[ -n "$fmt" ] || { echo "format: clang-format not found (apt-get install clang-format)" >&2; exit 2; }
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
if [ $# -gt 0 ]; then files=("$@"); else mapfile -t files < <(git ls-files '*.cpp' '*.hpp'); fi
if [ "$check" -eq 1 ]; then
  status=0
  for f in "${files[@]}"; do
    if ! "$fmt" --style=file "$f" | cmp -s - "$f"; then echo "$f"; status=1; fi
  done
  exit "$status"
fi
"$fmt" --style=file -i "${files[@]}"
