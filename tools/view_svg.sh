#!/bin/sh
# view_svg.sh - a recorded view session (format view, plain, as
# `simavr_run --led` or `antjam console` prints it) drawn as the paper's
# Fig. 5: time from left to right, one pixel column per view line, the
# lattice's columns x = 0 .. L-1 from top to bottom, red right-only, blue
# left-only, green both, empty white; under it a bar where the runner's
# "# led on" / "# led off" lines say the LED was lit.
#   usage: sh tools/view_svg.sh SESSION.txt >OUT.svg
set -eu
if [ $# -ne 1 ]; then
    echo "usage: $0 SESSION.txt >OUT.svg" >&2
    exit 2
fi
tr -d '\r' <"$1" | awk '
    / t=[0-9]+ J=/ {
        pic = $1; n++
        if (!L) L = length(pic)
        for (x = 1; x <= L; x++) cell[n, x] = substr(pic, x, 1)
        led[n] = lit
        next
    }
    /^# led on/ { lit = 1 }
    /^# led off/ { lit = 0 }
    END {
        W = 2; H = 3; top = 4; bar = 8
        colour["<"] = "#1f4fd8"; colour[">"] = "#d81f1f"; colour["X"] = "#1fa82c"
        printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\">\n", n * W, top + L * H + 4 + bar
        printf "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
        # one path per colour, a subpath per run of a state along time
        for (x = 1; x <= L; x++) {
            start = 1
            for (t = 2; t <= n + 1; t++) {
                if (t <= n && cell[t, x] == cell[start, x]) continue
                c = cell[start, x]
                if (c in colour)
                    d[c] = d[c] sprintf("M%d %dh%dv%dh-%dz", (start - 1) * W, top + (x - 1) * H,
                                        (t - start) * W, H, (t - start) * W)
                start = t
            }
        }
        for (c in colour)
            if (c in d)
                printf "<path fill=\"%s\" d=\"%s\"/>\n", colour[c], d[c]
        y = top + L * H + 4
        for (t = 1; t <= n; t++) {
            if (!led[t] || (t > 1 && led[t - 1])) continue
            for (e = t; e <= n && led[e]; e++) ;
            printf "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"#f0b400\"/>\n",
                (t - 1) * W, y, (e - t) * W, bar
        }
        print "</svg>"
    }'
