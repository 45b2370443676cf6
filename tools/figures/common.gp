# common.gp - the figures' one style, loaded before each figure: the
# terminal (TERM png, svg or pdf, into OUT), the font, line widths, and each
# f's colour, point type and dash type. No figure has a title: the captions
# are in docs/results.md.
#
# Sizes are the PDF's print size, in inches, with the text in FS-point
# type; the PNG and the SVG have 160 pixels an inch and their fonts, lines
# and points are scaled to match, so the three look alike. (pdfcairo sets
# text at 2/3 of the size it is given, pngcairo takes points at 96 pixels
# an inch and svg pixels; a line of width 1 is 0.5 pt in pdfcairo, a pixel
# in the others; a point of size 1 is 6 pt across in pdfcairo, 15 pixels in
# svg, 6 in pngcairo: PS, times each ps below.)
FONT = 'DejaVu Sans'
FS = 9
PX = 160.0
PS = (TERM eq 'pdf') ? 0.45 : (TERM eq 'svg') ? 0.4 : 1.0
term(w, h) = (TERM eq 'pdf') ? \
        sprintf("set terminal pdfcairo enhanced size %.3fin,%.3fin font '%s,%g' linewidth 1", \
                w, h, FONT, FS * 1.5) : \
    (TERM eq 'png') ? \
        sprintf("set terminal pngcairo enhanced size %d,%d font '%s,%g' linewidth %g", \
                int(w * PX), int(h * PX), FONT, FS * PX / 96, PX / 144) : \
        sprintf("set terminal svg enhanced size %d,%d font '%s,%g' linewidth %g background '#ffffff'", \
                int(w * PX), int(h * PX), FONT, FS * PX / 72, PX / 144)
# A font of p points (at the PDF's size), for a key or a label: font fnt(p).
fnt(p) = sprintf(',%g', p * ((TERM eq 'pdf') ? 1.5 : (TERM eq 'png') ? PX / 96 : PX / 72))
# A figure of another size: eval size(w, h) (inches).
size(w, h) = term(w, h) . '; set output OUT'
eval size(5, 3.5)
set datafile separator ','
set key top right noopaque invert samplen 2.5 spacing 1.1
set border 31 lw 1.2
set tics nomirror out scale 0.6
set mxtics
set mytics
set ytics mirror
set xtics mirror

# Each f: its colour (the Okabe-Ito colours for colour-blind readers, at four
# well-spaced greys: black, blue, vermillion, orange), its point (filled or
# open, each a shape of its own, nested in size where rows coincide) and
# its dash type for a curve. ls 1-4: the points of f = 0, 0.01, 0.3, 1,
# joined by a thin line of the same colour (with linespoints); ls 11-14: a
# curve of the same f (a fit, a model) in its colour and dash type.
C0 = '#000000'
C1 = '#e69f00'
C2 = '#0072b2'
C3 = '#d55e00'
set style line 1 lc rgb C0 pt 7 ps 0.8 * PS lw 1 dt 1
set style line 2 lc rgb C1 pt 4 ps 1.0 * PS lw 1 dt 1
set style line 3 lc rgb C2 pt 8 ps 1.2 * PS lw 1 dt 1
set style line 4 lc rgb C3 pt 12 ps 1.5 * PS lw 1 dt 1
set style line 11 lc rgb C0 lw 2 dt 1
set style line 12 lc rgb C1 lw 2 dt 2
set style line 13 lc rgb C2 lw 2 dt 4
set style line 14 lc rgb C3 lw 2 dt 5
# arrowstyle 1-4: the error bars of f's points.
do for [i = 1:4] {
    eval sprintf("set style arrow %d heads size screen 0.005, 90 lc rgb C%d lw 1 dt 1", i, i - 1)
}
# ls 21-24: a key entry for f's points and its curve together.
do for [i = 1:4] {
    eval sprintf("set style line %d lc rgb C%d pt %s ps %g lw 2 dt %s", 20 + i, i - 1, \
                 word('7 4 8 12', i), real(word('0.8 1.0 1.2 1.5', i)) * PS, word('1 2 4 5', i))
}
# A reference line (the paper's law, a level): grey, long dashes.
set style line 20 lc rgb '#7f7f7f' lw 2.5 dt (12, 6)
set pointintervalbox 0
F_LIST = '0 0.01 0.3 1'
is(x, f) = (abs(x - f) < 1e-9)
# ls of f: 1 for 0, 2 for 0.01, 3 for 0.3, 4 for 1.
lsf(f) = is(f, 0) ? 1 : is(f, 0.01) ? 2 : is(f, 0.3) ? 3 : 4
# true when the row's column c is not empty. An undefined error is written as
# an empty field; the figures draw such a row as a plain point, beside the
# rows with error bars (a yerrorbars plot drops a row whose error is empty).
has(c) = strcol(c) ne ''
# The error columns (tools/figures.sh finds them by name in the header):
# 0 when the CSV has none, and the figure draws plain points.
if (!exists('J_err_col')) J_err_col = 0
if (!exists('S_err_col')) S_err_col = 0
if (!exists('T_err_col')) T_err_col = 0
# A panel's letter, inside its top left corner.
set style textbox opaque noborder margins 2, 1
panel(s) = sprintf("set label 99 '%s' at graph 0.03, graph 0.93 left front boxed", s)
# The same above the panel's top left corner, where its data leave no room.
panel_above(s) = sprintf("set label 99 '%s' at graph 0, graph 1 offset 0, char 0.6 left front", s)
# The plot items of a quantity per f from the CSV file: column cy against
# column cx for each f of column cf, as points joined by thin lines, with
# error bars from column ce when ce > 0 (a row whose error is empty keeps
# its point). eval 'plot ' . series(...) draws them, f = 1 first, so that the
# smaller points of the others stay on top where rows coincide; the key
# (set key invert) lists f = 0 first.
# SERIES_WITH (linespoints) and SERIES_KEY (1: a key entry per f) may be
# changed by a figure that draws curves of its own through the points.
SERIES_WITH = 'linespoints'
SERIES_KEY = 1
pts(file, cx, cy, cf, i) = sprintf("'%s' using %d:(is($%d,%s)?$%d:1/0) with %s ls %d %s", \
                                   file, cx, cf, word(F_LIST, i), cy, SERIES_WITH, i, \
                                   SERIES_KEY ? sprintf("title 'f = %s'", word(F_LIST, i)) : 'notitle')
# The error bars are vectors with flat heads (not yerrorbars, which blank
# the background around each point, cutting the lines drawn before them);
# a bar's lower end is kept above 0, for a log axis.
lo(y, e) = (y - e > 0) ? y - e : y / 1000
errs(file, cx, cy, cf, ce, i) = \
    sprintf(", '%s' using %d:(is($%d,%s)&&has(%d)?lo($%d,$%d):1/0):(0):($%d+$%d-lo($%d,$%d)) " . \
            "with vectors arrowstyle %d notitle", \
            file, cx, cf, word(F_LIST, i), ce, cy, ce, cy, ce, cy, ce, i)
one(file, cx, cy, cf, ce, i) = (ce > 0 ? errs(file, cx, cy, cf, ce, i)[3:*] . ', ' : '') . \
                               pts(file, cx, cy, cf, i)
series(file, cx, cy, cf, ce) = one(file, cx, cy, cf, ce, 4) . ', ' . one(file, cx, cy, cf, ce, 3) . \
                               ', ' . one(file, cx, cy, cf, ce, 2) . ', ' . one(file, cx, cy, cf, ce, 1)
# The axes end at the data: autoscaled ranges stop at the extreme points
# (not at the next tic), with a margin of a few percent so that no point
# sits on the border.
set autoscale fix
set offsets graph 0.02, graph 0.02, graph 0.04, graph 0.04
# A log y axis over less than two decades: tics at 1, 2 and 5 of each decade.
ytics125 = 'set ytics (1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1); set format y "%g"'
