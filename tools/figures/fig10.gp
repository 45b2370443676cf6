# Fig. 10: the drift and the noise of n measured in the SCA (antjam drift,
# lag tau MCS: D_hat(n) and Gamma_hat(n), points with their standard errors)
# against the paper's D(n) (curves) and Gamma = 0.245, at one N near each f's
# threshold (tools/figures/lifetimes.sh's fig10_vars: dr1 .. dr3 the tables,
# without .csv; drf1 .. drf3 their f and drN1 .. drN3 their N; gp1 .. gp3
# each run's Gamma_hat as one constant, f's curve). x is n / N, with the
# spells' levels 1/3 and 3/4 marked.
eval size(5, 6)
set datafile missing ''
fl(i) = i == 1 ? drf1 : i == 2 ? drf2 : drf3
lsof(i) = lsf(real(fl(i)))
file(i) = (i == 1 ? dr1 : i == 2 ? dr2 : dr3).'.csv'
nof(i) = i == 1 ? drN1 : i == 2 ? drN2 : drN3
gpof(i) = i == 1 ? gp1 : i == 2 ? gp2 : gp3
set multiplot layout 2, 1 margins 0.15, 0.96, 0.08, 0.96 spacing 0, 0.11
set xrange [0:1]
set offsets 0, 0, graph 0.07, graph 0.04
set arrow 1 from 1/3.0, graph 0 to 1/3.0, graph 1 nohead dt 3 lc rgb '#a0a0a0'
set arrow 2 from 0.75, graph 0 to 0.75, graph 1 nohead dt 3 lc rgb '#a0a0a0'
set xlabel 'n / N'
set ylabel 'drift D (particles per MCS)'
KEYFONT = fnt(7.5)
set key top right noinvert samplen 2.5 font KEYFONT
set xzeroaxis lt 1 lc rgb '#c0c0c0'
eval panel_above('(a)')
# The error bars as vectors with flat heads (common.gp's arrowstyle of f),
# then the points, then the key's entries.
plot for [i = 1:3] file(i) every ::1 using ($1 / nof(i)):7 with lines ls 10 + lsof(i) \
         title sprintf('paper D(n), f = %s', fl(i)), \
     for [i = 1:3] file(i) every ::1 using ($1 / nof(i)):($3 - $4):(0):(2 * $4) \
         with vectors arrowstyle lsof(i) notitle, \
     for [i = 1:3] file(i) every ::1 using ($1 / nof(i)):3 with points ls lsof(i) notitle, \
     for [i = 1:3] NaN with points ls lsof(i) title sprintf('measured, f = %s, N = %d', fl(i), nof(i))
set ylabel 'noise Γ (particles^2 per MCS)'
set logscale y
set format y '10^{%L}'
set key bottom left
unset xzeroaxis
eval panel_above('(b)')
plot for [i = 1:3] gpof(i) with lines ls 10 + lsof(i) title sprintf('measured, as one constant, f = %s', fl(i)), \
     0.245 with lines ls 20 title 'paper Γ = 0.245', \
     for [i = 1:3] file(i) every ::1 using ($1 / nof(i)):(lo($5, $6)):(0):($5 + $6 - lo($5, $6)) \
         with vectors arrowstyle lsof(i) notitle, \
     for [i = 1:3] file(i) every ::1 using ($1 / nof(i)):5 with points ls lsof(i) notitle, \
     for [i = 1:3] NaN with points ls lsof(i) title sprintf('measured, f = %s', fl(i))
unset multiplot
