# Fig. 3: the flux J against the density rho (SCA, L = 500), on a log y axis
# so that the jammed branch (J below 0.01 from rho = 0.1 on) shows, with J's
# error bars when the sweep has them (sweep --replicas or --batches: J_err).
set xlabel 'density ρ'
set ylabel 'flux J'
set logscale y
set format y '10^{%L}'
set key top right
F = R.'/sweep.csv' # columns 3 rho, 4 f, 12 J, J_err_col J_err (antjam sweep --help)
set datafile columnheaders
eval 'plot ' . series(F, 3, 12, 4, J_err_col)
