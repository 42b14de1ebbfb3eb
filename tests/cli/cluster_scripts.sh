#!/usr/bin/env bash
# The Slurm examples of campaigns/cluster (docs/cluster.md) run as written,
# on this machine: submit-array.sh through a stand-in `sbatch` that runs each
# array task and then the merge job in order (the dependency), and
# mpi-job.sbatch with LAUNCH=mpirun. Both give stores identical to a straight
# run.
# Usage: cluster_scripts.sh <sdgfrac> <source-dir>
set -u
SDGFRAC=$1
SRC=$2
. "$SRC/tests/cli/campaign_common.sh"
campaign_scratch
ok() { echo "ok   $*"; }
bad() { echo "FAIL: $*"; fail=1; }
small_campaign "$WORK/c.toml" 2
"$SDGFRAC" campaign "$WORK/c.toml" --store "$WORK/straight" --workers 1 --quiet >/dev/null 2>&1 || { echo "FAIL: straight run"; exit 1; }
dump_store "$WORK/straight" >"$WORK/straight.txt"

# Stand-in sbatch: --array=1-N runs the script once per task id, then prints
# a job id (--parsable); --export=ALL,K=V,... sets the variables.
mkdir -p "$WORK/bin"
cat >"$WORK/bin/sbatch" <<'SH'
#!/bin/bash
array="" ; vars=""
while [ $# -gt 1 ]; do
  case "$1" in
    --array=*) array=${1#--array=} ;;
    --export=*) vars=${1#--export=} ;;
    --dependency=*|--parsable) ;;
    *) echo "sbatch stand-in: unexpected option $1" >&2; exit 1 ;;
  esac
  shift
done
script=$1
IFS=, read -ra kv <<<"$vars"
for x in "${kv[@]}"; do [ "$x" = ALL ] || export "${x?}"; done
if [ -n "$array" ]; then
  for i in $(seq "${array%-*}" "${array#*-}"); do SLURM_ARRAY_TASK_ID=$i SLURM_CPUS_PER_TASK=1 bash "$script" >>"$SBATCH_LOG" 2>&1 || exit 1; done
else
  bash "$script" >>"$SBATCH_LOG" 2>&1 || exit 1
fi
echo $RANDOM
SH
chmod +x "$WORK/bin/sbatch"
export SBATCH_LOG="$WORK/sbatch.log" SDGFRAC REPORT=0
if PATH="$WORK/bin:$PATH" bash "$SRC/campaigns/cluster/submit-array.sh" "$WORK/c.toml" 3 "$WORK/array" >"$WORK/submit.out" 2>&1; then
  if dump_store "$WORK/array/merged" | diff -q - "$WORK/straight.txt" >/dev/null; then
    ok "submit-array.sh with 3 shards: merged store identical to the straight run; $(grep merged "$WORK/sbatch.log")"
  else
    bad "the array's merged store differs from the straight run"
  fi
  [ -s "$WORK/array/merged/realisations.csv" ] && ok "merge job exported $(($(wc -l <"$WORK/array/merged/realisations.csv") - 1)) rows" || bad "no export"
else
  bad "submit-array.sh failed: $(cat "$WORK/submit.out" "$WORK/sbatch.log")"
fi

if command -v mpirun >/dev/null 2>&1; then
  root=""
  [ "$(id -u)" -eq 0 ] && root="--allow-run-as-root"
  if SPEC="$WORK/c.toml" STORE="$WORK/mpi" LAUNCH="mpirun $root --oversubscribe -np 3" \
      bash "$SRC/campaigns/cluster/mpi-job.sbatch" >"$WORK/mpi.out" 2>&1; then
    dump_store "$WORK/mpi" | diff -q - "$WORK/straight.txt" >/dev/null \
      && ok "mpi-job.sbatch (mpirun -np 3, rank 0 coordinating): identical to the straight run" \
      || bad "mpi-job.sbatch store differs from the straight run"
  else
    bad "mpi-job.sbatch failed: $(cat "$WORK/mpi.out")"
  fi
else
  echo "SKIP: no mpirun"
fi
exit $fail
