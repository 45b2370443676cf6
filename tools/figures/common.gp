# common.gp - terminal, output and the paper's symbols; loaded before each figure.
if (TERM eq 'png') set terminal pngcairo size 800,560 font 'sans,12'
if (TERM eq 'svg') set terminal svg size 800,560 font 'sans,12' background '#ffffff'
set output OUT
set datafile separator ','
set key top right opaque
# + red f = 0, circle green 0.01, triangle blue 0.3, square purple 1
set style line 1 lc rgb '#e00000' pt 1 ps 1.2 lw 1.5
set style line 2 lc rgb '#00a000' pt 6 ps 1.2 lw 1.5
set style line 3 lc rgb '#0000e0' pt 8 ps 1.2 lw 1.5
set style line 4 lc rgb '#a000c0' pt 4 ps 1.2 lw 1.5
is(x, f) = (abs(x - f) < 1e-9)
# true when the row's column c is not empty. An undefined error is written as
# an empty field; the figures draw such a row as a plain point, beside the
# rows with error bars (a yerrorbars plot drops a row whose error is empty).
has(c) = strcol(c) ne ''
# The error columns (tools/figures.sh finds them by name in the header):
# 0 when the CSV has none, and the figure draws plain points.
if (!exists('J_err_col')) J_err_col = 0
if (!exists('S_err_col')) S_err_col = 0
if (!exists('T_err_col')) T_err_col = 0
