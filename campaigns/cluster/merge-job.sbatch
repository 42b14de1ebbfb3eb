#!/bin/bash
# After the array (docs/cluster.md): merge the shard stores into OUT, then
# the report and a CSV export. Runs with afterany, so a shard that hit its
# time limit is merged with what it finished; the merge prints how many
# realisations are left, and `sdgfrac campaign SPEC --store OUT` does them.
#SBATCH --job-name=sdgfrac-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=%x-%j.out
set -euo pipefail
STORES=${STORES:?set STORES to the directory of the shard stores}
OUT=${OUT:?set OUT to the merged store directory (new)}
SDGFRAC=${SDGFRAC:-sdgfrac}
"$SDGFRAC" merge "$OUT" "$STORES"/shard-*
"$SDGFRAC" status "$OUT" | head -5
"$SDGFRAC" export "$OUT" --format csv --out "$OUT/realisations.csv"
if [ "${REPORT:-1}" = 1 ]; then "$SDGFRAC" report "$OUT" --no-figures; fi
