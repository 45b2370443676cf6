# monitor_lib.sh - what the monitor's checks (monitor_test.sh,
# monitor_pty_test.sh) share: the scratch folder and the emulator's stop,
# the console's ERR texts, lines checksummed as protocols 2 and 1 send them,
# the monitor's run and its closing line, and the host's reference run and
# a board's session of it. Sourced with USAGE set (the script's arguments
# after $0); takes the first, the antjam binary, into AJ and shifts it off.
if [ $# -lt 1 ] || [ ! -x "$1" ]; then
    echo "usage: $0 $USAGE" >&2
    exit 2
fi
AJ=$1
shift
# Bytes, not characters: the tests inject bytes that are not UTF-8.
LC_ALL=C
export LC_ALL
T=$(mktemp -d)
EMU_PID=
stop_emu() {
    if [ -n "$EMU_PID" ]; then
        kill "$EMU_PID" 2>/dev/null || :
        wait "$EMU_PID" 2>/dev/null || :
        EMU_PID=
    fi
}
trap 'stop_emu; rm -rf "$T"' EXIT
trap 'exit 1' HUP INT TERM
# A console's reply "ERR <code> <text>" as core/console/console.h defines it
# (CONSOLE_ERR_<name> and CONSOLE_ERR_<name>_TEXT).
CONSOLE_H=$(dirname "$0")/../../core/console/console.h
err_reply() {
    code=$(sed -n "s/^#define CONSOLE_ERR_$1 \([0-9][0-9]*\).*/\1/p" "$CONSOLE_H")
    text=$(sed -n "s/^#define CONSOLE_ERR_$1_TEXT \"\(.*\)\".*/\1/p" "$CONSOLE_H")
    if [ -z "$code" ] || [ -z "$text" ]; then
        echo "$0: no CONSOLE_ERR_$1 in $CONSOLE_H" >&2
        exit 2
    fi
    echo "ERR $code $text"
}
E_RANGE=$(err_reply RANGE)
. "$(dirname "$0")/lib.sh"

# ck TEXT: TEXT as a protocol 2 board sends it, "*hhhh" (the CRC-16 of its
# bytes, docs/protocol.md, computed here apart from core/text/cksum.c) and CR LF.
ck() {
    printf '%s' "$1" | perl -e '
        local $/; my $t = <STDIN>; my $x = 0xFFFF;
        for my $b (unpack "C*", $t) {
            $x ^= $b << 8;
            $x = $x & 0x8000 ? (($x << 1) ^ 0x1021) & 0xFFFF : ($x << 1) & 0xFFFF for 1 .. 8;
        }
        printf "%s*%04X\r\n", $t, $x;'
}
# ck1 TEXT: the same as a protocol 1 board sent it: "*hh", the XOR of its bytes.
ck1() {
    x=0
    for c in $(printf '%s' "$1" | od -An -v -tu1); do x=$((x ^ c)); done
    printf '%s*%02X\r\n' "$1" "$x"
}
# mon ARGS... <input: run the monitor; stdout in $T/out, stderr in $T/err, status in $rc.
mon() {
    rc=0
    "$AJ" monitor "$@" >"$T/out" 2>"$T/err" || rc=$?
}
# summary A B O: the closing line on stderr says A accepted, B bad checksum, O other.
summary() {
    grep -qx "antjam monitor: $1 lines accepted, $2 with a bad checksum, $3 other lines" "$T/err"
}
# expect NAME CONDITION: the shell CONDITION (run here, where summary is
# defined) must hold; else the status and the monitor's stderr are shown.
expect() {
    if eval "$2"; then ok "$1"; else fail "$1" "status $rc; $(cat "$T/err")"; fi
}
# to_csv FILE: the t= lines of antjam sca as the monitor's CSV (header, rows).
to_csv() {
    echo "t,J,v,S,n"
    sed -n 's/^t=\([^ ]*\) J=\([^ ]*\) v=\([^ ]*\) S=\([^ ]*\) n=\([^ ]*\)$/\1,\2,\3,\4,\5/p' "$1"
}

# The reference: 200 MCS of the default SCA on the host, a line every 20 MCS.
"$AJ" sca --L 500 --rho 0.075 --f 0 --mcs 200 --every 20 --seed 1 >"$T/host"
to_csv "$T/host" >"$T/host.csv"
# A board's session of the same run: banner, echo, replies, checksummed lines;
# and the same as a board of protocol 1 sent it (a recording of one).
for v in 2 1; do
    if [ "$v" = 2 ]; then sum=ck; else sum=ck1; fi
    {
        printf 'antjam 0.1.0 board=uno clock=16000000 max_l=500 protocol=%s\r\n' "$v"
        printf '> set mcs 200\r\nOK\r\n> set every 20\r\nOK\r\n> run\r\nOK running\r\n'
        while IFS= read -r line; do $sum "$line"; done <"$T/host"
        printf 'OK done\r\n> '
    } >"$T/session$v"
done
cp "$T/session2" "$T/session"
