#!/bin/bash
# sweep.sbatch - one task of an antjam sweep split into shards, as a SLURM
# job array: task k runs shard k/SHARDS of the sweep into OUTDIR/shard-k.csv.
# It runs with --resume, so a task that is requeued (a node lost, a
# preemption), or the whole array submitted again after a time limit, goes on
# from the rows already in its file instead of starting over.
#   usage: sbatch --array=0-<SHARDS-1> sweep.sbatch ANTJAM OUTDIR SHARDS SWEEP-FLAGS...
# ANTJAM and OUTDIR must be paths every compute node sees. tools/slurm/submit.sh
# submits this array and the merge job (merge.sbatch) after it.
#SBATCH --job-name=antjam-sweep
#SBATCH --requeue
#SBATCH --open-mode=append
set -eu

if [ $# -lt 3 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
    echo "usage: sbatch --array=0-<SHARDS-1> $0 ANTJAM OUTDIR SHARDS SWEEP-FLAGS..." >&2
    exit 2
fi
antjam=$1 outdir=$2 shards=$3
shift 3
# The number of shards comes from the command line, not from
# SLURM_ARRAY_TASK_COUNT: one task submitted again on its own (--array=5)
# is an array of one, and must still run its part of the same split.
k=$SLURM_ARRAY_TASK_ID
if [ "$k" -ge "$shards" ]; then
    echo "sweep.sbatch: task $k is not a shard of $shards (tasks 0 to $((shards - 1)))" >&2
    exit 2
fi
echo "antjam sweep shard $k/$shards on $(hostname) in job ${SLURM_JOB_ID:-?}, $(date)"
exec "$antjam" sweep "$@" --shard "$k/$shards" --resume "$outdir/shard-$k.csv"
