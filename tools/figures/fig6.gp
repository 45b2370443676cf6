# Fig. 6: T_leaving against the PBC size n (init pbc), log-log, with
# T_leaving's error bars when the runs have them (leaving --replicas or
# --batches: T_leaving_err); each f's fit T_leaving = A n^b (b and its
# standard error in the key) drawn over the range it was fitted, n_bar >
# fitmin up to the f's last point; and a line of the paper's slope b = 1.85
# through the anchor (an, aT), the f = 0 point nearest n = 100 (both from
# tools/figures.sh, which reads the fits from leaving_fit.csv).
set xlabel 'PBC size n'
set ylabel 'leaving interval T_{leaving} (MCS)'
set logscale xy
set format y '10^{%L}'
set xtics (10, 20, 50, 100, 200, 500)
unset mxtics
set key bottom right samplen 3
F = R.'/leaving.csv' # columns 2 f, 4 n_bar, 5 T_leaving, T_err_col T_leaving_err (antjam leaving --help)
set datafile columnheaders
set datafile missing ''
if (!exists('b0')) b0 = NaN; A0 = NaN
if (!exists('b1')) b1 = NaN; A1 = NaN
if (!exists('b2')) b2 = NaN; A2 = NaN
if (!exists('b3')) b3 = NaN; A3 = NaN
if (!exists('be0')) be0 = NaN
if (!exists('be1')) be1 = NaN
if (!exists('be2')) be2 = NaN
if (!exists('be3')) be3 = NaN
if (!exists('fitmin')) fitmin = NaN
if (!exists('an')) an = NaN; aT = NaN
# Each f's last n with a T_leaving: where its fit line ends.
array hi[4]
do for [i = 1:4] {
    f = real(word(F_LIST, i))
    stats F using (is($2, f) && has(5) ? $4 : 1/0) nooutput
    hi[i] = STATS_records > 0 ? STATS_max : NaN
}
# The fit's key: b, and its error when there is one; 'no fit' when the file
# has no b (NaN is not equal to itself).
fitkey(b, e) = (b != b) ? 'no fit' : (e == e) ? sprintf('b = %.3f ± %.3f', b, e) : \
               sprintf('b = %.3f', b)
fit(x, A, b, i) = (x > fitmin && x <= hi[i]) ? A * x**b : 1/0
set samples 400
SERIES_WITH = 'points'
SERIES_KEY = 0
set key noinvert
fitlab(i, b, e) = sprintf('f = %s, %s', word(F_LIST, i), fitkey(b, e))
eval 'plot (x / an)**1.85 * aT with lines ls 20 notitle, ' . \
     'fit(x, A3, b3, 4) with lines ls 14 notitle, fit(x, A2, b2, 3) with lines ls 13 notitle, ' . \
     'fit(x, A1, b1, 2) with lines ls 12 notitle, fit(x, A0, b0, 1) with lines ls 11 notitle, ' . \
     series(F, 4, 5, 2, T_err_col) . ', ' . \
     'NaN with linespoints ls 21 title fitlab(1, b0, be0), NaN with linespoints ls 22 title fitlab(2, b1, be1), ' . \
     'NaN with linespoints ls 23 title fitlab(3, b2, be2), NaN with linespoints ls 24 title fitlab(4, b3, be3), ' . \
     'NaN with lines ls 20 title "the paper''s b = 1.85"'
