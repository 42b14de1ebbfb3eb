#!/usr/bin/env bash
# Store hygiene and faults: nothing written before the input is checked,
# half-made stores cleaned by the same command, damaged databases refused
# with exit 2, read-only stores readable, a killed report takes its child
# along, a full disk ends with a one-line error and a store that resumes.
# The tmpfs parts need root (mount); without it they are skipped with a message.
# Usage: store_faults.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
. "$2/tests/cli/campaign_common.sh"
campaign_scratch
MOUNTS=()
cleanup() {
  for m in "${MOUNTS[@]}"; do umount "$m" 2>/dev/null; done
  rm -rf "$WORK"
}
trap cleanup EXIT

cat >"$WORK/tiny.toml" <<'TOML'
[campaign]
master_seed = 7
realisations_per_point = 2
[store]
bulk = "cracks"
[mesh]
h_min = "0.05m"
h_max = "0.3m"
[numerics]
end_time = "20us"
TOML

# expect_refused <name> <text> -- <sdgfrac arguments>: exit 2, one line holding <text>.
expect_refused() {
  local name=$1 want=$2
  shift 3
  "$SDGFRAC" "$@" >"$WORK/out" 2>"$WORK/err"
  local rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <"$WORK/err")" -ne 1 ] || ! grep -q -- "$want" "$WORK/err"; then
    echo "FAIL $name: exit $rc (want 2, one line with '$want'): $(cat "$WORK/err")"; fail=1; return 1
  fi
  echo "ok   $name: $(cat "$WORK/err")"
}

# --- validate everything before touching the disk ---
expect_refused workers_zero "needs >= 1" -- campaign "$WORK/tiny.toml" --store "$WORK/w0" --workers 0 --quiet
[ ! -e "$WORK/w0" ] || { echo "FAIL workers_zero: the store directory was created"; fail=1; }
mkdir -p "$WORK/other" && echo x >"$WORK/other/notes.txt"
expect_refused not_a_store "holds no campaign store" -- campaign "$WORK/tiny.toml" --store "$WORK/other" --quiet
[ "$(ls "$WORK/other")" = notes.txt ] || { echo "FAIL not_a_store: left $(ls "$WORK/other")"; fail=1; }

# --- the same command cleans up its own half-made store (a kill during creation) ---
mkdir -p "$WORK/half/bulk" && echo garbage >"$WORK/half/campaign.sqlite.creating" && : >"$WORK/half/campaign.lock"
if "$SDGFRAC" campaign "$WORK/tiny.toml" --store "$WORK/half" --quiet >/dev/null 2>"$WORK/err" &&
   [ ! -e "$WORK/half/campaign.sqlite.creating" ] && [ "$(count_where "$WORK/half" done)" = 2 ]; then
  echo "ok   half-made store completed by the same command"
else
  echo "FAIL half-made store: $(cat "$WORK/err"); $(ls "$WORK/half")"; fail=1
fi

# --- a damaged database: exit 2 with what is wrong, for every command ---
cp -r "$WORK/half" "$WORK/header" && rm -f "$WORK/header/campaign.lock"
printf 'this is no sqlite' | dd of="$WORK/header/campaign.sqlite" conv=notrunc 2>/dev/null
expect_refused damaged_header "damaged" -- status "$WORK/header"
expect_refused damaged_header_resume "damaged" -- campaign "$WORK/tiny.toml" --store "$WORK/header" --quiet
expect_refused damaged_header_report "damaged" -- report "$WORK/header" --no-figures --out "$WORK/r0"
cp -r "$WORK/half" "$WORK/pages" && rm -f "$WORK/pages/campaign.lock"
pages=$(( $(stat -c %s "$WORK/pages/campaign.sqlite") / 4096 ))
for ((p = 2; p < pages; ++p)); do  # every page but the schema: b-tree pages full of 0x55
  head -c 4096 /dev/zero | tr '\0' 'U' | dd of="$WORK/pages/campaign.sqlite" bs=4096 seek=$p conv=notrunc 2>/dev/null
done
expect_refused damaged_pages "damaged" -- status "$WORK/pages"
expect_refused damaged_pages_report "damaged" -- report "$WORK/pages" --no-figures --out "$WORK/r1"

# --- a killed report takes its child along (a stand-in child that waits) ---
cat >"$WORK/slow-python" <<SH
#!/bin/sh
echo \$\$ >"$WORK/child.pid"
exec sleep 300
SH
chmod +x "$WORK/slow-python"
SDGFRAC_PYTHON="$WORK/slow-python" "$SDGFRAC" report "$WORK/half" --out "$WORK/r2" >/dev/null 2>&1 &
parent=$!
i=0
while [ ! -s "$WORK/child.pid" ] && [ $i -lt 600 ] && kill -0 "$parent" 2>/dev/null; do sleep 0.1; i=$((i + 1)); done
if [ ! -s "$WORK/child.pid" ]; then
  echo "FAIL killed report: the child never started"; fail=1; kill "$parent" 2>/dev/null
else
  child=$(cat "$WORK/child.pid")
  kill -TERM "$parent"
  wait "$parent"; rc=$?
  i=0
  while kill -0 "$child" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
  if kill -0 "$child" 2>/dev/null; then echo "FAIL killed report: child $child still runs"; fail=1; kill "$child"
  else echo "ok   killed report (exit $rc): its child is gone too"; fi
fi

# --- read-only file system and full disk: a small tmpfs ---
mkdir -p "$WORK/ro" "$WORK/full"
if ! mount -t tmpfs -o size=4m tmpfs "$WORK/ro" 2>/dev/null; then
  echo "skipped: read-only store and full disk need root to mount a tmpfs"
  exit $fail
fi
MOUNTS+=("$WORK/ro")
cp -r "$WORK/half" "$WORK/ro/store" && rm -f "$WORK/ro/store/campaign.lock"
mount -o remount,ro "$WORK/ro"
if "$SDGFRAC" status "$WORK/ro/store" >"$WORK/out" 2>"$WORK/err" && grep -q "2 done" "$WORK/out"; then
  echo "ok   status of a read-only store"
else echo "FAIL status of a read-only store: $(cat "$WORK/err")"; fail=1; fi
if "$SDGFRAC" rerun "$WORK/ro/store" --realisation 1 >"$WORK/out" 2>"$WORK/err" && grep -q MATCH "$WORK/out"; then
  echo "ok   rerun on a read-only store"
else echo "FAIL rerun on a read-only store: $(cat "$WORK/err")"; fail=1; fi
if "$SDGFRAC" report "$WORK/ro/store" --no-figures --out "$WORK/r3" >"$WORK/out" 2>"$WORK/err" && [ -d "$WORK/r3/tables" ]; then
  echo "ok   report of a read-only store"
else echo "FAIL report of a read-only store: $(cat "$WORK/err")"; fail=1; fi

# Full disk: leave less and less free space until a run fails after the store
# exists (while writing bulk files or rows); it must end with one line and a
# status below 128 (no crash), and the store must then resume to completion.
mount -t tmpfs -o size=4m tmpfs "$WORK/full" && MOUNTS+=("$WORK/full")
seen_creation=0 seen_run=0
for free in 24 60 100 140 180 220 260 300 340 380 420; do
  rm -rf "$WORK/full/"*
  avail=$(df -k --output=avail "$WORK/full" | tail -1)
  dd if=/dev/zero of="$WORK/full/filler" bs=1k count=$((avail - free)) 2>/dev/null
  "$SDGFRAC" campaign "$WORK/tiny.toml" --store "$WORK/full/s" --workers 1 --quiet >/dev/null 2>"$WORK/err"
  rc=$?
  [ $rc -eq 0 ] && break
  last=$(tail -1 "$WORK/err")
  if [ $rc -ge 128 ]; then echo "FAIL full disk ($free KiB free): exit $rc: $last"; fail=1; break; fi
  case "$last" in "sdgfrac: "*) ;; *) echo "FAIL full disk ($free KiB free): no error line: $last"; fail=1 ;; esac
  if [ -e "$WORK/full/s/campaign.sqlite" ]; then seen_run=1; else
    seen_creation=1
    ls "$WORK/full/s" 2>/dev/null | grep -q creating && { echo "FAIL full disk at creation left $(ls "$WORK/full/s")"; fail=1; }
  fi
  ls "$WORK/full/s/bulk" 2>/dev/null | grep -q partial && { echo "FAIL full disk left a .partial file"; fail=1; }
  rm -f "$WORK/full/filler"
  if "$SDGFRAC" campaign "$WORK/tiny.toml" --store "$WORK/full/s" --workers 1 --quiet >/dev/null 2>"$WORK/err2" &&
     [ "$(count_where "$WORK/full/s" done)" = 2 ]; then
    echo "ok   full disk ($free KiB free, exit $rc): $last; resumed to completion"
  else
    echo "FAIL full disk ($free KiB free): resume: $(cat "$WORK/err2")"; fail=1
  fi
done
[ $seen_creation = 1 ] || { echo "FAIL full disk: no failure during store creation seen"; fail=1; }
[ $seen_run = 1 ] || { echo "FAIL full disk: no failure after store creation seen"; fail=1; }
exit $fail
