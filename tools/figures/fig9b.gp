# Fig. 9b: are the flips memoryless? The survival function of the spells of
# free flow (a) and of the jam (b), the fraction of spells longer than t,
# against t / T (T the state's mean lifetime; antjam lifetimes --hist), at
# one N near each f's threshold (fig10_vars' drf<i>, drN<i>), beside
# exp(-t / T), the survival of spells that end at a constant rate.
# t / T = -ln(exponential), the hist file's own column.
eval size(5, 5.5)
set datafile missing ''
H = R.'/lifetimes_hist.csv' # 2 N, 3 f, 4 state, 7 survival, 8 exponential
fl(i) = i == 1 ? drf1 : i == 2 ? drf2 : drf3
nof(i) = i == 1 ? drN1 : i == 2 ? drN2 : drN3
lsof(i) = lsf(real(fl(i)))
at(i, st) = (strcol(4) eq st && is($3, real(fl(i))) && $2 == nof(i) && $7 > 0) ? $7 : 1/0
# The axes end at the data: t / T up to the longest spell drawn, the
# survival down to the smallest fraction drawn.
xmax = 0; ymin = 1
do for [i = 1:3] {
    do for [k = 1:2] {
        st = word('free jam', k)
        stats H every ::1 using (at(i, st) == at(i, st) ? -log($8) : 1/0):(at(i, st)) nooutput
        if (STATS_records > 0) {
            xmax = (STATS_max_x > xmax) ? STATS_max_x : xmax
            ymin = (STATS_min_y < ymin) ? STATS_min_y : ymin
        }
    }
}
set multiplot layout 2, 1 margins 0.15, 0.96, 0.08, 0.96 spacing 0, 0.11
set logscale y
set format y '10^{%L}'
set xrange [0:xmax * 1.02]
set yrange [ymin / 1.5:1.2]
set xlabel 't / T'
set ylabel 'spells longer than t (fraction)'
KEYFONT = fnt(7.5)
set key top right noinvert samplen 2.5 font KEYFONT
do for [k = 1:2] {
    st = word('free jam', k)
    eval panel_above(sprintf('(%s) %s', word('a b', k), k == 1 ? 'free flow' : 'the jam'))
    plot exp(-x) with lines ls 20 title 'exp(-t / T)', \
         for [i = 1:3] H every ::1 using (-log($8)):(at(i, st)) with linespoints ls lsof(i) \
             title sprintf('f = %s, N = %d', fl(i), nof(i))
}
unset multiplot
