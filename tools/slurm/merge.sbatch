#!/bin/bash
# merge.sbatch - the last job of a sharded antjam sweep: antjam merge of
# OUTDIR/shard-0.csv .. OUTDIR/shard-<SHARDS-1>.csv into OUTDIR/sweep.csv,
# the bytes the sweep gives unsharded. tools/slurm/submit.sh submits it to
# start once every task of the array has succeeded.
#   usage: sbatch merge.sbatch ANTJAM OUTDIR SHARDS
#SBATCH --job-name=antjam-merge
set -eu

if [ $# -ne 3 ]; then
    echo "usage: sbatch $0 ANTJAM OUTDIR SHARDS" >&2
    exit 2
fi
antjam=$1 outdir=$2 shards=$3
# Every shard by name, not a glob: a missing one is then named by antjam
# merge, and a stale file from another split in OUTDIR is not picked up.
set --
k=0
while [ "$k" -lt "$shards" ]; do
    set -- "$@" "$outdir/shard-$k.csv"
    k=$((k + 1))
done
# Into a temporary file first, so that sweep.csv is there only when it is whole.
if ! "$antjam" merge "$@" >"$outdir/sweep.csv.tmp"; then
    rm -f "$outdir/sweep.csv.tmp"
    exit 1
fi
mv "$outdir/sweep.csv.tmp" "$outdir/sweep.csv"
echo "antjam merge: $shards shards into $outdir/sweep.csv, $(date)"
