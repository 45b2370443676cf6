# Fig. 9: the mean lifetimes of free flow (T_free) and of the jam (T_jam)
# against N, one panel per f: the SCA's (antjam lifetimes, points with their
# standard errors) and the reduced model's mean first-passage times between
# the same levels (antjam mfpt): the paper's D(n) and Gamma = 0.245 (solid),
# the model calibrated on the SCA's D_hat(n) and Gamma_hat(n) (dashed) and
# on D_hat(n) with Gamma_hat one constant (dotted). The y range is the SCA's
# points, a decade either side: a model's time far outside it is off the panel.
LT = R.'/lifetimes.csv' # 2 N, 4 f, 15 T_free, 16 T_free_err, 17 T_jam, 18 T_jam_err
MF = R.'/mfpt.csv'      # 1 model, 2 f, 3 N, 5 T_free, 7 T_jam
set datafile missing ''
if (TERM eq 'png') set terminal pngcairo size 1200,560 font 'sans,12'
if (TERM eq 'svg') set terminal svg size 1200,560 font 'sans,12' background '#ffffff'
set output OUT
set logscale y
set format y '10^{%L}'
# Each panel's N range, before any range is set (stats keeps to the ranges).
array xl[3]
array xh[3]
do for [i = 1:3] {
    f = real(word('0 0.3 1', i))
    stats LT every ::1 using (is($4, f) ? $2 : 1/0) nooutput
    xl[i] = STATS_min
    xh[i] = STATS_max
}
stats LT every ::1 using 15 nooutput
lo = STATS_min; hi = STATS_max
stats LT every ::1 using 17 nooutput
lo = (STATS_min < lo) ? STATS_min : lo; hi = (STATS_max > hi) ? STATS_max : hi
set yrange [lo / 10 : hi * 10]
set style line 11 lc rgb '#e00000' pt 7 ps 1.1 lw 1.5
set style line 12 lc rgb '#0000e0' pt 5 ps 1.1 lw 1.5
set style line 21 lc rgb '#e00000' lw 1.5 dt 1
set style line 22 lc rgb '#0000e0' lw 1.5 dt 1
set style line 31 lc rgb '#e00000' lw 1.5 dt 2
set style line 32 lc rgb '#0000e0' lw 1.5 dt 2
set style line 41 lc rgb '#e00000' lw 1.5 dt 3
set style line 42 lc rgb '#0000e0' lw 1.5 dt 3
sel(m, f, c) = (strcol(1) eq m && is($2, f)) ? column(c) : 1/0
set multiplot title sprintf('Fig. 9: lifetimes of free flow and of the jam vs N (L = %d, %s scale)', Lsize, scale)
set xlabel 'N'
set ylabel 'mean lifetime (MCS)'
unset key
do for [i = 1:3] {
    fv = word('0 0.3 1', i)
    f = real(fv)
    set origin (i - 1) / 3.0, 0.2
    set size 1 / 3.0, 0.72
    set xrange [xl[i] - 1 : xh[i] + 1]
    set title sprintf('f = %s', fv)
    plot LT using 2:(is($4,f)?$15:1/0):16 with yerrorbars ls 11, \
         LT using 2:(is($4,f)?$17:1/0):18 with yerrorbars ls 12, \
         MF using 3:(sel('paper', f, 5)) with lines ls 21, \
         MF using 3:(sel('paper', f, 7)) with lines ls 22, \
         MF using 3:(sel('drift', f, 5)) with lines ls 31, \
         MF using 3:(sel('drift', f, 7)) with lines ls 32, \
         MF using 3:(sel('drift_const', f, 5)) with lines ls 41, \
         MF using 3:(sel('drift_const', f, 7)) with lines ls 42
}
# The key, in a strip of its own below the panels.
set origin 0, 0
set size 1, 0.2
unset title
unset border
unset tics
unset xlabel
unset ylabel
unset logscale y
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxrows 2 width 1 samplen 3 font ',10'
plot NaN with linespoints ls 11 title 'T_{free}, SCA', \
     NaN with linespoints ls 12 title 'T_{jam}, SCA', \
     NaN with lines ls 21 title 'T_{free}, paper model', \
     NaN with lines ls 22 title 'T_{jam}, paper model', \
     NaN with lines ls 31 title 'T_{free}, measured D, Γ(n)', \
     NaN with lines ls 32 title 'T_{jam}, measured D, Γ(n)', \
     NaN with lines ls 41 title 'T_{free}, measured D, Γ const', \
     NaN with lines ls 42 title 'T_{jam}, measured D, Γ const'
unset multiplot
