# Fig. 4: the mean cluster size S against the density rho (SCA, L = 500),
# with S's error bars when the sweep has them (sweep --replicas or
# --batches: S_err).
set xlabel 'density ρ'
set ylabel 'mean cluster size S'
set key top left
set yrange [0:*]
set offsets graph 0.02, graph 0.02, graph 0.04, 0
F = R.'/sweep.csv' # columns 3 rho, 4 f, 14 S, S_err_col S_err (antjam sweep --help)
set datafile columnheaders
eval 'plot ' . series(F, 3, 14, 4, S_err_col)
