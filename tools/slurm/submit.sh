#!/bin/bash
# submit.sh - an antjam sweep on a SLURM cluster: a job array of SHARDS tasks
# (sweep.sbatch, task k runs shard k/SHARDS into OUTDIR/shard-k.csv) and a
# merge job (merge.sbatch) that waits for all of them to succeed and writes
# OUTDIR/sweep.csv. See tools/slurm/README.md.
set -eu

usage() {
    cat <<'EOF'
usage: tools/slurm/submit.sh [SBATCH-OPTION...] SHARDS OUTDIR SWEEP-FLAG...

Runs `antjam sweep SWEEP-FLAG...` on a SLURM cluster as a job array of SHARDS
tasks, task k running shard k/SHARDS into OUTDIR/shard-k.csv (its log in
OUTDIR/shard-k.log), and a merge job that starts once every task has
succeeded and writes OUTDIR/sweep.csv (log: OUTDIR/merge.log), the bytes
the same sweep gives unsharded. If a task fails, the merge job is cancelled.

  SBATCH-OPTION  an sbatch option for both jobs, in the --name=value form:
                 --partition=short --time=2:00:00 --account=proj, or
                 --cpus-per-task=4 with --jobs 4 among the SWEEP-FLAGs
  SHARDS         the number of array tasks, from 1
  OUTDIR         created if missing; one directory per sweep
  ANTJAM         (environment) the antjam binary; default: antjam on PATH

ANTJAM and OUTDIR must be paths every compute node sees. Each task runs with
--resume, so a requeued task, or this same command submitted again after a
time limit, goes on from the rows already written. Prints
"array=<job id> merge=<job id>".
EOF
}

die() {
    echo "submit.sh: $1" >&2
    exit 2
}

opts=()
while [ $# -gt 0 ]; do
    case $1 in
    -h | --help)
        usage
        exit 0
        ;;
    --*=*) opts+=("$1") ;;
    -*) die "give sbatch options as --name=value (got '$1'); see --help" ;;
    *) break ;;
    esac
    shift
done
if [ $# -lt 2 ]; then
    usage >&2
    exit 2
fi
shards=$1 outdir=$2
shift 2
case $shards in
'' | *[!0-9]* | 0*) die "SHARDS must be a whole number from 1 (got '$shards')" ;;
esac

# Absolute paths: the jobs run on other nodes, maybe in other directories.
antjam=${ANTJAM:-antjam}
path=$(command -v "$antjam") || die "no antjam binary '$antjam' (set ANTJAM)"
case $path in
/*) ;;
*) path=$(cd "$(dirname "$path")" && pwd)/$(basename "$path") ;;
esac
mkdir -p "$outdir"
outdir=$(cd "$outdir" && pwd)
here=$(cd "$(dirname "$0")" && pwd)

# ${opts[@]+...}: an empty array is "unbound" to set -u before bash 4.4.
array=$(sbatch --parsable ${opts[@]+"${opts[@]}"} --array="0-$((shards - 1))" \
    --output="$outdir/shard-%a.log" "$here/sweep.sbatch" "$path" "$outdir" "$shards" "$@")
array=${array%%;*}
# afterok on an array waits for every task; --kill-on-invalid-dep cancels the
# merge when one fails, instead of leaving it pending for ever.
if ! merge=$(sbatch --parsable ${opts[@]+"${opts[@]}"} --dependency="afterok:$array" \
    --kill-on-invalid-dep=yes --open-mode=append --output="$outdir/merge.log" \
    "$here/merge.sbatch" "$path" "$outdir" "$shards"); then
    scancel "$array" || :
    echo "submit.sh: the merge job was refused; array job $array cancelled" >&2
    exit 1
fi
merge=${merge%%;*}
echo "array=$array merge=$merge"
