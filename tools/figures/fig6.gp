# Fig. 6: T_leaving against the PBC size n (init pbc), log-log, with the fits
# (b with its standard error in the key when the fit line gives one) and
# T_leaving's error bars when the runs have them (leaving --replicas or
# --batches: T_leaving_err).
set title sprintf('Fig. 6: leaving interval vs PBC size (SCA, init pbc, %s scale)', scale)
set xlabel 'n'
set ylabel 'T_{leaving}'
set logscale xy
set key top left
F = R.'/leaving.csv' # columns 2 f, 4 n_bar, 5 T_leaving, T_err_col T_leaving_err (antjam leaving --help)
set datafile commentschars '#N'
if (!exists('b0')) b0 = NaN; A0 = NaN
if (!exists('b1')) b1 = NaN; A1 = NaN
if (!exists('b2')) b2 = NaN; A2 = NaN
if (!exists('b3')) b3 = NaN; A3 = NaN
if (!exists('be0')) be0 = NaN
if (!exists('be1')) be1 = NaN
if (!exists('be2')) be2 = NaN
if (!exists('be3')) be3 = NaN
# The fit's key: b, and its error when there is one; 'no fit' when the line
# has no b (NaN is not equal to itself).
fitkey(b, e) = (b != b) ? 'no fit' : (e == e) ? sprintf('fit b = %.2f ± %.2f', b, e) : \
               sprintf('fit b = %.2f', b)
set samples 200
set xrange [10:*]
if (T_err_col > 0) {
    e = T_err_col
    plot F using 4:(is($2,0)&&has(e)?$5:1/0):(column(e)) with yerrorbars ls 1 title 'f = 0', \
         F using 4:(is($2,0.01)&&has(e)?$5:1/0):(column(e)) with yerrorbars ls 2 title 'f = 0.01', \
         F using 4:(is($2,0.3)&&has(e)?$5:1/0):(column(e)) with yerrorbars ls 3 title 'f = 0.3', \
         F using 4:(is($2,1)&&has(e)?$5:1/0):(column(e)) with yerrorbars ls 4 title 'f = 1', \
         F using 4:(is($2,0)&&!has(e)?$5:1/0) with points ls 1 notitle, \
         F using 4:(is($2,0.01)&&!has(e)?$5:1/0) with points ls 2 notitle, \
         F using 4:(is($2,0.3)&&!has(e)?$5:1/0) with points ls 3 notitle, \
         F using 4:(is($2,1)&&!has(e)?$5:1/0) with points ls 4 notitle, \
         A0 * x**b0 with lines ls 1 title fitkey(b0, be0), \
         A1 * x**b1 with lines ls 2 title fitkey(b1, be1), \
         A2 * x**b2 with lines ls 3 title fitkey(b2, be2), \
         A3 * x**b3 with lines ls 4 title fitkey(b3, be3)
} else {
    plot F using 4:(is($2,0)?$5:1/0) with points ls 1 title 'f = 0', \
         F using 4:(is($2,0.01)?$5:1/0) with points ls 2 title 'f = 0.01', \
         F using 4:(is($2,0.3)?$5:1/0) with points ls 3 title 'f = 0.3', \
         F using 4:(is($2,1)?$5:1/0) with points ls 4 title 'f = 1', \
         A0 * x**b0 with lines ls 1 title fitkey(b0, be0), \
         A1 * x**b1 with lines ls 2 title fitkey(b1, be1), \
         A2 * x**b2 with lines ls 3 title fitkey(b2, be2), \
         A3 * x**b3 with lines ls 4 title fitkey(b3, be3)
}
