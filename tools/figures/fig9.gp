# Fig. 9: the mean lifetimes of free flow (T_free) and of the jam (T_jam)
# against N, one panel per f, in f's colour: the SCA's (antjam lifetimes,
# points with their standard errors: T_free open circles, T_jam filled
# squares) and the reduced model's mean first-passage times between the
# same levels (antjam mfpt; T_free thin curves, T_jam thick): the paper's
# D(n) and Gamma = 0.245 (solid), the model calibrated on the SCA's D_hat(n)
# and Gamma_hat(n) (dashed) and on D_hat(n) with Gamma_hat one constant
# (dotted). The y range is the SCA's points, a decade either side: a model's
# time far outside it is off the panel.
LT = R.'/lifetimes.csv' # 2 N, 4 f, 15 T_free, 16 T_free_err, 17 T_jam, 18 T_jam_err
MF = R.'/mfpt.csv'      # 1 model, 2 f, 3 N, 5 T_free, 7 T_jam
set datafile missing ''
eval size(7, 3.3)
set logscale y
set format y '10^{%L}'
set offsets graph 0.04, graph 0.04, 0, 0
# Each panel's N range, before any range is set (stats keeps to the ranges).
PF = '0 0.3 1'
array xl[3]
array xh[3]
do for [i = 1:3] {
    f = real(word(PF, i))
    stats LT every ::1 using (is($4, f) ? $2 : 1/0) nooutput
    xl[i] = STATS_min
    xh[i] = STATS_max
}
stats LT every ::1 using 15 nooutput
lo = STATS_min; hi = STATS_max
stats LT every ::1 using 17 nooutput
lo = (STATS_min < lo) ? STATS_min : lo; hi = (STATS_max > hi) ? STATS_max : hi
set yrange [lo / 10 : hi * 10]
sel(m, f, c) = (strcol(1) eq m && is($2, f)) ? column(c) : 1/0
# The styles of panel i's f: points 41 (T_free) and 42 (T_jam); curves 51-53
# (T_free: paper, drift, drift_const) and 54-56 (T_jam).
style(c) = sprintf("set style line 41 lc rgb '%s' pt 6 ps %g lw 1.2; ", c, 1.5 * PS) . \
           sprintf("set style line 42 lc rgb '%s' pt 5 ps %g lw 1.2; ", c, 1.2 * PS) . \
           sprintf("set style line 51 lc rgb '%s' lw 1 dt 1; set style line 54 lc rgb '%s' lw 2.5 dt 1; ", c, c) . \
           sprintf("set style line 52 lc rgb '%s' lw 1 dt 2; set style line 55 lc rgb '%s' lw 2.5 dt 2; ", c, c) . \
           sprintf("set style line 53 lc rgb '%s' lw 1 dt 3; set style line 56 lc rgb '%s' lw 2.5 dt 3; ", c, c) . \
           sprintf("set style arrow 41 heads size screen 0.004, 90 lc rgb '%s' lw 1.2 dt 1", c)
set multiplot
set xlabel 'particles N'
set ylabel 'mean lifetime (MCS)'
unset key
do for [i = 1:3] {
    fv = word(PF, i)
    f = real(fv)
    eval style(word(C0.' '.C2.' '.C3, i))
    set origin (i - 1) / 3.0, 0.2
    set size 1 / 3.0, 0.8
    set xrange [xl[i] : xh[i]]
    set xtics ((xh[i] - xl[i] > 12) ? 5 : 2)
    eval panel(sprintf('f = %s', fv))
    if (i > 1) { unset ylabel }
    plot MF using 3:(sel('paper', f, 5)) with lines ls 51, \
         MF using 3:(sel('paper', f, 7)) with lines ls 54, \
         MF using 3:(sel('drift', f, 5)) with lines ls 52, \
         MF using 3:(sel('drift', f, 7)) with lines ls 55, \
         MF using 3:(sel('drift_const', f, 5)) with lines ls 53, \
         MF using 3:(sel('drift_const', f, 7)) with lines ls 56, \
         LT using 2:(is($4,f)?lo($15,$16):1/0):(0):($15+$16-lo($15,$16)) with vectors as 41, \
         LT using 2:(is($4,f)?lo($17,$18):1/0):(0):($17+$18-lo($17,$18)) with vectors as 41, \
         LT using 2:(is($4,f)?$15:1/0) with points ls 41, \
         LT using 2:(is($4,f)?$17:1/0) with points ls 42
}
# The key, in a strip of its own below the panels, in grey: the colour is
# the panel's f.
eval style('#404040')
set origin 0, 0
set size 1, 0.2
unset label 99
unset border
unset tics
unset xlabel
unset ylabel
unset logscale y
set xrange [0:1]
set yrange [0:1]
KEYFONT = fnt(7.5)
set key center center vertical maxrows 2 noinvert width -5 samplen 2.5 font KEYFONT
plot NaN with points ls 41 title 'T_{free}, SCA', \
     NaN with points ls 42 title 'T_{jam}, SCA', \
     NaN with lines ls 51 title 'T_{free}, paper model', \
     NaN with lines ls 54 title 'T_{jam}, paper model', \
     NaN with lines ls 52 title "T_{free}, SCA's D, Γ(n)", \
     NaN with lines ls 55 title "T_{jam}, SCA's D, Γ(n)", \
     NaN with lines ls 53 title "T_{free}, SCA's D, one Γ", \
     NaN with lines ls 56 title "T_{jam}, SCA's D, one Γ"
unset multiplot
