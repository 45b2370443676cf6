# Fig. 5: space-time diagrams, f = 0, L = 500: (a) a jam forming (rho = ra),
# (b) a jam forming and dissolving (rho = rb); time across (in 10^6 MCS),
# column down the side. Each sample (one row of antjam diagram, every ea or
# eb MCS) is a column of pixels spanning its ea or eb MCS, so the axis ends
# where the window does: t0 to t0 + mcs.
set datafile separator whitespace
eval size(5, 5.4)
# Column states: empty white, right-only orange, left-only blue, both black
# (four greys apart).
set palette defined (0 '#ffffff', 1 C1, 2 C2, 3 C0)
set palette maxcolors 4
set cbrange [-0.5:3.5]
unset colorbox
unset mxtics
set ylabel 'column x'
set yrange [-0.5:499.5]
set ytics 0, 100, 500
set xlabel 'time (10^6 MCS)'
set multiplot layout 2, 1 margins 0.13, 0.96, 0.09, 0.93 spacing 0, 0.1
unset key
# The colours' key, a row above the panels.
do for [i = 1:3] {
    x = 0.16 + 0.27 * (i - 1)
    set object 90 + i rect from screen x, screen 0.962 to screen x + 0.03, screen 0.982 \
        fc rgb word(C1.' '.C2.' '.C0, i) fs solid 1.0 noborder
    set label 90 + i word('right-only left-only both_directions', i) at screen x + 0.04, screen 0.972 left
}
set label 93 'both directions'
set xrange [t0a / 1e6 : (t0a + ma) / 1e6]
set xtics 0.01 format '%.2f'
eval panel(sprintf('(a) ρ = %s', ra))
plot R.'/diagram_a.txt' matrix using ((t0a + ($2 + 0.5) * ea) / 1e6):1:3 with image notitle
do for [i = 91:93] { unset object i; unset label i }
set xrange [t0b / 1e6 : (t0b + mb) / 1e6]
set xtics 0.005 format '%.3f'
eval panel(sprintf('(b) ρ = %s', rb))
plot R.'/diagram_b.txt' matrix using ((t0b + ($2 + 0.5) * eb) / 1e6):1:3 with image notitle
unset multiplot
