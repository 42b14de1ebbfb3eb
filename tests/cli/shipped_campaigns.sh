#!/usr/bin/env bash
# Every campaign file the repository ships (campaigns/, its subfolders) is a
# valid spec: `sdgfrac spec FILE` expands its design points without error, and
# a design point it lists names only keys of the realisation spec. A file with
# a typo or a stale key fails here instead of in a user's first run.
# Usage: shipped_campaigns.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
fail=0
count=0
while IFS= read -r -d '' file; do
  count=$((count + 1))
  if ! out=$("$SDGFRAC" spec "$file" 2>&1 >/dev/null); then
    echo "FAIL: ${file#"$SRC"/}: $out"
    fail=1
  elif ! "$SDGFRAC" spec "$file" | grep -q '^\[\[design_point\]\]'; then
    echo "FAIL: ${file#"$SRC"/}: no design point listed"
    fail=1
  else
    echo "ok   ${file#"$SRC"/}"
  fi
done < <(find "$SRC/campaigns" -name '*.toml' -print0 | sort -z)
[ "$count" -gt 0 ] || { echo "FAIL: no campaign files found under campaigns/"; fail=1; }
# The check can fail: a copy of a shipped file with a misspelt key is refused.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed 's/^ramp_time = /ramp_tyme = /' "$SRC/campaigns/validation/slow-rates-100ms.toml" > "$tmp/typo.toml"
if "$SDGFRAC" spec "$tmp/typo.toml" > /dev/null 2>&1; then echo "FAIL: a misspelt key was accepted"; fail=1;
else echo "ok   a misspelt key is refused"; fi
exit $fail
