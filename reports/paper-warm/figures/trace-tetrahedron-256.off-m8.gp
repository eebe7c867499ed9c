reset
set encoding utf8
set title "" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
unset title
set multiplot layout 1,2 title "tetrahedron-256.off, m = 8: best Q1 so far, median over its runs (seeds x 6 values of mu), shaded worst to best" noenhanced font ",12"
set ylabel "best Q1 so far (% of the best known Q1 of the case)"
set yrange [0:105]
set logscale x
set format x "10^{%L}"
set style fill transparent solid 0.18 noborder
set xlabel "quality evaluations (log scale)"
set key right bottom
plot "trace-tetrahedron-256.off-m8.dat" index 0 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-m8.dat" index 0 using 1:2 with lines lw 2 lc rgb "#0072b2" title "swap (6 runs)"
set xlabel "wall time since the solve began (s, log scale)"
unset key
plot "trace-tetrahedron-256.off-m8.dat" index 1 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-m8.dat" index 1 using 1:2 with lines lw 2 lc rgb "#0072b2" title "swap (6 runs)"
unset multiplot
