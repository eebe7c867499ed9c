reset
set encoding utf8
set title "" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
unset title
set multiplot title "tetrahedron-256.off candidates 0-255:8, m = 4: best Q1 so far, as a percentage of the best known Q1 of the case\neach solver: the median over its seeds (in the key), shaded from the worst seed to the best" noenhanced font ",12"
set ylabel "best Q1 so far (% of best known)"
set yrange [0:105]
set ytics 20
set logscale x
set format x "10^{%L}"
set style fill transparent solid 0.18 noborder
unset key
set lmargin at screen 0.07
set rmargin at screen 0.4925
set tmargin at screen 0.8713450292
set bmargin at screen 0.649122807
set xrange [1:10000]
set title "mu = 0.05: best known Q1 0.00817 (the optimum)" noenhanced font ",11"
unset xlabel
plot "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 0 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 0 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 2 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 4 using 1:3:4 with filledcurves lc rgb "#009e73" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 4 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.5625
set rmargin at screen 0.985
set tmargin at screen 0.8713450292
set bmargin at screen 0.649122807
set xrange [1e-05:0.1]
set title "mu = 0.05" noenhanced font ",11"
unset xlabel
plot "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 1 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 1 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 3 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 5 using 1:3:4 with filledcurves lc rgb "#009e73" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 5 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.07
set rmargin at screen 0.4925
set tmargin at screen 0.5789473684
set bmargin at screen 0.3567251462
set xrange [1:10000]
set title "mu = 0.1: best known Q1 0.0183 (the optimum)" noenhanced font ",11"
unset xlabel
plot "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 6 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 6 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 8 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 10 using 1:3:4 with filledcurves lc rgb "#009e73" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 10 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.5625
set rmargin at screen 0.985
set tmargin at screen 0.5789473684
set bmargin at screen 0.3567251462
set xrange [1e-05:0.1]
set title "mu = 0.1" noenhanced font ",11"
unset xlabel
plot "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 7 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 7 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 9 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 11 using 1:3:4 with filledcurves lc rgb "#009e73" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 11 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.07
set rmargin at screen 0.4925
set tmargin at screen 0.2865497076
set bmargin at screen 0.06432748538
set xrange [1:10000]
set title "mu = 0.2: best known Q1 0.06894 (the optimum)" noenhanced font ",11"
set xlabel "quality evaluations"
plot "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 12 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 12 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 14 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 16 using 1:3:4 with filledcurves lc rgb "#009e73" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 16 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.5625
set rmargin at screen 0.985
set tmargin at screen 0.2865497076
set bmargin at screen 0.06432748538
set xrange [1e-05:0.1]
set title "mu = 0.2" noenhanced font ",11"
set xlabel "wall time since the solve began (s)"
plot "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 13 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 13 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 15 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 17 using 1:3:4 with filledcurves lc rgb "#009e73" notitle, \
     "trace-tetrahedron-256.off-candidates-0-255-8-m4.dat" index 17 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.07
set rmargin at screen 0.985
set tmargin at screen 0.9461988304
set bmargin at screen 0.9111111111
unset title
unset xlabel
unset ylabel
unset border
unset tics
unset logscale x
set xrange [0:1]
set yrange [0:1]
set key center center horizontal samplen 3 width 2
plot NaN notitle, \
     keyentry with lines lw 2 dt 1 lc rgb "#0072b2" title "swap (3 seeds)", \
     keyentry with lines lw 2 dt 2 lc rgb "#d55e00" title "exhaustive (1 seed)", \
     keyentry with lines lw 2 dt 3 lc rgb "#009e73" title "anneal (3 seeds)"
unset multiplot
