#!/bin/sh
# shard_test.sh - a sweep split and stopped: antjam sweep --shard k/m, antjam
# merge and --resume give exactly the bytes of the unsplit, uninterrupted run,
# and refuse what does not belong together; the workers of --jobs die with
# their parent; --replicas and --batches keep the plain sweep's columns where
# they promise to.
#   usage: sh tests/scripts/shard_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed".
set -eu

. "$(dirname "$0")/lib.sh"
need_antjam "$@"
scratch

# same NAME A B: files A and B are byte-identical.
same() {
    if cmp -s "$2" "$3"; then ok "$1"; else fail "$1" "$(cmp "$2" "$3" 2>&1 | head -n 3)"; fi
}

# refused NAME STATUS WORD CMD...: CMD exits STATUS, prints nothing on stdout,
# and its message on stderr contains WORD.
refused() {
    name=$1 want=$2 word=$3
    shift 3
    rc=0
    "$@" >"$T/r.out" 2>"$T/r.err" || rc=$?
    if [ "$rc" -ne "$want" ]; then
        fail "$name" "exit status $rc, not $want: $(cat "$T/r.err")"
    elif [ -s "$T/r.out" ]; then
        fail "$name" "it printed on stdout: $(head -c 200 "$T/r.out")"
    elif ! grep -q -- "$word" "$T/r.err"; then
        fail "$name" "no '$word' in the message: $(cat "$T/r.err")"
    else
        ok "$name"
    fi
}

# --- shards merged are the unsplit sweep -------------------------------------
# The acceptance's own sweep: 15 densities x 2 f, 4 replicas each, in 3 parts.
A="--rho 0.02:0.3:0.02 --f 0,0.3 --mcs 20000 --replicas 4"
# shellcheck disable=SC2086
"$AJ" sweep $A --jobs 2 >"$T/a.csv"
for k in 0 1 2; do
    # shellcheck disable=SC2086
    "$AJ" sweep $A --shard "$k/3" >"$T/a$k.csv"
done
"$AJ" merge "$T/a0.csv" "$T/a1.csv" "$T/a2.csv" >"$T/am.csv"
same "sweep --replicas 4 in shards 0/3, 1/3, 2/3, merged, is the unsplit sweep" \
    "$T/a.csv" "$T/am.csv"
"$AJ" merge "$T/a2.csv" "$T/a0.csv" "$T/a1.csv" >"$T/am.csv"
same "merge takes the shards in any order" "$T/a.csv" "$T/am.csv"
if [ "$(head -n 1 "$T/a1.csv" | cut -c1-30)" = "# antjam shard 1/3 items=30 pe" ] &&
    [ "$(sed -n 2p "$T/a1.csv")" = "$(head -n 1 "$T/a.csv")" ] &&
    [ "$(wc -l <"$T/a1.csv")" -eq 12 ]; then
    ok "a shard is its tag line, the header and its 10 rows"
else
    fail "a shard is its tag line, the header and its 10 rows" "$(head -n 2 "$T/a1.csv")"
fi

# The multispin engine shards by lanes of points: 120 points are 2 lanes of
# 64 (4 of 32), so 3 parts leave part 2 empty. With more processes than
# items, an item's replicas run side by side, in the same bytes.
M="--rho 0.01:0.3:0.01 --f 0,0.01,0.3,1 --mcs 300 --engine multispin --replicas 2"
# shellcheck disable=SC2086
"$AJ" sweep $M >"$T/m.csv"
for k in 0 1 2; do
    # shellcheck disable=SC2086
    "$AJ" sweep $M --shard "$k/3" --jobs 2 >"$T/m$k.csv"
done
"$AJ" merge "$T/m0.csv" "$T/m1.csv" "$T/m2.csv" >"$T/mm.csv"
same "multispin --replicas 2 in 3 shards of its 2 lanes, merged, is the unsplit sweep" \
    "$T/m.csv" "$T/mm.csv"
if [ "$(wc -l <"$T/m2.csv")" -eq 2 ]; then ok "a shard with no item is its tag and header"
else fail "a shard with no item is its tag and header" "$(wc -l <"$T/m2.csv") lines"; fi
M3="--rho 0.01:0.3:0.01 --f 0,0.01,0.3,1 --mcs 300 --engine multispin --replicas 3"
# shellcheck disable=SC2086
"$AJ" sweep $M3 --jobs 3 >"$T/mr3.csv"
# shellcheck disable=SC2086
"$AJ" sweep $M3 >"$T/mr1.csv"
same "multispin --replicas 3: --jobs 3, the replicas side by side, is --jobs 1" \
    "$T/mr1.csv" "$T/mr3.csv"

# --- merge refuses what does not belong together ------------------------------
refused "merge refuses a missing shard" 1 "shard 1/3 is missing" \
    "$AJ" merge "$T/a0.csv" "$T/a2.csv"
refused "merge refuses a shard given twice" 1 "given twice" \
    "$AJ" merge "$T/a0.csv" "$T/a1.csv" "$T/a1.csv" "$T/a2.csv"
# shellcheck disable=SC2086
"$AJ" sweep --rho 0.02:0.3:0.02 --f 0,0.3 --mcs 2000 --replicas 4 --shard 1/3 >"$T/x1.csv"
refused "merge refuses shards of different sweeps (another --mcs)" 1 "different sweeps" \
    "$AJ" merge "$T/a0.csv" "$T/x1.csv" "$T/a2.csv"
refused "merge refuses shards of different splits (1/3 with 0/2)" 1 "different" \
    "$AJ" merge "$T/m0.csv" "$T/a1.csv"
refused "merge refuses a file that is not a shard" 1 "not a shard" \
    "$AJ" merge "$T/a.csv"
head -c 900 "$T/a1.csv" >"$T/cut.csv"
refused "merge refuses a shard cut short" 1 "cut short" \
    "$AJ" merge "$T/a0.csv" "$T/cut.csv" "$T/a2.csv"
refused "merge with no file" 2 "no shard" "$AJ" merge

# --- resume: a stopped run started again ends as the uninterrupted one -----
R="--rho 0.01:0.3:0.01 --f 0,0.3 --mcs 3000"
# shellcheck disable=SC2086
"$AJ" sweep $R >"$T/r.csv"
# resumed_from NAME BYTES [FLAGS]: the first BYTES of the full run, resumed.
resumed_from() {
    head -c "$2" "$T/r.csv" >"$T/p.csv"
    # shellcheck disable=SC2086
    "$AJ" sweep $R --resume "$T/p.csv" >"$T/p.out"
    if cmp -s "$T/p.csv" "$T/r.csv" && [ ! -s "$T/p.out" ]; then ok "$1"
    else fail "$1" "$(cmp "$T/p.csv" "$T/r.csv" 2>&1)"; fi
}
full=$(wc -c <"$T/r.csv")
rows2=$(head -n 3 "$T/r.csv" | wc -c)
resumed_from "resume of an empty file runs the whole sweep" 0
resumed_from "resume of a half-written header" 40
resumed_from "resume after two whole rows" "$rows2"
resumed_from "resume after a half-written row redoes that row" $((rows2 + 37))
resumed_from "resume of a complete file changes nothing" "$full"
rm -f "$T/new.csv"
# shellcheck disable=SC2086
"$AJ" sweep $R --resume "$T/new.csv"
same "resume of a missing file creates it with the whole sweep" "$T/r.csv" "$T/new.csv"

# A run really stopped once some rows are out: Ctrl-C (SIGINT), a job
# cancelled (SIGTERM) and killed (SIGKILL). A shell's background job ignores
# SIGINT, so perl (Debian's perl-base is always there) restores its default
# before running antjam.
# stop_and_resume NAME SIGNAL [JOBS]: the run stopped once 4 lines are out
# (with --jobs, each worker's rows reach the file as they are done).
K="--rho 0.01:0.3:0.01 --f 0,0.3 --mcs 10000"
stop_and_resume() {
    rm -f "$T/k.csv"
    # shellcheck disable=SC2086
    perl -e '$SIG{INT} = "DEFAULT"; exec @ARGV or die' "$AJ" sweep $K --jobs "${3:-1}" \
        --resume "$T/k.csv" &
    pid=$!
    n=0
    while [ "$(cat "$T/k.csv" 2>/dev/null | wc -l)" -lt 4 ] && [ $n -lt 600 ]; do
        sleep 0.05
        n=$((n + 1))
    done
    kill "-$2" "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    got=$(wc -l <"$T/k.csv")
    # shellcheck disable=SC2086
    "$AJ" sweep $K --resume "$T/k.csv"
    if [ "$got" -ge 4 ] && [ "$got" -lt 61 ] && cmp -s "$T/k.csv" "$T/k_full.csv"; then
        ok "$1 ($got of 61 lines kept)"
    else fail "$1" "$got lines when stopped; $(cmp "$T/k.csv" "$T/k_full.csv" 2>&1)"; fi
}
# shellcheck disable=SC2086
"$AJ" sweep $K --jobs 2 >"$T/k_full.csv"
stop_and_resume "a sweep stopped by SIGINT and resumed is the uninterrupted one" INT
stop_and_resume "a sweep stopped by SIGTERM and resumed is the uninterrupted one" TERM
stop_and_resume "a sweep killed (SIGKILL) and resumed is the uninterrupted one" KILL
stop_and_resume "a sweep with --jobs 2 killed keeps its finished rows and resumes" KILL 2

# Workers die with their parent, whatever ended it: within a second of the
# parent's end no worker is left (a zombie waiting for its new parent to
# reap it is gone). Each point runs far longer than this check, so a worker
# that outlived its parent would still be running; it is killed here by its pid.
# workers_die SIGNAL
workers_die() {
    rm -f "$T/w.csv"
    "$AJ" sweep --N 75,150 --mcs 1e6 --jobs 2 --resume "$T/w.csv" 2>/dev/null &
    pid=$!
    kids='' n=0
    while [ "$(echo "$kids" | wc -w)" -lt 2 ] && [ $n -lt 200 ]; do
        sleep 0.05
        kids=$(ps -o pid= --ppid "$pid" || :)
        n=$((n + 1))
    done
    kill "-$1" "$pid" 2>/dev/null || :
    wait "$pid" 2>/dev/null || :
    n=0
    while :; do
        left=''
        for k in $kids; do
            st=$(ps -o stat= -p "$k" || :)
            case $st in '' | Z*) ;; *) left="$left $k" ;; esac
        done
        if [ -z "$left" ] || [ $n -ge 10 ]; then break; fi
        sleep 0.1
        n=$((n + 1))
    done
    if [ "$(echo "$kids" | wc -w)" -ne 2 ]; then
        fail "sweep --jobs 2: the workers die with their parent (SIG$1)" "workers: '$kids'"
    elif [ -z "$left" ]; then
        ok "sweep --jobs 2: the workers die within a second of their parent (SIG$1)"
    else
        # shellcheck disable=SC2086
        kill -KILL $left 2>/dev/null || :
        fail "sweep --jobs 2: the workers die within a second of their parent (SIG$1)" \
            "still running a second after it:$left"
    fi
}
for sig in TERM KILL HUP; do workers_die $sig; done

# A full disk, as a file-size limit: antjam stops with a write error (the
# signal ignored: EFBIG) or is killed by SIGXFSZ, mid-row either way, and the
# run resumed without the limit ends as the uninterrupted one.
for how in error signal; do
    rm -f "$T/fd.csv"
    rc=0
    if [ $how = error ]; then
        # shellcheck disable=SC2086
        (trap '' XFSZ; ulimit -f 4; exec "$AJ" sweep $R --resume "$T/fd.csv") 2>"$T/fd.err" || rc=$?
    else
        # shellcheck disable=SC2086
        (ulimit -f 4; exec "$AJ" sweep $R --resume "$T/fd.csv") 2>"$T/fd.err" || rc=$?
    fi
    got=$(wc -c <"$T/fd.csv")
    # shellcheck disable=SC2086
    "$AJ" sweep $R --resume "$T/fd.csv"
    said=yes
    if [ $how = error ] && ! grep -q "write error" "$T/fd.err"; then said=no; fi
    if [ "$rc" -ne 0 ] && [ $said = yes ] && [ "$got" -lt "$full" ] && cmp -s "$T/fd.csv" "$T/r.csv"; then
        ok "a sweep stopped by a full disk ($how, status $rc, $got bytes) resumes to the uninterrupted one"
    else
        fail "a sweep stopped by a full disk ($how) resumes to the uninterrupted one" \
            "status $rc, $got of $full bytes: $(cat "$T/fd.err")"
    fi
done

# A multispin item (a lane of up to 64 points) with rows missing runs again
# whole; a shard resumes too.
head -c 5000 "$T/m.csv" >"$T/mp.csv"
# shellcheck disable=SC2086
"$AJ" sweep $M --resume "$T/mp.csv"
same "resume of a multispin item (a lane of points) cut after some of its rows" "$T/m.csv" "$T/mp.csv"
head -c 3000 "$T/m1.csv" >"$T/mp1.csv"
# shellcheck disable=SC2086
"$AJ" sweep $M --shard 1/3 --resume "$T/mp1.csv"
same "resume of a shard" "$T/m1.csv" "$T/mp1.csv"

# Resume refuses another sweep's file and leaves it as it was.
head -c "$rows2" "$T/r.csv" >"$T/o.csv"
cp "$T/o.csv" "$T/o_copy.csv"
# shellcheck disable=SC2086
refused "resume refuses the file of a sweep with another --seed" 1 "not this sweep" \
    "$AJ" sweep $R --seed 2 --resume "$T/o.csv"
same "and leaves that file unchanged" "$T/o.csv" "$T/o_copy.csv"
# shellcheck disable=SC2086
refused "resume refuses a shard's file for the unsplit sweep" 1 "first lines" \
    "$AJ" sweep $M --resume "$T/m1.csv"
cp "$T/r.csv" "$T/extra.csv"
tail -n 1 "$T/r.csv" >>"$T/extra.csv"
# shellcheck disable=SC2086
refused "resume refuses a file with more rows than the sweep" 1 "more rows" \
    "$AJ" sweep $R --resume "$T/extra.csv"

# --- resume and merge take nothing mixed, moved, endless or stale ----------------
# A file of one sweep resumed with other flags that the first 11 columns do
# not show (--batches; --mcs x --replicas, whose mcs column is the product).
# refused_kept NAME WORD FILE CMD...: refused (status 1, WORD in the message)
# and FILE as it was.
refused_kept() {
    name=$1 word=$2 file=$3
    shift 3
    cp "$file" "$T/kept.copy"
    refused "$name" 1 "$word" "$@"
    same "  and leaves $(basename "$file") as it was" "$file" "$T/kept.copy"
}
G="--rho 0.02:0.1:0.02 --L 50"
# shellcheck disable=SC2086
"$AJ" sweep $G --mcs 40 --batches 2 | head -n 3 >"$T/b2.csv"
# shellcheck disable=SC2086
refused_kept "resume refuses --batches 2's rows for --batches 4" "batches 2, where" \
    "$T/b2.csv" "$AJ" sweep $G --mcs 40 --batches 4 --resume "$T/b2.csv"
# shellcheck disable=SC2086
"$AJ" sweep $G --mcs 50 --replicas 4 | head -n 3 >"$T/r4.csv"
# shellcheck disable=SC2086
refused_kept "resume refuses --mcs 50 --replicas 4 for --mcs 100 --replicas 2 (mcs 200 both)" \
    "replicas 4, where" "$T/r4.csv" "$AJ" sweep $G --mcs 100 --replicas 2 --resume "$T/r4.csv"
# A row's own N and f at its place: a file with two rows swapped.
# shellcheck disable=SC2086
"$AJ" sweep $G --mcs 40 >"$T/g.csv"
{ sed -n 1p "$T/g.csv"; sed -n 3p "$T/g.csv"; sed -n 2p "$T/g.csv"; } >"$T/gs.csv"
# shellcheck disable=SC2086
refused_kept "resume refuses a file whose rows were swapped" "row 1 after the header" \
    "$T/gs.csv" "$AJ" sweep $G --mcs 40 --resume "$T/gs.csv"

# merge rebuilds each part's sweep from its tag and checks every row there.
S="--rho 0.02:0.3:0.02 --f 0,0.3 --mcs 40"
# shellcheck disable=SC2086
"$AJ" sweep $S >"$T/s.csv"
for k in 0 1 2; do
    # shellcheck disable=SC2086
    "$AJ" sweep $S --shard "$k/3" >"$T/s$k.csv"
done
awk 'NR == 3 { keep = $0; next } NR == 4 { print; print keep; next } { print }' "$T/s1.csv" \
    >"$T/s1swap.csv"
refused "merge refuses a shard whose rows were swapped" 1 "s1swap.csv: row 1 after its header" \
    "$AJ" merge "$T/s0.csv" "$T/s1swap.csv" "$T/s2.csv"
sed '3s/^500,40,0.04,0,/500,42,0.042,0,/' "$T/s1.csv" >"$T/s1n.csv"
refused "merge refuses a shard with a row's N edited" 1 "N 42, where this sweep has 40" \
    "$AJ" merge "$T/s0.csv" "$T/s1n.csv" "$T/s2.csv"
sed '4s/^\(500,[0-9]*,[0-9.]*\),0,/\1,0.5,/' "$T/s1.csv" >"$T/s1f.csv"
refused "merge refuses a shard with a row's f edited" 1 "f 0.5, where this sweep has 0" \
    "$AJ" merge "$T/s0.csv" "$T/s1f.csv" "$T/s2.csv"
sed '3s/$/,7/' "$T/s1.csv" >"$T/s1c.csv"
refused "merge refuses a row with a column more" 1 "20 columns, the header 19" \
    "$AJ" merge "$T/s0.csv" "$T/s1c.csv" "$T/s2.csv"
# Counts that agree with one another and with the rows given, in every
# part, but not with the grid: the rows would merge in another order.
for k in 0 1 2; do sed '1s/items=30 per=1/items=15 per=2/' "$T/s$k.csv" >"$T/s${k}t.csv"; done
refused "merge refuses tags whose counts are not their sweep's" 1 "items=15 per=2 rows=30, but" \
    "$AJ" merge "$T/s0t.csv" "$T/s1t.csv" "$T/s2t.csv"
sed '1s/items=30 per=1 rows=30/items=4294967295 per=1 rows=4294967295/' "$T/s1.csv" >"$T/s1big.csv"
refused "merge refuses items=4294967295 at once" 1 "items=4294967295" \
    timeout 5 "$AJ" merge "$T/s1big.csv" "$T/s0.csv" "$T/s2.csv"
# The key is the flags as parsed: --mcs 4e1 is --mcs 40, a part written
# either way merges, and resumes.
# shellcheck disable=SC2086
"$AJ" sweep --rho 0.02:0.3:0.02 --f 0,0.3 --mcs 4e1 --shard 1/3 >"$T/s1e.csv"
same "a shard's tag is the same for --mcs 4e1 and --mcs 40" "$T/s1.csv" "$T/s1e.csv"
sed '1s/ --mcs=40 / --mcs=4e1 /' "$T/s1.csv" >"$T/s1w.csv"
"$AJ" merge "$T/s0.csv" "$T/s1w.csv" "$T/s2.csv" >"$T/sw.csv" 2>&1 || :
same "merge takes a part whose tag says --mcs=4e1 with parts saying --mcs=40" "$T/s.csv" "$T/sw.csv"
head -n 6 "$T/s1.csv" >"$T/s1p.csv"
# shellcheck disable=SC2086
"$AJ" sweep --rho 0.02:0.3:0.02 --f 0,0.3 --mcs 4e1 --shard 1/3 --resume "$T/s1p.csv" 2>/dev/null ||
    :
same "resume with --mcs 4e1 of a part written with --mcs 40" "$T/s1.csv" "$T/s1p.csv"

# Inputs: regular files of a size the sweep can write, refused at once.
mkfifo "$T/fifo"
# shellcheck disable=SC2086
refused "resume refuses a FIFO at once" 1 "a FIFO or pipe, not a regular file" \
    timeout 10 "$AJ" sweep $G --mcs 40 --resume "$T/fifo"
refused "merge refuses a FIFO at once" 1 "a FIFO or pipe, not a regular file" \
    timeout 10 "$AJ" merge "$T/fifo"
for dev in /dev/zero /dev/full; do
    # shellcheck disable=SC2086
    refused "resume refuses $dev at once" 1 "$dev: a device, not a regular file" \
        sh -c 'ulimit -v 400000; exec timeout 10 "$@"' sh "$AJ" sweep $G --mcs 40 --resume "$dev"
done
refused "merge refuses /dev/zero at once" 1 "/dev/zero: a device, not a regular file" \
    sh -c 'ulimit -v 400000; exec timeout 10 "$@"' sh "$AJ" merge /dev/zero
# shellcheck disable=SC2086
refused "resume refuses a directory" 1 "a directory, not a regular file" \
    "$AJ" sweep $G --mcs 40 --resume "$T"
# A file far larger than the sweep writes (sparse: no disk used), and a
# shard with such a tail.
cp "$T/g.csv" "$T/huge.csv"
truncate -s 3G "$T/huge.csv"
# shellcheck disable=SC2086
refused_kept "resume refuses a file larger than the sweep writes" "larger than this sweep" \
    "$T/huge.csv" sh -c 'ulimit -v 400000; exec timeout 10 "$@"' sh "$AJ" sweep $G --mcs 40 \
    --resume "$T/huge.csv"
cp "$T/s1.csv" "$T/s1huge.csv"
truncate -s 3G "$T/s1huge.csv"
refused "merge refuses a shard larger than its part can be" 1 "larger than shard 1/3" \
    sh -c 'ulimit -v 400000; exec timeout 10 "$@"' sh "$AJ" merge "$T/s0.csv" "$T/s1huge.csv" \
    "$T/s2.csv"
rm -f "$T/huge.csv" "$T/s1huge.csv"
# A complete file: nothing to run, so a read-only one is fine and untouched.
# Root writes a read-only file all the same: as root, antjam runs as nobody.
unprivileged() {
    if [ "$(id -u)" -eq 0 ]; then setpriv --reuid=65534 --regid=65534 --clear-groups "$@"
    else "$@"; fi
}
chmod 711 "$T"
mkdir -m 755 "$T/ro"
cp "$T/g.csv" "$T/ro/ro.csv"
chmod 444 "$T/ro/ro.csv"
rc=0
# shellcheck disable=SC2086
unprivileged "$AJ" sweep $G --mcs 40 --resume "$T/ro/ro.csv" >"$T/ro.out" 2>"$T/ro.err" || rc=$?
if [ $rc -eq 0 ] && [ ! -s "$T/ro.out" ] && [ ! -s "$T/ro.err" ] &&
    cmp -s "$T/ro/ro.csv" "$T/g.csv"; then
    ok "resume of a complete read-only file succeeds and leaves it untouched"
else
    fail "resume of a complete read-only file succeeds and leaves it untouched" \
        "status $rc: $(cat "$T/ro.err")"
fi

# --- error columns keep the plain sweep's ---------------------------------------
# shellcheck disable=SC2086
"$AJ" sweep $R --replicas 1 >"$T/e1.csv"
same "--replicas 1 is the plain sweep" "$T/r.csv" "$T/e1.csv"
# shellcheck disable=SC2086
"$AJ" sweep $R --batches 10 | cut -d, -f1-19 >"$T/eb.csv"
same "--batches 10 keeps every column of the plain sweep" "$T/r.csv" "$T/eb.csv"
hdr=$(head -n 1 "$T/a.csv" | cut -d, -f20-)
if [ "$hdr" = "replicas,batches,J_err,v_err,S_err,n_bar_err,T_leaving_err" ]; then
    ok "--replicas adds replicas,batches and the five *_err columns"
else
    fail "--replicas adds replicas,batches and the five *_err columns" "$hdr"
fi
# Every J_err of the replicas sweep is a positive number below J.
bad=$(awk -F, 'NR > 1 && !($22 > 0 && $22 < $12) { print NR": "$0 }' "$T/a.csv" | head -n 2)
if [ -z "$bad" ]; then ok "every J_err is positive and below J"; else fail "every J_err is positive and below J" "$bad"; fi
# shellcheck disable=SC2086
"$AJ" leaving --N 20,40 --f 0 --mcs 5000 --batches 5 >"$T/l.csv"
"$AJ" leaving --N 20,40 --f 0 --mcs 5000 | cut -d, -f1-6 >"$T/l1.csv"
cut -d, -f1-6 "$T/l.csv" | grep -v '^#' >"$T/l2.csv"
grep -v '^#' "$T/l1.csv" >"$T/l3.csv"
same "leaving --batches keeps the plain columns" "$T/l3.csv" "$T/l2.csv"

# --- bad flags: a message, status 2, nothing on stdout --------------------------
refused "--shard 3/3 is refused" 2 "below m" "$AJ" sweep --shard 3/3
refused "--shard 1/0 is refused" 2 "below m" "$AJ" sweep --shard 1/0
refused "--shard a/b is refused" 2 "k/m" "$AJ" sweep --shard a/b
refused "--shard 1/3x is refused" 2 "k/m" "$AJ" sweep --shard 1/3x
refused "--replicas 0 is refused" 2 "at least 1" "$AJ" sweep --replicas 0
refused "--replicas above the most is refused" 2 "replicas" "$AJ" sweep --replicas 10001
refused "--batches with --replicas is refused" 2 "cannot be used" \
    "$AJ" sweep --replicas 2 --batches 2
refused "more --batches than --mcs is refused" 2 "more batches" "$AJ" sweep --mcs 5 --batches 6
refused "--replicas with --model langevin is refused" 2 "only with --model sca" \
    "$AJ" sweep --model langevin --replicas 2
refused "leaving --replicas 0 is refused" 2 "at least 1" "$AJ" leaving --N 20 --replicas 0

# --- antjam lifetimes: its shards and --resume are the sweep's -------------------
LT="--L 40 --N 14,16,18 --f 0,0.5 --mcs 2e4 --seed 3 --replicas 2"
"$AJ" lifetimes $LT >"$T/lt.csv"
for k in 0 1 2 3; do "$AJ" lifetimes $LT --shard $k/4 >"$T/lt$k.csv"; done
check "lifetimes --shard: a tag line of --up and --down before the header" \
    [ "$(head -n 1 "$T/lt1.csv")" = "# antjam shard 1/4 items=6 per=1 rows=6 of: --N=14,16,18 --f=0,0.5 --L=40 --Q=0.95 --q=0.25 --mcs=20000 --burn=0 --seed=3 --init=random --engine=sequential --replicas=2 --up=3/4 --down=1/3" ]
"$AJ" merge "$T/lt3.csv" "$T/lt1.csv" "$T/lt0.csv" "$T/lt2.csv" >"$T/ltm.csv"
same "lifetimes --replicas 2 in shards 0/4 .. 3/4, merged, is the unsplit run" \
    "$T/lt.csv" "$T/ltm.csv"
"$AJ" lifetimes $LT --shard 1/4 --down 0.3 >"$T/ltx.csv"
refused "merge refuses lifetimes shards of another --down" 1 "different sweeps" \
    "$AJ" merge "$T/lt0.csv" "$T/ltx.csv" "$T/lt2.csv" "$T/lt3.csv"
head -n 3 "$T/lt.csv" >"$T/ltr.csv"
printf '40,16,0.2,0.5' >>"$T/ltr.csv"
"$AJ" lifetimes $LT --resume "$T/ltr.csv" --jobs 2 >"$T/ltr.out"
same "lifetimes --resume of a run stopped mid-row ends as the uninterrupted run" \
    "$T/lt.csv" "$T/ltr.csv"
head -n 3 "$T/lt.csv" >"$T/lty.csv"
cp "$T/lty.csv" "$T/lty0.csv"
refused "lifetimes --resume refuses a file of another --up" 1 "not this sweep's" \
    "$AJ" lifetimes $LT --up 0.7 --resume "$T/lty.csv"
same "lifetimes: the refused --resume file is unchanged" "$T/lty0.csv" "$T/lty.csv"
"$AJ" lifetimes $LT --shard 2/4 --resume "$T/lts.csv" >/dev/null
same "lifetimes --shard 2/4 --resume into a new file is the shard" "$T/lt2.csv" "$T/lts.csv"


tally
