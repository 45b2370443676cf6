# Fig. 10: the drift and the noise of n measured in the SCA (antjam drift,
# lag tau MCS: D_hat(n) and Gamma_hat(n), points with their standard errors)
# against the paper's D(n) (lines) and Gamma = 0.245, at one N near each f's
# threshold (tools/figures/lifetimes.sh's fig10_vars: dr1 .. dr3 the tables,
# without .csv; drf1 .. drf3 their f and drN1 .. drN3 their N; gp1 .. gp3
# each run's Gamma_hat as one constant, dashed). x is n / N, with the spells'
# levels 1/3 and 3/4 marked.
if (TERM eq 'png') set terminal pngcairo size 800,800 font 'sans,12'
if (TERM eq 'svg') set terminal svg size 800,800 font 'sans,12' background '#ffffff'
set output OUT
set datafile missing ''
fl(i) = i == 1 ? drf1 : i == 2 ? drf2 : drf3
# f's line style of common.gp: 1 for 0, 2 for 0.01, 3 for 0.3, 4 for 1
lsof(i) = is(real(fl(i)), 0) ? 1 : is(real(fl(i)), 0.01) ? 2 : is(real(fl(i)), 0.3) ? 3 : 4
file(i) = (i == 1 ? dr1 : i == 2 ? dr2 : dr3).'.csv'
nof(i) = i == 1 ? drN1 : i == 2 ? drN2 : drN3
gpof(i) = i == 1 ? gp1 : i == 2 ? gp2 : gp3
set multiplot layout 2,1 title sprintf('Fig. 10: drift and noise of n (SCA, lag %d MCS, L = %d, %s scale)', tau, Lsize, scale)
set xrange [0:1]
set arrow 1 from 1/3.0, graph 0 to 1/3.0, graph 1 nohead dt 3 lc rgb '#808080'
set arrow 2 from 0.75, graph 0 to 0.75, graph 1 nohead dt 3 lc rgb '#808080'
set xlabel 'n / N'
set ylabel 'D (particles per MCS)'
set key top right font ',10'
set xzeroaxis lt 1 lc rgb '#c0c0c0'
plot for [i = 1:3] file(i) every ::1 using ($1 / nof(i)):3:4 with yerrorbars ls lsof(i) \
         title sprintf('D_{hat}, f = %s, N = %d', fl(i), nof(i)), \
     for [i = 1:3] file(i) every ::1 using ($1 / nof(i)):7 with lines ls lsof(i) \
         title sprintf('paper D(n), f = %s', fl(i))
set ylabel 'Γ (particles^2 per MCS)'
set logscale y
set key bottom left
unset xzeroaxis
plot for [i = 1:3] file(i) every ::1 using ($1 / nof(i)):5:6 with yerrorbars ls lsof(i) \
         title sprintf('Γ_{hat}, f = %s', fl(i)), \
     for [i = 1:3] gpof(i) with lines ls lsof(i) dt 2 title sprintf('Γ_{hat} as one constant, f = %s', fl(i)), \
     0.245 with lines lc rgb '#000000' lw 1.5 title 'paper Γ = 0.245'
unset multiplot
