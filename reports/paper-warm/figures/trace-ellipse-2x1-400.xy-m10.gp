reset
set encoding utf8
set title "" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
unset title
set multiplot title "ellipse-2x1-400.xy, m = 10: best Q1 so far, as a percentage of the best known Q1 of the case\nswap, one line per mu: a single seed: no spread" noenhanced font ",12"
set ylabel "best Q1 so far (% of best known)"
set yrange [0:105]
set ytics 20
set logscale x
set format x "10^{%L}"
set style fill transparent solid 0.18 noborder
unset key
set lmargin at screen 0.07
set rmargin at screen 0.4925
set tmargin at screen 0.7634408602
set bmargin at screen 0.1182795699
set xrange [1:1000]
set title "against quality evaluations" noenhanced font ",11"
set xlabel "quality evaluations"
plot "trace-ellipse-2x1-400.xy-m10.dat" index 0 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 2 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 4 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 6 using 1:2 with lines lw 2 dt 4 lc rgb "#cc79a7" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 8 using 1:2 with lines lw 2 dt 5 lc rgb "#e69f00" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 10 using 1:2 with lines lw 2 dt 1 lc rgb "#56b4e9" notitle
set lmargin at screen 0.5625
set rmargin at screen 0.985
set tmargin at screen 0.7634408602
set bmargin at screen 0.1182795699
set xrange [1e-06:0.01]
set title "against wall time" noenhanced font ",11"
set xlabel "wall time since the solve began (s)"
plot "trace-ellipse-2x1-400.xy-m10.dat" index 1 using 1:2 with lines lw 2 dt 1 lc rgb "#0072b2" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 3 using 1:2 with lines lw 2 dt 2 lc rgb "#d55e00" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 5 using 1:2 with lines lw 2 dt 3 lc rgb "#009e73" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 7 using 1:2 with lines lw 2 dt 4 lc rgb "#cc79a7" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 9 using 1:2 with lines lw 2 dt 5 lc rgb "#e69f00" notitle, \
     "trace-ellipse-2x1-400.xy-m10.dat" index 11 using 1:2 with lines lw 2 dt 1 lc rgb "#56b4e9" notitle
set lmargin at screen 0.07
set rmargin at screen 0.985
set tmargin at screen 0.9010752688
set bmargin at screen 0.8365591398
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
     keyentry with lines lw 2 dt 1 lc rgb "#0072b2" title "mu = 0.01", \
     keyentry with lines lw 2 dt 2 lc rgb "#d55e00" title "mu = 0.05", \
     keyentry with lines lw 2 dt 3 lc rgb "#009e73" title "mu = 0.1", \
     keyentry with lines lw 2 dt 4 lc rgb "#cc79a7" title "mu = 0.15", \
     keyentry with lines lw 2 dt 5 lc rgb "#e69f00" title "mu = 0.2", \
     keyentry with lines lw 2 dt 1 lc rgb "#56b4e9" title "mu = 0.25"
unset multiplot
