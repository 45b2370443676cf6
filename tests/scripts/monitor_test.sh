#!/bin/sh
# monitor_test.sh - antjam monitor's line parser, read through stdin (protocol 2
# and protocol 1 lines, corrupted lines, commands and their replies), and its
# flags and devices.
#   usage: sh tests/scripts/monitor_test.sh build/host/antjam
# Prints "ok - name" or "FAIL - name" per check, then "N passed, M failed";
# exits 1 when any check failed.
set -eu

USAGE="path-to-antjam"
. "$(dirname "$0")/monitor_lib.sh"

# --- the parser, through stdin --------------------------------------------------
mon - --csv "$T/rec.csv" <"$T/session"
check "a clean session: exit 0 at the end line" [ "$rc" -eq 0 ]
check "a clean session: every record and the end line printed as antjam sca prints them" \
    cmp -s "$T/out" "$T/host"
check "a clean session: 11 accepted, 0 bad, 0 other (banner, echo, replies are not 'other')" \
    summary 11 0 0
check "--csv: a header (t and the fields) and one row per record, the host's values" \
    cmp -s "$T/rec.csv" "$T/host.csv"

# One byte changed in the t=100 line (a digit of v), injected with sed.
sed '/^t=100 /s/v=0\.8433/v=0.8443/' "$T/session" >"$T/corrupt"
if cmp -s "$T/session" "$T/corrupt"; then fail "the corruption was injected"; fi
mon - --csv "$T/rec.csv" <"$T/corrupt"
if [ "$rc" -eq 0 ] && summary 10 1 0 && ! grep -q '^t=100 ' "$T/out" &&
    [ "$(grep -c '^t=' "$T/out")" -eq 9 ] && ! grep -q '^100,' "$T/rec.csv"; then
    ok "one corrupted digit: the line is dropped by its checksum and counted as bad"
else
    fail "one corrupted digit: the line is dropped by its checksum and counted as bad" \
        "status $rc; $(cat "$T/err")"
fi
# Two adjacent digits swapped (v=0.8433 to v=0.8343), and the same bit flipped
# in two digits (J=0.0500 to J=0.1510, bit 0 of two bytes): version 1's XOR
# let both through; the CRC must not.
sed '/^t=100 /s/v=0\.8433/v=0.8343/' "$T/session" >"$T/corrupt"
mon - <"$T/corrupt"
expect "two adjacent digits swapped: the line is a bad checksum" \
    '! cmp -s "$T/session" "$T/corrupt" && [ $rc -eq 0 ] && summary 10 1 0'
sed '/^t=100 /s/J=0\.0500/J=0.1510/' "$T/session" >"$T/corrupt"
mon - <"$T/corrupt"
expect "the same bit flipped in two digits: the line is a bad checksum" \
    '! cmp -s "$T/session" "$T/corrupt" && [ $rc -eq 0 ] && summary 10 1 0'

# A recording of a protocol 1 board: read by its XOR, as before.
mon - --csv "$T/rec.csv" <"$T/session1"
expect "protocol=1 in the banner: version 1's *hh lines read, the host's records and CSV" \
    '[ $rc -eq 0 ] && cmp -s "$T/out" "$T/host" && cmp -s "$T/rec.csv" "$T/host.csv" &&
     summary 11 0 0'
sed '/^t=100 /s/v=0\.8433/v=0.8443/' "$T/session1" >"$T/corrupt"
mon - <"$T/corrupt"
expect "protocol=1: one corrupted digit is still a bad checksum" '[ $rc -eq 0 ] && summary 10 1 0'
# A real recording of protocol 1: the uno's first 35 view lines of the demo
# under simavr, as docs/demo/uno-demo.txt held them before version 2.
REC=$(dirname "$0")/../recorded/uno-demo-v1.txt
printf 'demo\n' | "$AJ" console | grep -a -m 35 ' t=[0-9]* J=' |
    sed 's/^[^ ]* //; s/\*[0-9A-F]*$//' >"$T/demo.want"
mon - <"$REC"
expect "a recorded protocol 1 session (the uno's demo): its 35 view lines read as the host's" \
    '[ $rc -eq 1 ] && summary 35 0 0 && cmp -s "$T/out" "$T/demo.want"'
sed '20s/J=0\.0625/J=0.0626/' "$REC" >"$T/corrupt"
mon - <"$T/corrupt"
expect "the recorded protocol 1 session with a digit changed: that line is a bad checksum" \
    '! cmp -s "$REC" "$T/corrupt" && [ $rc -eq 1 ] && summary 34 1 0'
# Without a banner the lines are read as version 2, or as --protocol says.
grep -v '^antjam ' "$T/session1" >"$T/nobanner1"
mon - <"$T/nobanner1"
expect "version 1 lines with no banner: other lines, not data, under version 2" \
    '[ $rc -eq 1 ] && summary 0 0 11 && [ ! -s "$T/out" ]'
mon - --protocol 1 <"$T/nobanner1"
expect "--protocol 1: version 1 lines with no banner read" \
    '[ $rc -eq 0 ] && summary 11 0 0 && cmp -s "$T/out" "$T/host"'
mon - --protocol 1 <"$T/session"
expect "--protocol 1, then a banner with protocol=2: the banner's version holds" \
    '[ $rc -eq 0 ] && summary 11 0 0 && cmp -s "$T/out" "$T/host"'
# (the first 8 lines of the version 1 session end with its t=20 line)
{ head -n 8 "$T/session1"; printf '\r\n'; cat "$T/session"; } >"$T/both"
{ head -n 1 "$T/host"; cat "$T/host"; } >"$T/both.want"
mon - <"$T/both"
expect "a board of protocol 1, then one of protocol 2 (a new banner): each read by its own" \
    '[ $rc -eq 0 ] && summary 12 0 0 && cmp -s "$T/out" "$T/both.want"'
sed 's/protocol=2/protocol=7/' "$T/session" >"$T/proto7"
mon - <"$T/proto7"
expect "protocol=7: said on stderr, and no line taken for data" \
    '[ $rc -eq 1 ] && [ ! -s "$T/out" ] && summary 0 0 11 &&
     grep -q "protocol=7, which this monitor cannot read" "$T/err"'
for v in 0 3 x; do
    mon - --protocol "$v" <"$T/session"
    expect "--protocol $v: refused, exit 2, with a message" \
        '[ $rc -eq 2 ] && grep -q -- "--protocol" "$T/err" && [ ! -s "$T/out" ]'
done

# A byte with the high bit set (a UART framing error, say) injected with printf.
hi=$(printf '\202')
{
    ck "t=20 J=0.0000 v=0.3253 S=2.38 n=4.3" | sed "s/S=2/S=$hi/"
    printf 't=40 J=0.0500 v=0.4507 S=2.74 n=5.4*\261\262\263\264\r\n'
    ck "end mcs=40 J=0.1 v=0.3 S=2.5 n_bar=4.8 T_leaving=inf flux_events=2 moves=10 leaving_events=0"
} >"$T/binary"
mon - <"$T/binary"
check "a non-ASCII byte in a line is a bad checksum, or other where it hits the *hh" \
    summary 1 1 1

# Every single-byte change of one line, at every position, is refused.
good="t=120 J=0.2000 v=0.9453 S=2.77 n=4.8"
full=$(ck "$good" | tr -d '\r\n')
len=${#full}
accepted=0
i=1
while [ "$i" -le "$len" ]; do
    c=$(printf '%s' "$full" | cut -c "$i")
    if [ "$c" = 7 ]; then r=3; else r=7; fi
    pre=
    if [ "$i" -gt 1 ]; then pre=$(printf '%s' "$full" | cut -c "1-$((i - 1))"); fi
    printf '%s%s%s\r\n' "$pre" "$r" "$(printf '%s' "$full" | cut -c "$((i + 1))-")" >"$T/one"
    mon - <"$T/one"
    if ! summary 0 1 0 && ! summary 0 0 1; then accepted=$((accepted + 1)); fi
    i=$((i + 1))
done
check "every one of the $len single-byte changes of a line is refused (bad or other)" \
    [ "$accepted" -eq 0 ]

# Lines that are not data: each counted once as other, none accepted.
{
    ck "t=200 J=0.1.0 v=0.9360 S=2.80 n=4.9" # a value with two points
    ck "t=200  J=0.1000"                      # two spaces
    ck "t=2e2 J=0.1000"                       # t is not a whole number
    ck "t=200 J=0.1000 J=0.2000"              # a key twice
    ck "t=200"                                # no field besides t
    ck "J=0.1000 t=200"                       # t not first
    ck "t=200 J=-0.1"                         # a sign
    ck "t=200 J=0x10"                         # hexadecimal
    ck "hello"                                # checksummed, but no stats line
    ck "t=2000 n=52.31 J=0.0217" | tr F f            # lowercase hex (*9F1C is right)
    ck1 "t=2000 n=52.31 J=0.0217"                    # version 1's *hh, no banner
    printf 't=200 J=0.1000 v=0.9360 S=2.80 n=4.9\r\n'  # no checksum (old firmware)
    printf 'J:0.1000 v:\r\n'                          # plot format, a value missing
    printf 'J:0.1000 J:0.2000\r\n'                    # plot format, a label twice
    printf 'J:0.1000  v:0.9360\r\n'                   # plot format, two spaces
    printf '0.1000 0.9360 2.80 4.9\r\n'               # plot values with no header
    printf '%0600d*0000\r\n' 0                         # longer than any protocol line
    printf '\001\002\003\r\n'                          # control bytes
    ck "200,0.1000,0.9360,2.80,4.9"                   # a csv row with no header
} >"$T/other"
n_other=$(grep -c '' "$T/other")
mon - <"$T/other"
if [ "$rc" -eq 1 ] && summary 0 0 "$n_other" && [ ! -s "$T/out" ]; then
    ok "$n_other malformed lines: all counted as other, none accepted"
else
    fail "$n_other malformed lines: all counted as other, none accepted" "$(cat "$T/err")"
fi

# csv format: a header, rows, the end row; and the Langevin model's lines.
{
    ck "t,J,v,S,n"
    ck "20,0.0000,0.3253,2.38,4.3"
    ck "40,0.0000,0.4507,2.74,5.4"
    ck "end,0.000000,0.388000,2.5600,4.850"
} >"$T/csv_in"
mon - --csv "$T/rec.csv" <"$T/csv_in"
if [ "$rc" -eq 0 ] && summary 4 0 0 && [ "$(cat "$T/out")" = "t=20 J=0.0000 v=0.3253 S=2.38 n=4.3
t=40 J=0.0000 v=0.4507 S=2.74 n=5.4
end J=0.000000 v=0.388000 S=2.5600 n=4.850" ] && [ "$(cat "$T/rec.csv")" = "t,J,v,S,n
20,0.0000,0.3253,2.38,4.3
40,0.0000,0.4507,2.74,5.4" ]; then
    ok "csv format: header, rows and end row read with their column names"
else
    fail "csv format: header, rows and end row read with their column names" \
        "$(cat "$T/out" "$T/err")"
fi
{
    ck "t=2000 n=52.31 J=0.0217"
    ck "t=4000 n=52.40 J=0.0219"
    ck "end steps=4000 n_bar=52.355 J=0.021800"
} >"$T/lgv"
mon - --csv "$T/rec.csv" <"$T/lgv"
if [ "$rc" -eq 0 ] && summary 3 0 0 && [ "$(head -n 1 "$T/rec.csv")" = "t,n,J" ] &&
    [ "$(tail -n 1 "$T/out")" = "end steps=4000 n_bar=52.355 J=0.021800" ]; then
    ok "Langevin lines: t, n, J records and the end line"
else
    fail "Langevin lines: t, n, J records and the end line" "$(cat "$T/out" "$T/err")"
fi

# view format: the picture is skipped, its t, J, S, n are the record (plain
# or in colour), the end line as ever; a changed picture is a bad checksum.
VIEW_SET='set L 16\nset N 6\nset seed 3\nset mcs 100\nset every 10\nset format view\n'
# the records have no v; the end line is the text one
"$AJ" sca --L 16 --N 6 --seed 3 --mcs 100 --every 10 |
    sed '/^t=/s/ v=[^ ]*//' >"$T/view.want"
sed -n 's/^t=\([^ ]*\) J=\([^ ]*\) S=\([^ ]*\) n=\([^ ]*\)$/\1,\2,\3,\4/p' "$T/view.want" |
    sed '1i t,J,S,n' >"$T/view.csv"
for colour in off on; do
    printf "${VIEW_SET}set color $colour\nrun\n" | "$AJ" console >"$T/view_in"
    mon - --csv "$T/rec.csv" <"$T/view_in"
    if [ "$rc" -eq 0 ] && summary 11 0 0 && cmp -s "$T/out" "$T/view.want" &&
        cmp -s "$T/rec.csv" "$T/view.csv"; then
        ok "view format, color $colour: 10 view lines read as t, J, S, n records, then the end line"
    else
        fail "view format, color $colour: 10 view lines read as t, J, S, n records, then the end line" \
            "status $rc; $(cat "$T/err"; diff "$T/view.want" "$T/out" | head -n 5)"
    fi
done
printf "${VIEW_SET}run\n" | "$AJ" console | sed '/ t=30 /s/\./X/' >"$T/view_in"
mon - <"$T/view_in"
check "view format: a changed character in the picture is a bad checksum" summary 10 1 0
# A byte of a view line's picture turned into LF or CR cuts the line, and its
# rest is a view line of a narrower picture under the whole line's checksum,
# which passes 1 time in 65536. Here the rest is given a checksum that holds:
# on a CR LF line (a board's), a line after a CR or LF alone is not data.
printf "${VIEW_SET}run\n" | "$AJ" console | sed 's/$/\r/' >"$T/view_crlf"
for end in LF CR; do
    if [ "$end" = LF ]; then e='\n'; else e='\r'; fi
    while IFS= read -r line; do
        case $line in
        *" t=30 "*)
            rest=$(printf '%s' "$line" | cut -c 4- | sed 's/\*[0-9A-F]*.$//')
            printf '%s'"$e" "$(printf '%s' "$line" | cut -c 1-2)"
            ck "$rest" ;;
        *) printf '%s\n' "$line" ;;
        esac
    done <"$T/view_crlf" >"$T/view_cut"
    mon - <"$T/view_cut"
    # (its first two characters are a line of their own: other)
    expect "a CR LF stream, a picture byte turned into $end: the rest of the line is not data" \
        '[ $rc -eq 0 ] && summary 10 1 1 && ! grep -q "^t=30 " "$T/out"'
done

# The end of input, an ERR reply, a timeout.
head -n 12 "$T/session" >"$T/cut"
mon - <"$T/cut"
check "input that ends before the end line: exit 1, 'device closed'" \
    sh -c "[ $rc -eq 1 ] && grep -qx 'antjam monitor: -: device closed before the end line' '$T/err'"
# The end line corrupted: the run's OK done ends the monitor, with the reason.
sed '/^end /s/n_bar=5/n_bar=6/' "$T/session" >"$T/corrupt"
mon - <"$T/corrupt"
expect "the end line corrupted, then OK done: exit 1 there, 'no end line read'" \
    '! cmp -s "$T/session" "$T/corrupt" && [ $rc -eq 1 ] && summary 10 1 0 &&
     grep -qx "antjam monitor: -: the run ended (OK done) with no end line read: it was corrupted or lost" "$T/err"'
printf '> set f 2\r\n%s\r\n' "$E_RANGE" >"$T/errin"
mon - <"$T/errin"
check "an ERR reply: exit 1 and the reply on stderr" \
    sh -c "[ $rc -eq 1 ] && grep -qx 'antjam monitor: -: $E_RANGE' '$T/err'"
# A pipe that stays open, silent, for longer than the timeout.
(sleep 3; printf 'x\r\n') | {
    st=0
    "$AJ" monitor - --timeout 0.5 >"$T/out" 2>"$T/err" || st=$?
    echo "$st" >"$T/rc"
}
if [ "$(cat "$T/rc")" -eq 1 ] && grep -qx 'antjam monitor: -: timeout: no end line within 0.5 s' "$T/err"
then ok "--timeout 0.5: exit 1 with a clear message"
else fail "--timeout 0.5: exit 1 with a clear message" "$(cat "$T/err")"; fi
# A positive timeout below the millisecond waits a millisecond, not for ever
# (0.0004 s rounded to 0 ms, which is "wait for ever"). /dev/zero never ends
# a line; timeout(1) stops a monitor that would wait for ever.
for t in 0.0004 4e-10; do
    rc=0
    timeout 10 "$AJ" monitor /dev/zero --timeout "$t" >"$T/out" 2>"$T/err" || rc=$?
    check "--timeout $t on /dev/zero: a timeout within 10 s, exit 1, not a wait for ever" \
        sh -c "[ $rc -eq 1 ] && grep -qx 'antjam monitor: /dev/zero: timeout: no end line within $t s' '$T/err'"
done

# --- plot format: no checksum, no end line -------------------------------------------
# The console's plot run, label:value pairs: each line a record, OK done its end.
printf 'set format plot\nset mcs 200\nset every 20\nrun\n' | "$AJ" console >"$T/plot"
# (J per 1000 MCS and v in hundredths: Jx1000 and vx100, as they are).
{ echo "Jx1000,vx100,S,n"; grep '^Jx1000:' "$T/plot" | tr -d '\r' | head -n 10 |
    sed 's/^Jx1000:\([^ ]*\) vx100:\([^ ]*\) S:\([^ ]*\) n:\([^ ]*\)$/\1,\2,\3,\4/'; } >"$T/plot.csv.want"
grep '^Jx1000:' "$T/plot" | tr -d '\r' | head -n 10 | sed 's/:/=/g' >"$T/plot.want"
mon - --csv "$T/rec.csv" <"$T/plot"
expect "plot format: its 10 lines accepted as records (not other), exit 0 at OK done" \
    '[ $rc -eq 0 ] && summary 10 0 0 && cmp -s "$T/out" "$T/plot.want"'
expect "plot format: the CSV's columns are the lines' labels (Jx1000,vx100,S,n), their values" \
    'cmp -s "$T/rec.csv" "$T/plot.csv.want"'
# Other labels are columns like any other.
sed 's/^Jx1000:\([0-9.]*\) vx100:/J:\1 v:/' "$T/plot" >"$T/plot.other"
mon - --csv "$T/rec.csv" <"$T/plot.other"
expect "plot format with other labels (J:..., v:...): the CSV takes them as they are" \
    '[ $rc -eq 0 ] && summary 10 0 0 && [ "$(head -n 1 "$T/rec.csv")" = "J,v,S,n" ]'
# A header of labels right after OK running, then bare values in its order.
{
    printf 'antjam 0.1.0 board=uno clock=16000000 max_l=500 protocol=2\r\n> run\r\nOK running\r\n'
    printf 'Jx1000 vx100 S n\r\n0.0 32.53 2.38 4.3\r\n50.0 45.07 2.74 5.4\r\n'
    printf 'J v S n\r\n0.0 58.80 3.05 6.7\r\nOK done\r\n> '
} >"$T/plot.hdr"
mon - --csv "$T/rec.csv" <"$T/plot.hdr"
expect "plot format with a header: its labels are the columns, 3 rows under it, a later label line is other" \
    '[ $rc -eq 0 ] && summary 4 0 1 && [ "$(cat "$T/rec.csv")" = "Jx1000,vx100,S,n
0.0,32.53,2.38,4.3
50.0,45.07,2.74,5.4
0.0,58.80,3.05,6.7" ] && [ "$(head -n 1 "$T/out")" = "Jx1000=0.0 vx100=32.53 S=2.38 n=4.3" ]'

# Live view on a terminal (tests/scripts/monitor_view_test.sh checks it in full):
# t and the state, then n and J each with its value, sparkline and scale.
if command -v script >/dev/null 2>&1; then
    script -qc "'$AJ' monitor - <'$T/session'" /dev/null >"$T/tty" 2>&1 || :
    if grep -q "$(printf '\r\033\\[K')t=200  jam state: N not known  bad=0" "$T/tty" &&
        grep -q "$(printf '\r\033\\[K')n *4\\.9  .*  0\\.\\.[0-9]" "$T/tty" &&
        grep -q "$(printf '\r\033\\[K')J *0\\.1000  .*  0\\.\\.0\\.2000" "$T/tty" &&
        grep -q "$(printf '\342\226\201')" "$T/tty"; then
        ok "on a terminal: t, the state, and n and J redrawn in place with a sparkline and a scale"
    else
        fail "on a terminal: t, the state, and n and J redrawn in place with a sparkline and a scale" \
            "$(od -c "$T/tty" | tail -n 5)"
    fi
else
    ok "on a terminal: skipped (no script(1) to give the monitor a terminal)"
fi

# --- flags and devices ------------------------------------------------------------
mon --help
missing=
for fl in baud send csv timeout duration show protocol help; do grep -q -- "--$fl" "$T/out" || missing="$missing $fl"; done
check "--help exits 0 and lists every flag${missing:+ (missing:$missing)}" \
    sh -c "[ $rc -eq 0 ] && [ -z '$missing' ]"
mon "$T/ttyUSB9"
check "a missing device: exit 2, 'antjam monitor: DEVICE: No such file or directory'" \
    sh -c "[ $rc -eq 2 ] && [ \"\$(cat '$T/err')\" = 'antjam monitor: $T/ttyUSB9: No such file or directory' ]"
# A DEVICE that cannot be opened leaves the --csv file as it was.
printf 'kept\n' >"$T/kept.csv"
mon "$T/ttyUSB9" --csv "$T/kept.csv"
expect "a missing device with --csv: exit 2, the CSV file untouched" \
    '[ $rc -eq 2 ] && [ "$(cat "$T/kept.csv")" = kept ]'
mkdir "$T/dir"
mon "$T/dir" --csv "$T/kept.csv"
expect "a directory as DEVICE: exit 2, 'Is a directory', the CSV file untouched" \
    '[ $rc -eq 2 ] && [ "$(cat "$T/err")" = "antjam monitor: $T/dir: Is a directory" ] &&
     [ "$(cat "$T/kept.csv")" = kept ]'
mon - --timeout -1 </dev/null
expect "--timeout -1: exit 2, 'it cannot be negative'" \
    '[ $rc -eq 2 ] && [ "$(cat "$T/err")" = "antjam monitor: --timeout: number out of range (got '"'"'-1'"'"'; it cannot be negative)" ]'
mon - --baud 12345 </dev/null
check "--baud 12345: refused, exit 2, the supported speeds listed" \
    sh -c "[ $rc -eq 2 ] && grep -q 'unsupported speed 12345 (one of .*115200' '$T/err'"
mon - --send run </dev/null
check "--send with - (stdin): refused, exit 2" [ "$rc" -eq 2 ]
# A command longer than the console's line (63 characters) is refused before
# anything is sent: the board would answer ERR 6 only after its CR LF.
long=$(printf 'set seed %0291d' 1)
: >"$T/dev"
mon "$T/dev" --send 'set mcs 10' --send "$long" --send run
check "--send with a command of 300 characters: refused, exit 2, the limit said, nothing sent" \
    sh -c "[ $rc -eq 2 ] && [ ! -s '$T/dev' ] && [ ! -s '$T/out' ] &&
           grep -q 'a command of 300 characters; the console takes lines of at most 63' '$T/err' &&
           [ \$(wc -c <'$T/err') -lt 300 ]"
mon "$T/dev" --send "$(printf 'set seed %055d' 1)"
expect "--send with a command of 64 characters: refused, exit 2" \
    '[ $rc -eq 2 ] && [ ! -s "$T/dev" ] && grep -q "of 64 characters" "$T/err"'
mon </dev/null
check "no DEVICE: exit 2" [ "$rc" -eq 2 ]


tally
