#!/usr/bin/env python3
"""fake_board.py - a board's side of a serial session, played on a new
pseudo-terminal from a script, for antjam monitor's state checks
(tests/scripts/monitor_state_test.sh): lines no real board sends on cue (the
end of an earlier run, a reset, a corrupted end line).

  usage: python3 tests/scripts/fake_board.py SCRIPT [LOG]

Prints "fake_board: /dev/pts/N" on stdout, then plays SCRIPT, one step a line:

  = TEXT    TEXT as a stats line: TEXT, "*", its CRC-16 (docs/protocol.md) in
            four hex digits, CR LF
  > BYTES   BYTES as they are; \\r, \\n, \\\\ and \\xHH stand for those bytes
  < TEXT    wait until the peer has sent the line TEXT (a line ends in CR,
            LF or CR LF; the lines before it are dropped); more than 20 s
            without it: "fake_board: no 'TEXT'" on stderr and exit 1
  ~ S       wait S seconds
  !         close the pseudo-terminal (the peer sees the device gone), exit

Blank lines and lines starting with # are skipped. After the last step the
terminal stays open, what comes is read and dropped, until a signal ends
it. Like a board's runner, it holds the terminal's other end open itself, so
what it sends before a peer opens it waits there. Every byte the peer sends
is appended to LOG, when given.
"""
import os
import select
import sys
import time
import tty

WAIT_S = 20.0


def crc16(data):
    """CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF."""
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


def unescape(text):
    out = bytearray()
    i = 0
    while i < len(text):
        c = text[i]
        if c == "\\" and i + 1 < len(text):
            e = text[i + 1]
            if e == "x":
                out.append(int(text[i + 2:i + 4], 16))
                i += 4
                continue
            out += {"r": b"\r", "n": b"\n", "\\": b"\\"}[e]
            i += 2
            continue
        out += c.encode("latin-1")
        i += 1
    return bytes(out)


class Board:
    def __init__(self, log):
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)
        self.log = open(log, "ab") if log else None
        self.pending = b""  # what the peer sent, not yet a whole line
        self.lines = []

    def write(self, data):
        while data:
            n = os.write(self.master, data)
            data = data[n:]

    def take(self, timeout):
        """Read what the peer sent within timeout seconds into self.lines."""
        r, _, _ = select.select([self.master], [], [], timeout)
        if not r:
            return
        try:
            data = os.read(self.master, 4096)
        except OSError:
            data = b""
        if not data:  # no peer has the terminal open just now
            time.sleep(0.05)
            return
        if self.log:
            self.log.write(data)
            self.log.flush()
        self.pending += data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
        *done, self.pending = self.pending.split(b"\n")
        self.lines += done

    def expect(self, text):
        want = text.encode("latin-1")
        give_up = time.monotonic() + WAIT_S
        while True:
            while self.lines:
                if self.lines.pop(0) == want:
                    return
            left = give_up - time.monotonic()
            if left <= 0:
                sys.stderr.write("fake_board: no '%s'\n" % text)
                sys.exit(1)
            self.take(left)


def main():
    if len(sys.argv) not in (2, 3):
        sys.stderr.write("usage: fake_board.py SCRIPT [LOG]\n")
        sys.exit(2)
    with open(sys.argv[1], encoding="latin-1") as f:
        steps = [s.rstrip("\n") for s in f]
    b = Board(sys.argv[2] if len(sys.argv) == 3 else None)
    print("fake_board: %s" % os.ttyname(b.slave), flush=True)
    for step in steps:
        if not step or step.startswith("#"):
            continue
        op, arg = step[0], step[2:]
        if op == "=":
            data = arg.encode("latin-1")
            b.write(data + b"*%04X\r\n" % crc16(data))
        elif op == ">":
            b.write(unescape(arg))
        elif op == "<":
            b.expect(arg)
        elif op == "~":
            end = time.monotonic() + float(arg)
            while time.monotonic() < end:
                b.take(end - time.monotonic())
        elif op == "!":
            os.close(b.master)
            os.close(b.slave)
            return
        else:
            sys.stderr.write("fake_board: a step '%s'\n" % step)
            sys.exit(2)
    while True:
        b.take(None)


if __name__ == "__main__":
    main()
