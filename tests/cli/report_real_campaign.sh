# A tiny real campaign (2 ramp times x 2 nucleation models x 2 realisations,
# coarse mesh, 20 us) reported while it runs and after it finished: the
# report of the running store says what is still queued / running, the final
# tables agree with direct SQL queries on the store, every figure is written
# and (when Chromium is installed) every figure loads in the page.
# Usage: bash report_real_campaign.sh <path-to-sdgfrac> <source-dir>
set -euo pipefail
sdgfrac=$1
source_dir=$2
. "$source_dir/tests/cli/campaign_common.sh"
python=$(plotting_python)
work=$(mktemp -d)
campaign_pid=""
cleanup() {
  if [ -n "$campaign_pid" ]; then kill "$campaign_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

cat > "$work/tiny.toml" <<'EOF'
[campaign]
name = "tiny"
master_seed = 7
realisations_per_point = 2

[grid]
"loading.ramp_time" = ["10us", "100us"]
"nucleation.model" = ["deterministic", "weibull"]

[store]
bulk = "cracks"

[mesh]
h_min = "0.07m"
h_max = "0.3m"

[numerics]
order = 1
end_time = "20us"
EOF
store="$work/store"

# Report while the campaign runs (one worker): once the first realisation is done.
"$sdgfrac" campaign "$work/tiny.toml" --store "$store" --workers 1 --quiet > "$work/campaign.txt" 2>&1 &
campaign_pid=$!
done_count() {
  "$python" - "$store/campaign.sqlite" <<'EOF' 2>/dev/null || echo 0
import sqlite3, sys
db = sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True)
print(db.execute("SELECT COUNT(*) FROM realisations WHERE status = 'done'").fetchone()[0])
EOF
}
for _ in $(seq 1 600); do
  if [ -f "$store/campaign.sqlite" ] && [ "$(done_count)" -ge 1 ]; then break; fi
  if ! kill -0 "$campaign_pid" 2>/dev/null; then break; fi
  sleep 0.5
done
if kill -0 "$campaign_pid" 2>/dev/null; then
  "$sdgfrac" report "$store" --out "$work/during" --no-figures > "$work/during.txt"
  grep -q 'queued or running' "$work/during.txt" || { echo "report of a running campaign should say what is unfinished" >&2; cat "$work/during.txt" >&2; exit 1; }
  echo "report while the campaign ran: ok"
else
  echo "note: the campaign finished before a report could be made while it ran" >&2
fi
wait "$campaign_pid"
campaign_pid=""

# After it finished: tables agree with SQL; the full report prints its path last.
"$sdgfrac" report "$store" --gallery 4 > "$work/report.txt"
cat "$work/report.txt"
"$python" "$source_dir/tests/analysis/check_report_tables.py" "$store" "$store/report"
grep -q ' 8/8 realisations done, 0 failed' "$work/report.txt"
last=$(tail -n 1 "$work/report.txt")
[ "$last" = "report: $store/report/index.html" ] || { echo "last line should be the report path, got: $last" >&2; exit 1; }
for figure in activation_vs_ramp perforation_activation active_count_bars distributions perforation_lengths \
              convergence gallery energy; do
  test -s "$store/report/figures/$figure.png" || { echo "missing figure $figure.png" >&2; exit 1; }
done
grep -q 'Deterministic vs stochastic nucleation: <code>nucleation.model</code>' "$store/report/index.html"

if [ -x /usr/bin/chromium ]; then
  profile="$work/profile"
  mkdir -p "$profile"
  dom=$(timeout 180 /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync --user-data-dir="$profile" \
        --virtual-time-budget=10000 --dump-dom "file://$store/report/index.html" 2>/dev/null)
  images=$(grep -o '<img ' "$store/report/index.html" | wc -l)
  # A here-string, not `echo | grep -q`: under pipefail grep -q's early exit
  # can kill echo with SIGPIPE on a large DOM and fail a passing check.
  grep -q "<title>figures-ok $images/$images</title>" <<< "$dom" || {
    echo "not every figure loaded in Chromium: $(grep -o '<title>[^<]*</title>' <<< "$dom")" >&2; exit 1; }
else
  echo "skipping the browser check: /usr/bin/chromium is absent" >&2
fi
echo "report of a real campaign: ok"
