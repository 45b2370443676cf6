# Fig. 11: the (rho, f) plane of the SCA (L = 500): the flux J, the mean
# cluster size S and the fraction of time jammed (antjam sweep
# --jam-fraction: the LED's rule on n(t)) at every density and f of
# tools/figures/phase.sh's plane, as maps. f is drawn row by row (one row
# per f of phase_f, evenly spaced: log-spaced below 0.1), the paper's four
# f (paper_f) marked at the right; the line is the reduced model's
# saddle-node density N_c(f) / 2L (phase_saddle.csv; antjam saddle-node),
# where the map's jam branch first appears. Variables from phase.sh's
# fig11_vars: jam_col, jam_err_col, phase_f, paper_f, phase_L.
eval size(5.6, 7.5)
KF = fnt(7)
nf = words(phase_f)
# The row of f: its place in phase_f, from 0 (NaN for another f).
row(f, i) = i > nf ? NaN : is(real(word(phase_f, i)), f) ? i - 1 : row(f, i + 1)
r(f) = row(f, 1)
paper(f, i) = i > words(paper_f) ? 0 : is(real(word(paper_f, i)), f) ? 1 : paper(f, i + 1)
F = R.'/phase.csv'        # columns 3 rho, 4 f, 12 J, 14 S, jam_col jam_fraction
SN = R.'/phase_saddle.csv' # f,N_c,n_c,rho_c
# Each map's colours from 0 to its largest value (autoscaling rounds; stats
# before the ranges, which it would apply).
stats F every ::1 using 12 name 'J' nooutput
stats F every ::1 using 14 name 'S' nooutput
set xrange [0.005:0.305]
set yrange [-0.5:nf - 0.5]
set xtics 0.05
set mxtics 5
set ytics () font KF
do for [i = 1:nf] {
    set ytics add (word(phase_f, i) i - 1)
}
unset key
set tics out nomirror
set style fill solid 1.0 noborder
set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')
set cbtics font KF
set ylabel 'f'
do for [i = 1:words(paper_f)] {
    set label i '◀ paper' at graph 1.01, first r(real(word(paper_f, i))) left font KF front
}
set lmargin 10
set rmargin 22
set colorbox user origin graph 1.13, graph 0 size graph 0.035, graph 1
# The saddle-node line, red on the map: N_c / 2L at each f (none: no point).
saddle = 'with linespoints lc rgb "#ff3030" lw 2 pt 7 ps 0.6'
set multiplot layout 3,1
set cblabel 'J'
set cbrange [0:J_max]
unset xlabel
set key top right opaque font KF
plot F every ::1 using 3:(r($4)):(0.0051):(0.51):12 with boxxyerror fc palette notitle, \
     SN every ::1 using 4:(r($1)) @saddle title 'N_c(f) / 2L, the saddle-node'
unset key
set cblabel 'S'
set cbrange [0:S_max]
plot F every ::1 using 3:(r($4)):(0.0051):(0.51):14 with boxxyerror fc palette, \
     SN every ::1 using 4:(r($1)) @saddle
set cblabel 'fraction of time jammed'
set cbrange [0:1]
set xlabel 'ρ'
plot F every ::1 using 3:(r($4)):(0.0051):(0.51):jam_col with boxxyerror fc palette, \
     SN every ::1 using 4:(r($1)) @saddle
unset multiplot
