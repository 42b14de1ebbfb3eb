#!/bin/bash
# Submits a campaign as a job array of N shards plus a merge job that runs
# when they have all ended (docs/cluster.md, "Job arrays"):
#   campaigns/cluster/submit-array.sh SPEC.toml N WORKDIR
# -> WORKDIR/shards/shard-1 .. shard-N, then WORKDIR/merged.
set -euo pipefail
SPEC=$(realpath "${1:?usage: submit-array.sh SPEC.toml N WORKDIR}")
N=${2:?number of shards}
WORK=$(realpath -m "${3:?work directory}")
HERE=$(dirname "$(realpath "$0")")
mkdir -p "$WORK"
vars="ALL,SPEC=$SPEC,STORES=$WORK/shards,SHARDS=$N,OUT=$WORK/merged"
array=$(sbatch --parsable --array="1-$N" --export="$vars" "$HERE/array-job.sbatch")
sbatch --parsable --dependency="afterany:$array" --export="$vars" "$HERE/merge-job.sbatch"
echo "array job $array ($N shards) and its merge job submitted; stores in $WORK"
