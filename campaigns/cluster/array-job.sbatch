#!/bin/bash
# One task of a job array (docs/cluster.md, "Job arrays"): task i of n runs
# shard i/n of the campaign into its own store STORES/shard-i. Submitted by
# submit-array.sh together with the merge job; resubmitting a task resumes
# its shard.
#SBATCH --job-name=sdgfrac-shard
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=12:00:00
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
SPEC=${SPEC:?set SPEC to the campaign file}
STORES=${STORES:?set STORES to the directory of the shard stores}
SHARDS=${SHARDS:?set SHARDS to the number of array tasks}
SDGFRAC=${SDGFRAC:-sdgfrac}
I=${SLURM_ARRAY_TASK_ID:?run as an array task (sbatch --array=1-N)}
WORKERS=${SLURM_CPUS_PER_TASK:-1}
mkdir -p "$STORES"
"$SDGFRAC" campaign "$SPEC" --store "$STORES/shard-$I" --shard "$I/$SHARDS" --workers "$WORKERS" --quiet
