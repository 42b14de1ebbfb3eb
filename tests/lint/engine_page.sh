#!/usr/bin/env bash
# docs/engine.md quotes examples/one_realisation.cpp: its first ```cpp block
# must equal the lines between the program's "// [page]" and "// [page end]"
# markers, less their two-space indent.
set -u
src="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed -n '/^  \/\/ \[page\]$/,/^  \/\/ \[page end\]$/p' "$src/examples/one_realisation.cpp" | sed '1d;$d' |
  sed -E 's/^  //' > "$tmp/program.txt"
awk '/^```cpp$/ && !done {inside = 1; next} inside && /^```$/ {inside = 0; done = 1} inside' "$src/docs/engine.md" \
  > "$tmp/doc.txt"
[ -s "$tmp/program.txt" ] || { echo "FAIL: no [page] block in examples/one_realisation.cpp"; exit 1; }
if ! diff -u "$tmp/program.txt" "$tmp/doc.txt"; then
  echo "FAIL: docs/engine.md's code block differs from examples/one_realisation.cpp (copy the [page] lines)"
  exit 1
fi
echo "engine page: docs/engine.md quotes examples/one_realisation.cpp ($(wc -l < "$tmp/program.txt") lines)"
