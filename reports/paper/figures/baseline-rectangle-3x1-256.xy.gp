reset
set encoding utf8
set title "" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
unset title
set multiplot title "rectangle-3x1-256.xy: the best Q1 of each case, paper-run (solid) against the baseline paper-all-elements-run (dashed)" noenhanced font ",12"
unset key
set xlabel "m, number of contact points"
set xtics 1
set xrange [2.5:11.5]
set lmargin at screen 0.07
set rmargin at screen 0.4925
set tmargin at screen 0.7814814815
set bmargin at screen 0.1074074074
set title "Q1 against m" font ",11"
set ylabel "Q1 (dimensionless: torques scaled by lambda)"
set yrange [0:*]
plot "baseline-rectangle-3x1-256.xy.dat" index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#0072b2" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 0 using 1:3 with linespoints lw 2 dt 2 pt 6 ps 0.8 lc rgb "#0072b2" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 1 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#d55e00" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 1 using 1:3 with linespoints lw 2 dt 2 pt 6 ps 0.8 lc rgb "#d55e00" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 2 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#009e73" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 2 using 1:3 with linespoints lw 2 dt 2 pt 6 ps 0.8 lc rgb "#009e73" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 3 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#cc79a7" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 3 using 1:3 with linespoints lw 2 dt 2 pt 6 ps 0.8 lc rgb "#cc79a7" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 4 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#e69f00" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 4 using 1:3 with linespoints lw 2 dt 2 pt 6 ps 0.8 lc rgb "#e69f00" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 5 using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#56b4e9" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 5 using 1:3 with linespoints lw 2 dt 2 pt 6 ps 0.8 lc rgb "#56b4e9" notitle
set lmargin at screen 0.5625
set rmargin at screen 0.985
set tmargin at screen 0.7814814815
set bmargin at screen 0.1074074074
set title "Q1 relative to the baseline: (Q1 - baseline Q1) / baseline Q1" font ",11"
set ylabel "relative difference (%)"
set yrange [-1:1]
plot 0 with lines lc rgb "#808080" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 0 using 1:4 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#0072b2" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 1 using 1:4 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#d55e00" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 2 using 1:4 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#009e73" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 3 using 1:4 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#cc79a7" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 4 using 1:4 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#e69f00" notitle, \
     "baseline-rectangle-3x1-256.xy.dat" index 5 using 1:4 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#56b4e9" notitle
set lmargin at screen 0.07
set rmargin at screen 0.985
set tmargin at screen 0.9333333333
set bmargin at screen 0.8444444444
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
     keyentry with linespoints lw 2 pt 7 ps 0.8 lc rgb "#0072b2" title "mu = 0.01", \
     keyentry with linespoints lw 2 pt 7 ps 0.8 lc rgb "#d55e00" title "mu = 0.05", \
     keyentry with linespoints lw 2 pt 7 ps 0.8 lc rgb "#009e73" title "mu = 0.1", \
     keyentry with linespoints lw 2 pt 7 ps 0.8 lc rgb "#cc79a7" title "mu = 0.15", \
     keyentry with linespoints lw 2 pt 7 ps 0.8 lc rgb "#e69f00" title "mu = 0.2", \
     keyentry with linespoints lw 2 pt 7 ps 0.8 lc rgb "#56b4e9" title "mu = 0.25", \
     keyentry with lines lw 2 lc rgb "#404040" title "paper-run", \
     keyentry with lines lw 2 dt 2 lc rgb "#404040" title "paper-all-elements-run"
unset multiplot
