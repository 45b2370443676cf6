# Fig. 7: the map's fixed points against N, f = 0 and 0.3, L = 500:
# stable branches solid, unstable dashed.
set title sprintf('Fig. 7: fixed points of the map vs N (L = 500)')
set datafile separator whitespace
set xlabel 'N'
set ylabel 'n*'
set key top left
set xrange [0:400]
set yrange [-5:*]
B(f, k) = sprintf('%s/fixed_points_f%s_%s.dat', R, f, k)
# A branch that has no points at this f (an empty file) is left out of the
# plot, so gnuplot has no empty file to warn about.
nonempty(f, k) = int(system(sprintf("test -s '%s' && echo 1 || echo 0", B(f, k))))
item(f, k, style) = nonempty(f, k) ? sprintf(", '%s' with lines %s", B(f, k), style) : ''
plot_items = item('0', 'stable-hi', "ls 1 dt 1 title 'f = 0 stable'") . \
             item('0', 'stable-lo', 'ls 1 dt 1 notitle') . \
             item('0', 'free-flow', 'ls 1 dt 1 notitle') . \
             item('0', 'unstable-hi', "ls 1 dt 2 title 'f = 0 unstable'") . \
             item('0', 'unstable-lo', 'ls 1 dt 2 notitle') . \
             item('0.3', 'stable-hi', "ls 3 dt 1 title 'f = 0.3 stable'") . \
             item('0.3', 'stable-lo', 'ls 3 dt 1 notitle') . \
             item('0.3', 'free-flow', 'ls 3 dt 1 notitle') . \
             item('0.3', 'unstable-hi', "ls 3 dt 2 title 'f = 0.3 unstable'") . \
             item('0.3', 'unstable-lo', 'ls 3 dt 2 notitle')
eval('plot ' . plot_items[3:*])
