#!/bin/sh
# shard_property_test.sh - resume and merge as properties, over random sweeps:
# random grids and flags, files cut at random bytes, runs killed (SIGKILL) at
# random times and resumed, random splits into shards merged in random order,
# and files made of two flag sets' rows. Every result antjam accepts is the
# uninterrupted run's bytes; a file whose kept rows are not all the run's is
# refused and left as it was; parts of two different sweeps never merge.
#   usage: sh tests/scripts/shard_property_test.sh build/host/antjam
# PROPERTY_SEED (default 1) draws the cases, PROPERTY_CASES (default 20) is
# how many (about half a second each on an idle core). A check that fails
# prints "FAIL - what (case n)" and the case's flags; at the end, what ran
# ("property: C cases (...)") and "N passed, M failed".
set -eu

. "$(dirname "$0")/lib.sh"
need_antjam "$@"
scratch

cases=${PROPERTY_CASES:-20}
rng=${PROPERTY_SEED:-1}
kills=0 midway=0 splits=0

# rand N: R is the next number of the seeded stream, 0 .. N-1 (an LCG's top
# bits; the shell's own arithmetic, so every machine draws the same cases).
rand() {
    rng=$(((rng * 1103515245 + 12345) % 2147483648))
    R=$(((rng >> 16) % $1))
}

# pick WORD...: one of the words into P.
pick() {
    rand $#
    shift "$R"
    P=$1
}

# expect NAME COND DETAIL: one check, reported only when it fails.
expect() {
    if [ "$2" = yes ]; then passed=$((passed + 1)); else fail "$1 (case $case)" "$3
flags: $F1
other: $F2"; fi
}

# --- random sweeps ---------------------------------------------------------------
# The flags of one sweep in variables; flags prints them as antjam takes them.
gen() {
    pick sca sca sca sca sca sca langevin stationary; model=$P
    engine=sequential init=random L='' grid='' fl='' mcs='' burn='' seed='' eb='' Q='' q=''
    steps='' dt='' gamma='' jam=''
    if [ $model = sca ]; then
        pick sequential rejection-free multispin multispin; engine=$P
        rand 5; [ $R -ne 0 ] || init=pbc
        rand 3; [ $R -ne 0 ] || { pick '' ' --up 0.6'; jam="--jam-fraction$P"; }
    fi
    pick 20 30 50 80; L=$P
    rand 2
    if [ $init = pbc ] || [ $R -eq 0 ]; then
        rand 5; n=$((R + 1)) grid=
        while [ $n -gt 0 ]; do
            if [ $init = pbc ]; then rand 20; v=$((2 * R + 2))
            else rand $((2 * L - 1)); v=$((R + 1)); fi
            grid="$grid${grid:+,}$v" n=$((n - 1))
        done
        grid="--N $grid"
        [ $init = random ] || { rand 2; [ $R -eq 0 ] && [ $engine != multispin ] && L=; } || :
    else
        pick 10 20 50 100; a=$P; pick 10 20 50; st=$P; rand 7; rand_b=$((a + st * (R + 1)))
        rand 2; [ $R -eq 0 ] || rand_b=$((rand_b + st / 2)) # a b no step reaches
        grid="--rho $(milli $a):$(milli $rand_b):$(milli $st)"
    fi
    rand 3; n=$((R + 1)) fl=
    while [ $n -gt 0 ]; do pick 0 0.01 0.1 0.3 1; fl="$fl${fl:+,}$P" n=$((n - 1)); done
    if [ $model = sca ]; then
        rand 180; mcs=$((R + 20))
        rand 3; [ $R -ne 0 ] || { rand 30; burn=$R; }
        rand 3
        case $R in
        1) rand 3; eb="--replicas $((R + 2))" ;;
        2) rand 4; eb="--batches $((R + 2))" ;;
        esac
    elif [ $model = langevin ]; then
        rand 2000; steps=$((R + 500)); pick 0.5 1; dt=$P
    fi
    rand 4; [ $R -ne 0 ] || seed=$((rng % 100000))
    rand 5; [ $R -ne 0 ] || { pick 0.9 0.8; Q=$P; }
    rand 5; [ $R -ne 0 ] || { pick 0.3 0.1; q=$P; }
    rand 5; [ $model = sca ] || [ $R -ne 0 ] || { pick 0.2 0.5; gamma=$P; }
}

# milli N: N thousandths as a decimal.
milli() { printf '%d.%03d' $(($1 / 1000)) $(($1 % 1000)); }

# mcs as given: 120 sometimes as 12e1 (the key must make it 120).
mcs_text() {
    if [ $((mcs % 10)) -eq 0 ] && [ $((rng % 3)) -eq 0 ]; then echo "$((mcs / 10))e1"
    else echo "$mcs"; fi
}

flags() {
    printf '%s --f %s' "$grid" "$fl"
    [ -z "$L" ] || printf ' --L %s' "$L"
    [ $model = sca ] || printf ' --model %s' $model
    if [ $model = sca ]; then
        printf ' --mcs %s --engine %s' "$(mcs_text)" $engine
        [ $init = random ] || printf ' --init pbc'
        [ -z "$burn" ] || printf ' --burn %s' "$burn"
        [ -z "$eb" ] || printf ' %s' "$eb"
        [ -z "$jam" ] || printf ' %s' "$jam"
    fi
    [ -z "$steps" ] || printf ' --steps %s --dt %s' "$steps" "$dt"
    [ -z "$seed" ] || printf ' --seed %s' "$seed"
    [ -z "$Q" ] || printf ' --Q %s' "$Q"
    [ -z "$q" ] || printf ' --q %s' "$q"
    [ -z "$gamma" ] || printf ' --Gamma %s' "$gamma"
}

# respell: the same sweep's flags written otherwise, into F1B: in reverse
# order, as --name=value, every default given, numbers with a trailing zero
# or an exponent, a --rho range to an end it does not reach.
respell() {
    set -- --f="$(echo "$fl" | awk -F, '{ for (i = 1; i <= NF; i++)
        printf "%s%s%s", (i > 1 ? "," : ""), $i, ($i ~ /\./ ? "0" : ".0") }')"
    case $grid in
    --N*) set -- "$@" --N="${grid#--N }" ;;
    *) r=${grid#--rho }; set -- "$@" --rho="${r%%:*}0:${r#*:}" ;;
    esac
    if [ $model != sca ] || [ $init = random ] || [ -n "$L" ]; then set -- "$@" --L=${L:-500}; fi
    set -- "$@" --seed="${seed:-1}e0" --Q="${Q:-0.95}0" --q="${q:-0.25}0" --model=$model
    if [ $model = sca ]; then
        set -- "$@" --mcs="${mcs}e0" --burn="${burn:-0}" --engine=$engine --init=$init
        case $eb in --*) set -- "$@" "${eb%% *}=${eb#* }" ;; esac
        case $jam in
        *--up*) set -- "$@" --jam-fraction --up=6/10 --down=2/6 ;;
        --*) set -- "$@" --jam-fraction --up=0.7500 ;;
        esac
    else
        set -- "$@" --Gamma="${gamma:-0.245}0"
    fi
    [ -z "$steps" ] || set -- "$@" --steps="${steps}e0" --dt="$dt"
    F1B=
    for w in "$@"; do F1B="$w${F1B:+ }$F1B"; done
}

# mutate: one flag of the sweep changed, the tricky ones first in line: the
# replicas doubled and the MCS halved (the mcs column stays), the batches, the
# seed, one more MCS, the f list, the grid, the engine, Q, the burn-in, the
# jam fraction (added, or its --up changed).
mutate() {
    pick eb eb eb seed mcs f grid engine Q burn steps jam
    case $P in
    jam) case $jam in
        '') jam=--jam-fraction ;;
        *--up*) jam=--jam-fraction ;;
        *) jam="--jam-fraction --up 0.6" ;;
        esac ;;
    eb) case $eb in
        --replicas*) r=${eb#--replicas }
            if [ $((mcs % 2)) -eq 0 ]; then eb="--replicas $((r * 2))" mcs=$((mcs / 2))
            else eb="--replicas $((r + 1))"; fi ;;
        --batches*) eb="--batches $((${eb#--batches } + 1))" ;;
        *) eb="--batches 2" ;;
        esac ;;
    seed) seed=$((${seed:-1} + 1)) ;;
    mcs) mcs=$((${mcs:-100} + 1)) ;;
    f) fl="$fl,0.05" ;;
    grid) case $grid in --N*) grid="$grid,2" ;; *) grid="${grid%%:*}:0.9:${grid##*:}" ;; esac ;;
    engine) case $engine in multispin) engine=sequential ;; *) engine=multispin ;; esac ;;
    Q) Q=0.7 ;;
    burn) burn=$((${burn:-0} + 3)) ;;
    steps) steps=$((${steps:-1000} + 1)) ;;
    esac
}

# run OUT FLAGS...: the uninterrupted run's bytes into OUT; status 2 (bad
# flags) is passed on, anything else fails the script.
run() {
    out=$1
    shift
    rc=0
    # shellcheck disable=SC2086
    "$AJ" sweep "$@" >"$out" 2>"$T/run.err" || rc=$?
    [ $rc -eq 0 ] || [ $rc -eq 2 ] || { cat "$T/run.err" >&2; exit 1; }
    return $rc
}

# --- what resume must do with a file -------------------------------------------
# oracle FILE FULL HEADS: yes when --resume FILE of the run that prints FULL
# (HEADS lines before its rows) must be accepted, no when it must be refused.
# Accepted: every complete line of FILE is FULL's line there, FILE has no
# more lines than FULL, and a last line cut short is a start of a head line
# or a row's (which then runs again).
oracle() {
    e=0
    if [ ! -s "$1" ] || [ "$(tail -c 1 "$1" | od -An -tx1 | tr -d ' ')" = 0a ]; then e=1; fi
    awk -v full="$2" -v heads="$3" -v ends=$e '
    BEGIN { while ((getline l < full) > 0) row[++n] = l }
    { line[++k] = $0 }
    END {
        v = "yes"
        for (i = 1; i <= k; i++) {
            if (i > n) v = "no"
            else if (i < k || ends) { if (line[i] != row[i]) v = "no" }
            else if (i <= heads && substr(row[i], 1, length(line[i])) != line[i]) v = "no"
        }
        print v
    }' "$1"
}

# resumed NAME FILE FULL HEADS FLAGS...: --resume FILE with FLAGS, checked
# against the oracle: accepted and then FULL's bytes, or refused (status 1,
# a message) and FILE as it was.
resumed() {
    name=$1 file=$2 full=$3 heads=$4
    shift 4
    want=$(oracle "$file" "$full" "$heads")
    cp "$file" "$T/before"
    rand 2
    rc=0
    "$AJ" sweep "$@" --jobs $((R + 1)) --resume "$file" >"$T/res.out" 2>"$T/res.err" || rc=$?
    if [ "$want" = yes ]; then
        ok_=no
        if [ $rc -eq 0 ] && cmp -s "$file" "$full" && [ ! -s "$T/res.out" ]; then ok_=yes; fi
        expect "$name: accepted, the uninterrupted run's bytes" $ok_ \
            "status $rc: $(head -c 300 "$T/res.err"); $(cmp "$file" "$full" 2>&1 | head -n 1)"
    else
        ok_=no
        if [ $rc -eq 1 ] && cmp -s "$file" "$T/before" && [ -s "$T/res.err" ]; then ok_=yes; fi
        expect "$name: refused, the file left as it was" $ok_ \
            "status $rc: $(head -c 300 "$T/res.err")"
    fi
}

# lines_of FILE A B: lines A .. B of FILE (none when B < A).
lines_of() { [ "$3" -lt "$2" ] || sed -n "$2,$3p" "$1"; }

# cut FILE: its first R bytes, R random (0 .. its size).
cut_random() { rand $(($(wc -c <"$1") + 1)); head -c "$R" "$1"; }

# killed NAME FULL HEADS FLAGS...: the run with --resume, killed with SIGKILL
# at random times (one to three times), then resumed to its end.
killed() {
    name=$1 full=$2
    shift 3
    rm -f "$T/k.csv"
    rand 3
    n=$((R + 1))
    while [ $n -gt 0 ]; do
        rand 2
        "$AJ" sweep "$@" --jobs $((R + 1)) --resume "$T/k.csv" 2>/dev/null &
        pid=$!
        rand $((ms * 2 / 3 + 1))
        sleep "$(milli $((R + 1)))"
        kill -KILL $pid 2>/dev/null || :
        wait $pid 2>/dev/null || :
        n=$((n - 1))
    done
    cmp -s "$T/k.csv" "$full" || midway=$((midway + 1))
    rc=0
    "$AJ" sweep "$@" --resume "$T/k.csv" 2>"$T/k.err" || rc=$?
    ok_=no
    if [ $rc -eq 0 ] && cmp -s "$T/k.csv" "$full"; then ok_=yes; fi
    expect "$name: killed and resumed, the uninterrupted run's bytes" $ok_ \
        "status $rc: $(head -c 300 "$T/k.err")"
}

# --- the cases ---------------------------------------------------------------------
start=$(date +%s)
case=0
while [ $case -lt "$cases" ]; do
    F2=
    gen
    F1=$(flags)
    # shellcheck disable=SC2086
    run "$T/f1.csv" $F1 || continue # flags that do not go together: draw again
    case=$((case + 1))
    respell
    # shellcheck disable=SC2086
    run "$T/f1b.csv" $F1B || :
    ok_=no
    ! cmp -s "$T/f1.csv" "$T/f1b.csv" || ok_=yes
    expect "the flags written otherwise print the same bytes" $ok_ "as: $F1B"
    # The same sweep, longer, for the runs killed mid-way: its MCS (or
    # steps) times 4, 16, ... until a run takes 0.2 s; killed in its first
    # two thirds.
    m0=$mcs s0=$steps
    rand 4
    if [ $R -eq 0 ] && [ $model != stationary ]; then
        kills=$((kills + 1))
        ms=0
        while [ $ms -lt 200 ] && [ "${mcs:-$steps}" -lt 20000000 ]; do
            [ -z "$mcs" ] || mcs=$((mcs * 4))
            [ -z "$steps" ] || steps=$((steps * 4))
            FS=$(flags)
            t0=$(date +%s%N)
            # shellcheck disable=SC2086
            run "$T/fs.csv" $FS
            ms=$((($(date +%s%N) - t0) / 1000000))
        done
        # shellcheck disable=SC2086
        killed "kill" "$T/fs.csv" 1 $FS
    fi
    mcs=$m0 steps=$s0
    mutate
    F2=$(flags)
    # shellcheck disable=SC2086
    run "$T/f2.csv" $F2 || F2=

    # A file cut anywhere resumes to the whole run.
    cut_random "$T/f1.csv" >"$T/p.csv"
    # shellcheck disable=SC2086
    resumed "cut" "$T/p.csv" "$T/f1.csv" 1 $F1
    cut_random "$T/f1.csv" >"$T/p.csv"
    # shellcheck disable=SC2086
    resumed "cut, resumed with the flags written otherwise" "$T/p.csv" "$T/f1.csv" 1 $F1B
    if [ -n "$F2" ]; then
        # The other flags' file cut anywhere, resumed with these.
        cut_random "$T/f2.csv" >"$T/p.csv"
        # shellcheck disable=SC2086
        resumed "other flags' file" "$T/p.csv" "$T/f1.csv" 1 $F1
        # A mix: the first a lines of one run, the next of the other, maybe
        # a start of one more line; resumed with either flags.
        n1=$(wc -l <"$T/f1.csv") n2=$(wc -l <"$T/f2.csv")
        rand $((n1 + 1)); a=$R
        rand $((n2 + 1)); b=$R
        { lines_of "$T/f1.csv" 1 $a; lines_of "$T/f2.csv" $((a + 1)) $b; } >"$T/mix.csv"
        rand 2
        [ $R -eq 0 ] || lines_of "$T/f2.csv" $((b + 1)) $((b + 1)) | head -c 30 >>"$T/mix.csv"
        cp "$T/mix.csv" "$T/mix2.csv"
        # shellcheck disable=SC2086
        resumed "a mix, resumed with the first flags" "$T/mix.csv" "$T/f1.csv" 1 $F1
        # shellcheck disable=SC2086
        resumed "a mix, resumed with the other flags" "$T/mix2.csv" "$T/f2.csv" 1 $F2
    fi

    # One case in two: split into m parts, each made whole, cut and resumed,
    # or with two processes; merged in a random order.
    rand 2
    [ $R -eq 0 ] || continue
    splits=$((splits + 1))
    rand 4; m=$((R + 1))
    k=0 order=
    while [ $k -lt $m ]; do
        # shellcheck disable=SC2086
        run "$T/s$k.csv" $F1 --shard $k/$m
        pick "$F1" "$F1B"
        FK=$P
        pick whole cut jobs
        case $P in
        whole) # shellcheck disable=SC2086
            "$AJ" sweep $FK --shard $k/$m >"$T/part$k.csv" ;;
        cut) cut_random "$T/s$k.csv" >"$T/part$k.csv"
            # shellcheck disable=SC2086
            resumed "part $k/$m cut" "$T/part$k.csv" "$T/s$k.csv" 2 $FK --shard $k/$m ;;
        jobs) # shellcheck disable=SC2086
            "$AJ" sweep $FK --shard $k/$m --jobs 2 >"$T/part$k.csv" ;;
        esac
        rand 2
        if [ $R -eq 0 ]; then order="$order $T/part$k.csv"; else order="$T/part$k.csv $order"; fi
        k=$((k + 1))
    done
    rc=0
    # shellcheck disable=SC2086
    "$AJ" merge $order >"$T/merged.csv" 2>"$T/merge.err" || rc=$?
    ok_=no
    if [ $rc -eq 0 ] && cmp -s "$T/merged.csv" "$T/f1.csv"; then ok_=yes; fi
    expect "the $m parts merged, the unsplit run's bytes" $ok_ \
        "status $rc: $(head -c 300 "$T/merge.err")"
    # A part of the other flags' sweep in place of one of two or more:
    # refused unless its tag is the same (the same sweep, in the key's fixed
    # form).
    if [ -n "$F2" ] && [ $m -gt 1 ]; then
        rand $m; j=$R
        # shellcheck disable=SC2086
        run "$T/o$j.csv" $F2 --shard $j/$m
        same_tag=no
        [ "$(head -n 1 "$T/o$j.csv")" != "$(head -n 1 "$T/s$j.csv")" ] || same_tag=yes
        set --
        k=0
        while [ $k -lt $m ]; do
            if [ $k -eq $j ]; then set -- "$@" "$T/o$j.csv"; else set -- "$@" "$T/s$k.csv"; fi
            k=$((k + 1))
        done
        rc=0
        "$AJ" merge "$@" >"$T/merged.csv" 2>"$T/merge.err" || rc=$?
        if [ $same_tag = yes ]; then
            ok_=no
            if [ $rc -eq 0 ] && cmp -s "$T/merged.csv" "$T/f1.csv"; then ok_=yes; fi
            expect "a part of the same sweep written otherwise merges" $ok_ \
                "status $rc: $(head -c 300 "$T/merge.err")"
        else
            ok_=no
            if [ $rc -eq 1 ] && [ ! -s "$T/merged.csv" ]; then ok_=yes; fi
            expect "a part of another sweep is refused" $ok_ "status $rc"
        fi
    fi
    # Two rows of a part swapped: refused, unless the two have the same
    # parameter columns (a point given twice), which no check can tell apart.
    rand $m; j=$R
    nr=$(($(wc -l <"$T/s$j.csv") - 2))
    if [ $nr -ge 2 ]; then
        rand $nr; x=$((R + 3)); rand $nr; y=$((R + 3))
        awk -v x=$x -v y=$y '{ l[NR] = $0 } END { t = l[x]; l[x] = l[y]; l[y] = t
            for (i = 1; i <= NR; i++) print l[i] }' "$T/s$j.csv" >"$T/sw.csv"
        px=$(sed -n "${x}p" "$T/s$j.csv" | cut -d, -f1-11)
        py=$(sed -n "${y}p" "$T/s$j.csv" | cut -d, -f1-11)
        if [ "$px" != "$py" ]; then
            set --
            k=0
            while [ $k -lt $m ]; do
                if [ $k -eq $j ]; then set -- "$@" "$T/sw.csv"; else set -- "$@" "$T/s$k.csv"; fi
                k=$((k + 1))
            done
            rc=0
            "$AJ" merge "$@" >"$T/merged.csv" 2>"$T/merge.err" || rc=$?
            ok_=no
            if [ $rc -eq 1 ] && [ ! -s "$T/merged.csv" ]; then ok_=yes; fi
            expect "a part with rows $((x - 2)) and $((y - 2)) swapped is refused" $ok_ "status $rc"
        fi
    fi
done
echo "property: $cases cases ($kills killed and resumed, $midway of them stopped mid-way;" \
    "$splits split and merged), seed ${PROPERTY_SEED:-1}, $(($(date +%s) - start)) s"
tally
