#!/bin/bash
# One MPI job (docs/cluster.md, "One MPI job"): rank 0 owns the store and
# hands out realisations dynamically, longest first; every other rank runs
# one realisation at a time. Submit from the directory holding the spec:
#   sbatch --export=ALL,SPEC=paper-study.toml,STORE=$PWD/paper-study-store campaigns/cluster/mpi-job.sbatch
# Resubmit the same command after a time limit or a node failure: it resumes.
#SBATCH --job-name=sdgfrac-campaign
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=%x-%j.out
set -euo pipefail
SPEC=${SPEC:?set SPEC to the campaign file}
STORE=${STORE:?set STORE to the store directory (on a file system rank 0 can flock)}
SDGFRAC=${SDGFRAC:-sdgfrac}
# sdgfrac starts MPI only when the launcher gives it a PMIx or Open MPI
# environment: srun needs --mpi=pmix (or use mpirun inside the allocation).
LAUNCH=${LAUNCH:-srun --mpi=pmix}
# Rank 0 coordinates only (--workers 0): it stays responsive with many ranks.
$LAUNCH "$SDGFRAC" campaign "$SPEC" --store "$STORE" --workers 0 --quiet
"$SDGFRAC" status "$STORE" | head -5
