#!/bin/sh
# slurm_test.sh - tools/slurm/ on a real SLURM. Starts munged, slurmctld and
# slurmd for a one-node cluster of this machine, each with its key, socket,
# ports, state and logs in a temporary directory, submits sweeps through
# tools/slurm/submit.sh and checks the merged CSV against the unsharded sweep
# byte for byte; then the array submitted again over shards left complete,
# part-written and missing, one task submitted again on its own, a task
# requeued while it runs, and a failed task, which must cancel the merge.
#   usage: sh tests/scripts/slurm_test.sh build/host/antjam
# Needs root, munge and SLURM's daemons and client commands (tools/deps.sh
# installs them, as CI does): without them it fails, it does not skip. The
# daemons are stopped by their pids on every way out. SLURM_TEST_PORT sets
# the first port to try (default 16817; slurmctld's, slurmd's is the next).
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

if [ $# -ne 1 ] || [ ! -x "$1" ]; then
    echo "usage: $0 path-to-antjam" >&2
    exit 2
fi
# Absolute: the jobs run in SLURM's own working directory.
AJ=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
SUBMIT=$(cd "$(dirname "$0")/../../tools/slurm" && pwd)/submit.sh
. "$(dirname "$0")/lib.sh"

T=$(mktemp -d)
MUNGED_PID='' CTLD_PID='' SLURMD_PID=''
# stop PID: end one daemon of ours and wait for it.
stop() {
    if [ -n "$1" ]; then
        kill "$1" 2>/dev/null || :
        wait "$1" 2>/dev/null || :
    fi
}
cleanup() {
    # Our cluster's jobs first (SLURM_CONF is ours by then): their
    # slurmstepd would outlive slurmd.
    if [ -n "$CTLD_PID" ] && [ -n "$(squeue -h -o %i 2>/dev/null)" ]; then
        scancel --user=root 2>/dev/null || :
        i=0
        while [ $i -lt 25 ] && [ -n "$(squeue -h -o %i 2>/dev/null)" ]; do
            sleep 0.2
            i=$((i + 1))
        done
    fi
    stop "$SLURMD_PID"
    stop "$CTLD_PID"
    stop "$MUNGED_PID"
    rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 1' HUP INT TERM

# --- what it needs: fail, loudly, if any of it is missing ----------------------
missing=
for c in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
    command -v "$c" >/dev/null 2>&1 || missing="$missing $c"
done
if [ -n "$missing" ]; then
    fail "slurm: munge and SLURM are installed" \
        "missing:$missing (sh tools/deps.sh installs slurmctld slurmd slurm-client munge)"
fi
if [ "$(id -u)" != 0 ]; then
    fail "slurm: runs as root" "the test starts slurmctld and slurmd as SlurmUser=root"
fi
[ "$failed" -eq 0 ] || { tally || exit 1; }

# --- the cluster ---------------------------------------------------------------
# munged refuses a socket in a directory that not everyone may enter.
chmod 755 "$T"
mkdir "$T/state" "$T/spool"
(umask 077 && dd if=/dev/urandom of="$T/munge.key" bs=1024 count=1 2>/dev/null)

# port_used P: whether a TCP socket of this machine has port P.
port_used() {
    hex=$(printf '%04X' "$1")
    awk -v p="$hex" 'FNR > 1 { split($2, a, ":"); if (a[2] == p) f = 1 } END { exit !f }' \
        /proc/net/tcp /proc/net/tcp6 2>/dev/null
}
PORT=${SLURM_TEST_PORT:-16817}
i=0
while port_used "$PORT" || port_used $((PORT + 1)); do
    PORT=$((PORT + 2))
    i=$((i + 1))
    [ $i -lt 50 ] || break
done

HOST=$(uname -n | cut -d. -f1)
CPUS=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
cat >"$T/slurm.conf" <<EOF
# A one-node cluster for tests/scripts/slurm_test.sh, everything under $T.
ClusterName=antjamtest
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
AuthInfo=socket=$T/munge.sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=1,bf_interval=1,batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
SLURM_CONF=$T/slurm.conf
export SLURM_CONF

t0=$(date +%s)
munged -F --socket="$T/munge.sock" --key-file="$T/munge.key" --pid-file="$T/munged.pid" \
    --seed-file="$T/munge.seed" --log-file="$T/munged.log" >"$T/munged.out" 2>&1 &
MUNGED_PID=$!
i=0
while [ ! -S "$T/munge.sock" ] && [ $i -lt 50 ] && kill -0 "$MUNGED_PID" 2>/dev/null; do
    sleep 0.1
    i=$((i + 1))
done
if munge -n --socket="$T/munge.sock" | unmunge --socket="$T/munge.sock" >/dev/null 2>&1; then
    ok "slurm: munged runs with a key and a socket of its own"
else
    fail "slurm: munged runs with a key and a socket of its own" "$(cat "$T/munged.out")"
    tally || exit 1
fi

slurmctld -D >"$T/slurmctld.log" 2>&1 &
CTLD_PID=$!
slurmd -D >"$T/slurmd.log" 2>&1 &
SLURMD_PID=$!
i=0
state=
while [ $i -lt 150 ]; do
    if ! kill -0 "$CTLD_PID" 2>/dev/null || ! kill -0 "$SLURMD_PID" 2>/dev/null; then
        break
    fi
    state=$(sinfo -h -o %t 2>/dev/null || :)
    [ "$state" != idle ] || break
    sleep 0.2
    i=$((i + 1))
done
if [ "$state" = idle ]; then
    ok "slurm: slurmctld and slurmd start on ports $PORT, $((PORT + 1)); the node is idle ($(($(date +%s) - t0)) s)"
else
    fail "slurm: slurmctld and slurmd start, the node is idle" \
        "node state '$state'; slurmctld:
$(tail -n 5 "$T/slurmctld.log")
slurmd:
$(tail -n 5 "$T/slurmd.log")"
    tally || exit 1
fi

# --- jobs ------------------------------------------------------------------------
# wait_job ID: wait up to 90 s for job ID (every task of an array) to end;
# its states in $state, each once and followed by a space ("COMPLETED ").
# Fails when it does not end.
wait_job() {
    i=0
    while :; do
        state=$(scontrol -o show job "$1" 2>/dev/null |
            sed -n 's/.* JobState=\([A-Z_]*\) .*/\1/p' | sort -u | tr '\n' ' ')
        case $state in
        '' | *PENDING* | *RUNNING* | *CONFIGURING* | *COMPLETING* | *REQUEUE* | *SUSPENDED* | \
            *RESIZING* | *SIGNALING* | *STAGE_OUT*) ;;
        *) return 0 ;;
        esac
        i=$((i + 1))
        [ $i -lt 450 ] || return 1
        sleep 0.2
    done
}
# submit SHARDS OUTDIR SWEEP-FLAGS...: tools/slurm/submit.sh, its job ids in
# $array and $merge; then wait for the merge job, its state in $mstate and the
# array's in $astate. 1 when submit.sh fails or the jobs do not end.
submit() {
    array='' merge='' astate='' mstate=''
    ANTJAM=$AJ "$SUBMIT" "$@" >"$T/submit.out" 2>&1 || return 1
    array=$(sed -n 's/^array=\([0-9]*\) merge=[0-9]*$/\1/p' "$T/submit.out")
    merge=$(sed -n 's/^array=[0-9]* merge=\([0-9]*\)$/\1/p' "$T/submit.out")
    [ -n "$array" ] && [ -n "$merge" ] || return 1
    wait_job "$merge" || return 1
    mstate=$state
    wait_job "$array" || return 1
    astate=$state
}
# why OUTDIR: what to print when a check on a submission fails.
why() {
    echo "submit.sh: $(cat "$T/submit.out")"
    echo "array $array: $astate; merge $merge: $mstate"
    echo "slurmctld on them:"
    grep -E "JobId=($array|$merge)[_( ]" "$T/slurmctld.log" | tail -n 8 || :
    for f in "$1"/*.log; do
        [ -e "$f" ] && echo "$f:" && tail -n 5 "$f"
    done
}
# sweep_on_slurm NAME WHAT SHARDS FLAGS...: the sweep FLAGS (WHAT, for the
# checks' names) as SHARDS array tasks and the merge must complete and give
# the unsharded sweep's bytes. Leaves the unsharded CSV in $T/NAME.csv and
# the shards in $T/NAME/.
sweep_on_slurm() {
    name=$1 what=$2 m=$3
    shift 3
    "$AJ" sweep "$@" >"$T/$name.csv"
    s=$(date +%s)
    if ! submit "$m" "$T/$name" "$@"; then
        fail "slurm: $what: submit.sh, then the jobs end" "$(why "$T/$name")"
    elif [ "$astate$mstate" != "COMPLETED COMPLETED " ]; then
        fail "slurm: $what: the $m tasks and the merge complete" "$(why "$T/$name")"
    elif ! cmp -s "$T/$name.csv" "$T/$name/sweep.csv"; then
        fail "slurm: $what: $m shards merged are the unsharded sweep, byte for byte" \
            "$(why "$T/$name"; diff "$T/$name.csv" "$T/$name/sweep.csv" 2>&1 | head -n 5)"
    else
        ok "slurm: $what: $m array tasks and the merge give the unsharded sweep's bytes ($(($(date +%s) - s)) s)"
    fi
}

SEQ="--rho 0.02:0.3:0.02 --f 0,0.3 --mcs 2000 --replicas 2"
# shellcheck disable=SC2086
sweep_on_slurm seq "sequential engine, 30 points" 3 $SEQ
tags=
for k in 0 1 2; do
    tags="$tags$(head -n 1 "$T/seq/shard-$k.csv" | cut -d' ' -f1-4);"
done
check "slurm: task k wrote shard k/3 into shard-k.csv" \
    [ "$tags" = "# antjam shard 0/3;# antjam shard 1/3;# antjam shard 2/3;" ]

# 85 points in two lanes of the multispin engine: three shards, one with no item.
MS="--L 100 --N 10,20,30,40,50,60,70,80,90,100,110,120,130,140,150,160,170 --f 0,0.01,0.3,1,0.5 --mcs 300 --burn 20 --engine multispin"
# shellcheck disable=SC2086
sweep_on_slurm multispin "multispin engine, 85 points in 2 lanes" 3 $MS

# A restart: shard 0 complete, shard 1 cut in the middle of a row (its task
# killed mid-run), shard 2 never started. The array submitted again must keep
# shard 0 as it is, finish shard 1 and run shard 2.
mkdir "$T/again"
cp "$T/seq/shard-0.csv" "$T/again/"
head -c "$(($(wc -c <"$T/seq/shard-1.csv") * 2 / 3))" "$T/seq/shard-1.csv" >"$T/again/shard-1.csv"
touch -d '2000-01-01 00:00' "$T/again/shard-0.csv"
mtime=$(stat -c %Y "$T/again/shard-0.csv")
# shellcheck disable=SC2086
sweep_on_slurm again "the same sweep again after a stop" 3 $SEQ
if cmp -s "$T/seq/shard-0.csv" "$T/again/shard-0.csv" &&
    [ "$(stat -c %Y "$T/again/shard-0.csv")" = "$mtime" ] &&
    cmp -s "$T/seq/shard-1.csv" "$T/again/shard-1.csv"; then
    ok "slurm: submitted again, a complete shard is not touched and a cut one is finished"
else
    fail "slurm: submitted again, a complete shard is not touched and a cut one is finished" \
        "$(ls -l --full-time "$T/again")"
fi

# One task submitted again on its own, as tools/slurm/README.md says to redo
# a shard: an array of one task, which must still run its part of the split.
mkdir "$T/one"
cp "$T/seq/shard-0.csv" "$T/seq/shard-1.csv" "$T/one/"
# shellcheck disable=SC2086
one=$(sbatch --parsable --array=2 --output="$T/one/shard-%a.log" \
    "$(dirname "$SUBMIT")/sweep.sbatch" "$AJ" "$T/one" 3 $SEQ 2>"$T/one/sbatch.err" || :)
state=''
if [ -n "$one" ] && wait_job "$one" && [ "$state" = "COMPLETED " ] &&
    "$AJ" merge "$T/one"/shard-*.csv >"$T/one/sweep.csv" && cmp -s "$T/seq.csv" "$T/one/sweep.csv"; then
    ok "slurm: one task submitted again on its own (--array=2) runs shard 2/3"
else
    fail "slurm: one task submitted again on its own (--array=2) runs shard 2/3" \
        "job $one: $state; $(cat "$T/one/sbatch.err" "$T/one"/*.log)"
fi

# A task requeued while it runs (as after a lost node or a preemption) goes
# on from the rows it has written: one shard of a sweep long enough to be
# requeued mid-run. SLURM holds a requeued job back for two minutes before it
# may start again; the test lets it start two seconds later instead, past the
# second in which slurmd revoked the killed run's credential (a new run within
# that second is refused: "Job credential revoked", and the task fails).
LONG="--rho 0.01:0.4:0.01 --f 0 --mcs 8000 --L 400"
# shellcheck disable=SC2086
"$AJ" sweep $LONG >"$T/long.csv"
total=$(wc -l <"$T/long.csv")
# lines FILE: its number of lines, 0 when it is not there yet.
lines() {
    if [ -e "$1" ]; then wc -l <"$1"; else echo 0; fi
}
array='' merge='' astate='' mstate='' before=0 restarts='' runs=0
# shellcheck disable=SC2086
if ANTJAM=$AJ "$SUBMIT" 1 "$T/long" $LONG >"$T/submit.out" 2>&1; then
    array=$(sed -n 's/^array=\([0-9]*\) merge=.*/\1/p' "$T/submit.out")
    merge=$(sed -n 's/^array=[0-9]* merge=\([0-9]*\)$/\1/p' "$T/submit.out")
fi
i=0
while [ -n "$array" ] && [ $i -lt 300 ] && [ "$(lines "$T/long/shard-0.csv")" -lt 8 ]; do
    sleep 0.1
    i=$((i + 1))
done
before=$(lines "$T/long/shard-0.csv")
if [ -n "$array" ] && scontrol requeue "${array}_0" 2>"$T/requeue.err"; then
    # Back to pending once its first run has ended; only then is it held.
    i=0
    while [ $i -lt 100 ] && ! scontrol -o show job "${array}_0" | grep -q ' JobState=PENDING '; do
        sleep 0.1
        i=$((i + 1))
    done
    scontrol update JobId="${array}_0" StartTime=now+2 2>>"$T/requeue.err" || :
fi
if [ -n "$merge" ] && wait_job "$merge"; then mstate=$state; fi
if [ -n "$array" ] && wait_job "$array"; then astate=$state; fi
restarts=$(scontrol -o show job "$array" 2>/dev/null | sed -n 's/.* Restarts=\([0-9]*\) .*/\1/p')
[ ! -e "$T/long/shard-0.log" ] || runs=$(grep -c '^antjam sweep shard 0/1 ' "$T/long/shard-0.log" || :)
if [ "$astate$mstate" = "COMPLETED COMPLETED " ] && [ "$restarts" = 1 ] && [ "$runs" = 2 ] &&
    [ "$before" -lt "$total" ] && cmp -s "$T/long.csv" "$T/long/sweep.csv" &&
    [ "$(lines "$T/long/shard-0.csv")" -eq $((total + 1)) ]; then
    ok "slurm: a task requeued at line $before of $((total + 1)) resumes; the merge is still the sweep's bytes"
else
    fail "slurm: a task requeued mid-run resumes; the merge is still the sweep's bytes" \
        "$(why "$T/long"; echo "restarts=$restarts runs=$runs lines before the requeue=$before"
        cat "$T/requeue.err")"
fi

# A task that fails (here every task: a flag out of range) cancels the merge,
# which never writes sweep.csv.
submit 2 "$T/bad" --f 2 --mcs 10 || :
if [ "$astate" = "FAILED " ] && [ "$mstate" = "CANCELLED " ] && [ ! -e "$T/bad/sweep.csv" ] &&
    grep -q 'a probability must be in' "$T/bad/shard-0.log"; then
    ok "slurm: a failed task cancels the merge: no sweep.csv, the error in the task's log"
else
    fail "slurm: a failed task cancels the merge: no sweep.csv, the error in the task's log" \
        "$(why "$T/bad")"
fi

echo "slurm: $(($(date +%s) - t0)) s from munged's start"
tally
