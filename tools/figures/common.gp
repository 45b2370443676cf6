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
