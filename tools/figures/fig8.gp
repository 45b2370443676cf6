# Fig. 8: the flux J_L of the Langevin equation against rho, Gamma = 0.245.
set title sprintf('Fig. 8: Langevin flux J_L vs density (Γ = 0.245, L = 500, %s scale)', scale)
set xlabel 'ρ'
set ylabel 'J_L'
set xrange [0:0.3]
set yrange [0:*]
F = R.'/langevin.csv'
plot F using 3:(is($4,0)?$12:1/0) with points ls 1 title 'f = 0', \
     F using 3:(is($4,0.01)?$12:1/0) with points ls 2 title 'f = 0.01', \
     F using 3:(is($4,0.3)?$12:1/0) with points ls 3 title 'f = 0.3', \
     F using 3:(is($4,1)?$12:1/0) with points ls 4 title 'f = 1'
