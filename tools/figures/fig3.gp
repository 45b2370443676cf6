# Fig. 3: the flux J against the density rho (SCA, L = 500), with J's error
# bars when the sweep has them (sweep --replicas or --batches: J_err).
set title sprintf('Fig. 3: flux J vs density (SCA, L = 500, %s scale)', scale)
set xlabel 'ρ'
set ylabel 'J'
set xrange [0:0.3]
set yrange [0:*]
F = R.'/sweep.csv' # columns 3 rho, 4 f, 12 J, J_err_col J_err (antjam sweep --help)
if (J_err_col > 0) {
    e = J_err_col
    plot F using 3:(is($4,0)&&has(e)?$12:1/0):(column(e)) with yerrorbars ls 1 title 'f = 0', \
         F using 3:(is($4,0.01)&&has(e)?$12:1/0):(column(e)) with yerrorbars ls 2 title 'f = 0.01', \
         F using 3:(is($4,0.3)&&has(e)?$12:1/0):(column(e)) with yerrorbars ls 3 title 'f = 0.3', \
         F using 3:(is($4,1)&&has(e)?$12:1/0):(column(e)) with yerrorbars ls 4 title 'f = 1', \
         F using 3:(is($4,0)&&!has(e)?$12:1/0) with points ls 1 notitle, \
         F using 3:(is($4,0.01)&&!has(e)?$12:1/0) with points ls 2 notitle, \
         F using 3:(is($4,0.3)&&!has(e)?$12:1/0) with points ls 3 notitle, \
         F using 3:(is($4,1)&&!has(e)?$12:1/0) with points ls 4 notitle
} else {
    plot F using 3:(is($4,0)?$12:1/0) with points ls 1 title 'f = 0', \
         F using 3:(is($4,0.01)?$12:1/0) with points ls 2 title 'f = 0.01', \
         F using 3:(is($4,0.3)?$12:1/0) with points ls 3 title 'f = 0.3', \
         F using 3:(is($4,1)?$12:1/0) with points ls 4 title 'f = 1'
}
