# Fig. 8b: the Langevin equation's exact stationary flux (curves, antjam
# sweep --model stationary) beside the simulated one (points, Fig. 8's),
# Gamma = 0.245, on Fig. 8's log y axis.
set xlabel 'density ρ'
set ylabel 'flux J_L'
set logscale y
eval ytics125
set key bottom left noinvert
F = R.'/langevin.csv'   # columns 3 rho, 4 f, 12 J
S = R.'/stationary.csv' # columns 3 rho, 4 f, 9 J (antjam sweep --help)
set datafile columnheaders
SERIES_WITH = 'points'
SERIES_KEY = 0
stat(i) = sprintf("'%s' using 3:(is($4,%s)?$9:1/0) with lines ls %d notitle", S, word(F_LIST, i), 10 + i)
eval 'plot ' . stat(4) . ', ' . stat(3) . ', ' . stat(2) . ', ' . stat(1) . ', ' . series(F, 3, 12, 4, 0) . \
     ', NaN with linespoints ls 21 title "f = 0", NaN with linespoints ls 22 title "f = 0.01"' . \
     ', NaN with linespoints ls 23 title "f = 0.3", NaN with linespoints ls 24 title "f = 1"'
