# Fig. 8b: the Langevin equation's exact stationary flux (lines) beside the
# simulated one (symbols), Gamma = 0.245.
set title sprintf('Fig. 8b: stationary J_L (lines) and simulated (symbols), Γ = 0.245 (%s scale)', scale)
set xlabel 'ρ'
set ylabel 'J_L'
set xrange [0:0.3]
set yrange [0:*]
F = R.'/langevin.csv'
S = R.'/stationary.csv'
plot S using 3:(is($4,0)?$9:1/0) with lines ls 1 title 'f = 0 stationary', \
     S using 3:(is($4,0.01)?$9:1/0) with lines ls 2 title 'f = 0.01 stationary', \
     S using 3:(is($4,0.3)?$9:1/0) with lines ls 3 title 'f = 0.3 stationary', \
     S using 3:(is($4,1)?$9:1/0) with lines ls 4 title 'f = 1 stationary', \
     F using 3:(is($4,0)?$12:1/0) with points ls 1 notitle, \
     F using 3:(is($4,0.01)?$12:1/0) with points ls 2 notitle, \
     F using 3:(is($4,0.3)?$12:1/0) with points ls 3 notitle, \
     F using 3:(is($4,1)?$12:1/0) with points ls 4 notitle
