# Fig. 8: the flux J_L of the Langevin equation against rho, Gamma = 0.245
# (antjam sweep --model langevin), on a log y axis as Fig. 3's J.
set xlabel 'density ρ'
set ylabel 'flux J_L'
set logscale y
eval ytics125
set key bottom left
F = R.'/langevin.csv' # columns 3 rho, 4 f, 12 J (antjam sweep --help)
set datafile columnheaders
eval 'plot ' . series(F, 3, 12, 4, 0)
