# Fig. 5: space-time diagrams, f = 0, L = 500: (a) a jam forming (rho = ra),
# (b) a jam forming and dissolving (rho = rb). Red right-only, blue left-only, green both, white empty.
set datafile separator whitespace
if (TERM eq 'png') set terminal pngcairo size 900,900 font 'sans,12'
if (TERM eq 'svg') set terminal svg size 900,900 font 'sans,12' background '#ffffff'
set output OUT
set multiplot layout 2,1 title 'Fig. 5: space-time diagrams, f = 0, L = 500 (red right, blue left, green both)'
set palette defined (0 'white', 1 'red', 2 'blue', 3 'green')
set palette maxcolors 4
set cbrange [-0.5:3.5]
unset colorbox
set ylabel 'column x'
set yrange [0:499]
set xlabel 'MCS'
set title sprintf('(a) a jam forms: ρ = %s', ra)
plot R.'/diagram_a.txt' matrix using (t0a + ($2 + 1) * ea):1:3 with image notitle
set title sprintf('(b) a jam forms and dissolves: ρ = %s', rb)
plot R.'/diagram_b.txt' matrix using (t0b + ($2 + 1) * eb):1:3 with image notitle
unset multiplot
