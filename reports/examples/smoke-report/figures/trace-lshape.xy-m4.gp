reset
set encoding utf8
set title "" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
unset title
set multiplot title "lshape.xy, m = 4: best Q1 so far, as a percentage of the best known Q1 of the case\neach solver: the median over its seeds (in the key), shaded from the worst seed to the best" noenhanced font ",12"
set ylabel "best Q1 so far (% of best known)"
set yrange [0:105]
set ytics 20
set logscale x
set format x "10^{%L}"
set style fill transparent solid 0.18 noborder
unset key
set lmargin at screen 0.07
set rmargin at screen 0.4925
set tmargin at screen 0.8181818182
set bmargin at screen 0.5041322314
set xrange [1:10]
set title "mu = 0.1: best known Q1 0.2267 (the optimum)" noenhanced font ",11"
unset xlabel
plot "trace-lshape.xy-m4.dat" index 0 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-lshape.xy-m4.dat" index 0 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-lshape.xy-m4.dat" index 2 using 1:3:4 with filledcurves lc rgb "#d55e00" notitle, \
     "trace-lshape.xy-m4.dat" index 2 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-lshape.xy-m4.dat" index 4 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.5625
set rmargin at screen 0.985
set tmargin at screen 0.8181818182
set bmargin at screen 0.5041322314
set xrange [1e-06:0.01]
set title "mu = 0.1" noenhanced font ",11"
unset xlabel
plot "trace-lshape.xy-m4.dat" index 1 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-lshape.xy-m4.dat" index 1 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-lshape.xy-m4.dat" index 3 using 1:3:4 with filledcurves lc rgb "#d55e00" notitle, \
     "trace-lshape.xy-m4.dat" index 3 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-lshape.xy-m4.dat" index 5 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.07
set rmargin at screen 0.4925
set tmargin at screen 0.4049586777
set bmargin at screen 0.09090909091
set xrange [1:10]
set title "mu = 0.5: best known Q1 0.4969 (the optimum)" noenhanced font ",11"
set xlabel "quality evaluations"
plot "trace-lshape.xy-m4.dat" index 6 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-lshape.xy-m4.dat" index 6 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-lshape.xy-m4.dat" index 8 using 1:3:4 with filledcurves lc rgb "#d55e00" notitle, \
     "trace-lshape.xy-m4.dat" index 8 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-lshape.xy-m4.dat" index 10 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.5625
set rmargin at screen 0.985
set tmargin at screen 0.4049586777
set bmargin at screen 0.09090909091
set xrange [1e-06:0.01]
set title "mu = 0.5" noenhanced font ",11"
set xlabel "wall time since the solve began (s)"
plot "trace-lshape.xy-m4.dat" index 7 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-lshape.xy-m4.dat" index 7 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-lshape.xy-m4.dat" index 9 using 1:3:4 with filledcurves lc rgb "#d55e00" notitle, \
     "trace-lshape.xy-m4.dat" index 9 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-lshape.xy-m4.dat" index 11 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle
set lmargin at screen 0.07
set rmargin at screen 0.985
set tmargin at screen 0.9239669421
set bmargin at screen 0.8743801653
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
     keyentry with lines lw 2 dt 1 lc rgb "#0072b2" title "swap (2 seeds)", \
     keyentry with lines lw 2 dt 2 lc rgb "#d55e00" title "swap-random (2 seeds)", \
     keyentry with lines lw 2 dt 3 lc rgb "#009e73" title "exhaustive (1 seed)"
unset multiplot
