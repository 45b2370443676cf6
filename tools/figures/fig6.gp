# Fig. 6: T_leaving against the PBC size n (init pbc), log-log, with the fits.
set title sprintf('Fig. 6: leaving interval vs PBC size (SCA, init pbc, %s scale)', scale)
set xlabel 'n'
set ylabel 'T_{leaving}'
set logscale xy
set key top left
F = R.'/leaving.csv' # columns 2 f, 4 n_bar, 5 T_leaving (antjam leaving --help)
set datafile commentschars '#N'
if (!exists('b0')) b0 = NaN; A0 = NaN
if (!exists('b1')) b1 = NaN; A1 = NaN
if (!exists('b2')) b2 = NaN; A2 = NaN
if (!exists('b3')) b3 = NaN; A3 = NaN
set samples 200
set xrange [10:*]
plot F using 4:(is($2,0)?$5:1/0) with points ls 1 title 'f = 0', \
     F using 4:(is($2,0.01)?$5:1/0) with points ls 2 title 'f = 0.01', \
     F using 4:(is($2,0.3)?$5:1/0) with points ls 3 title 'f = 0.3', \
     F using 4:(is($2,1)?$5:1/0) with points ls 4 title 'f = 1', \
     A0 * x**b0 with lines ls 1 title sprintf('fit b = %.2f', b0), \
     A1 * x**b1 with lines ls 2 title sprintf('fit b = %.2f', b1), \
     A2 * x**b2 with lines ls 3 title sprintf('fit b = %.2f', b2), \
     A3 * x**b3 with lines ls 4 title sprintf('fit b = %.2f', b3)
