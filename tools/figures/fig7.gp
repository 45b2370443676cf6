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
plot B('0', 'stable-hi') with lines ls 1 dt 1 title 'f = 0 stable', \
     B('0', 'stable-lo') with lines ls 1 dt 1 notitle, \
     B('0', 'free-flow') with lines ls 1 dt 1 notitle, \
     B('0', 'unstable-hi') with lines ls 1 dt 2 title 'f = 0 unstable', \
     B('0', 'unstable-lo') with lines ls 1 dt 2 notitle, \
     B('0.3', 'stable-hi') with lines ls 3 dt 1 title 'f = 0.3 stable', \
     B('0.3', 'stable-lo') with lines ls 3 dt 1 notitle, \
     B('0.3', 'free-flow') with lines ls 3 dt 1 notitle, \
     B('0.3', 'unstable-hi') with lines ls 3 dt 2 title 'f = 0.3 unstable', \
     B('0.3', 'unstable-lo') with lines ls 3 dt 2 notitle
