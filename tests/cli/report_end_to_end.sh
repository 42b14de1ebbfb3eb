# `sdgfrac report` end to end on contract-layout stores built with SQL + h5py:
# the CSV tables agree with direct SQL queries on the store (Wilson and
# Clopper-Pearson), bad input exits 2 with one line, and the full report ends
# by printing the path of an HTML page that exists.
# Usage: bash report_end_to_end.sh <path-to-sdgfrac> <source-dir>
set -euo pipefail
sdgfrac=$1
source_dir=$2
. "$source_dir/tests/cli/campaign_common.sh"
python=$(plotting_python)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fixture="$source_dir/tests/analysis/make_fixture_store.py"
checker="$source_dir/tests/analysis/check_report_tables.py"

for variant in full broken single; do
  "$python" "$fixture" "$work/$variant" --variant "$variant" --per-point 7
  "$sdgfrac" report "$work/$variant" --out "$work/tables_$variant" --no-figures > "$work/summary_$variant.txt"
  "$python" "$checker" "$work/$variant" "$work/tables_$variant"
done
"$sdgfrac" report "$work/full" --out "$work/cp" --no-figures --clopper-pearson --half-width 0.1 > /dev/null
"$python" "$checker" "$work/full" "$work/cp" --half-width 0.1
grep -q ',clopper-pearson$' "$work/cp/tables/active_count.csv"

# The summary names failures and missing data.
grep -q 'failed (RunAborted: wall-time limit)' "$work/summary_broken.txt"
grep -q 'bulk HDF5 file missing' "$work/summary_broken.txt"
grep -q 'in_situ.anisotropy is absent' "$work/summary_broken.txt"

# Bad input: exit status 2 and one line naming the offending value.
expect_bad_input() {
  local status=0
  "$sdgfrac" "$@" > "$work/out.txt" 2> "$work/err.txt" || status=$?
  if [ "$status" -ne 2 ]; then
    echo "expected exit 2 from: sdgfrac $*, got $status" >&2
    cat "$work/err.txt" >&2
    exit 1
  fi
  [ "$(wc -l < "$work/err.txt")" -eq 1 ] || { echo "expected one error line from: sdgfrac $*" >&2; cat "$work/err.txt" >&2; exit 1; }
}
expect_bad_input report "$work/no_such_store"
mkdir -p "$work/empty_dir"
expect_bad_input report "$work/empty_dir"
grep -q 'campaign.sqlite' "$work/err.txt"
expect_bad_input report "$work/full" --half-width 0.7
grep -q 'half-width' "$work/err.txt"
expect_bad_input report "$work/full" --gallery -1
echo "not a database" > "$work/empty_dir/campaign.sqlite"
status=0
"$sdgfrac" report "$work/empty_dir" > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 2 ] || { echo "a corrupt campaign.sqlite should exit 2, got $status" >&2; cat "$work/err.txt" >&2; exit 1; }

# The full report (figures + HTML) into the default STORE/report; last line is its path.
"$sdgfrac" report "$work/broken" --gallery 2 > "$work/report_out.txt"
last=$(tail -n 1 "$work/report_out.txt")
case "$last" in
  "report: $work/broken/report/index.html") ;;
  *) echo "last line should be the report path, got: $last" >&2; exit 1 ;;
esac
test -s "$work/broken/report/index.html"
for figure in activation_vs_ramp active_count_bars distributions convergence gallery; do
  test -s "$work/broken/report/figures/$figure.png" || { echo "missing figure $figure.png" >&2; exit 1; }
done
grep -q 'What is missing' "$work/broken/report/index.html"
# Nothing finished yet (all queued, no metric rows) and optional tables dropped: still a report.
"$python" "$fixture" "$work/queued" --variant broken --per-point 2
"$python" -c "import sqlite3, sys; db = sqlite3.connect(sys.argv[1]); db.executescript(\"UPDATE realisations SET status = 'queued'; DELETE FROM metrics; DELETE FROM perforations;\"); db.commit()" "$work/queued/campaign.sqlite"
"$sdgfrac" report "$work/queued" --out "$work/queued_report" > "$work/queued.txt"
grep -q 'has no finished realisations yet' "$work/queued.txt"
grep -q 'has no finished realisations yet' "$work/queued_report/index.html"
"$python" "$checker" "$work/queued" "$work/queued_report"
"$python" "$fixture" "$work/dropped" --variant broken --per-point 2
"$python" -c "import sqlite3, sys; db = sqlite3.connect(sys.argv[1]); db.executescript('DROP TABLE perforations; DROP TABLE design_point_factors; DROP TABLE campaign;'); db.commit()" "$work/dropped/campaign.sqlite"
"$sdgfrac" report "$work/dropped" --out "$work/dropped_report" --no-figures > "$work/dropped.txt"
grep -q "table 'perforations' is absent" "$work/dropped.txt"
grep -q "the campaign table has no row" "$work/dropped.txt"
echo "report end-to-end: ok"
