# Fig. 7: the map's fixed points n* against N, f = 0 and 0.3, L = 500:
# stable branches solid, unstable dashed, each f in its colour.
set datafile separator whitespace
set xlabel 'particles N'
set ylabel 'fixed point n*'
set key top left noinvert
set xrange [0:400]
set yrange [-8:400]
set offsets 0, 0, 0, 0
B(f, k) = sprintf('%s/fixed_points_f%s_%s.dat', R, f, k)
# A branch that has no points at this f (an empty file) is left out of the
# plot, so gnuplot has no empty file to warn about.
nonempty(f, k) = int(system(sprintf("test -s '%s' && echo 1 || echo 0", B(f, k))))
item(f, k, style) = nonempty(f, k) ? sprintf(", '%s' with lines %s", B(f, k), style) : ''
set style line 31 lc rgb C0 lw 2 dt 1
set style line 32 lc rgb C0 lw 2 dt (16, 8)
set style line 33 lc rgb C2 lw 2 dt 1
set style line 34 lc rgb C2 lw 2 dt (5, 7)
# f = 0.3 first, so that f = 0's free flow, which ends at N = 250, shows on
# top of it; the key's entries first, in the order f = 0, 0.3.
branches(f, s, u) = item(f, 'stable-hi', s) . item(f, 'stable-lo', s) . item(f, 'free-flow', s) . \
                    item(f, 'unstable-hi', u) . item(f, 'unstable-lo', u)
eval "plot NaN with lines ls 31 title 'f = 0, stable', NaN with lines ls 32 title 'f = 0, unstable', " . \
     "NaN with lines ls 33 title 'f = 0.3, stable', NaN with lines ls 34 title 'f = 0.3, unstable'" . \
     branches('0.3', 'ls 33 notitle', 'ls 34 notitle') . branches('0', 'ls 31 notitle', 'ls 32 notitle')
