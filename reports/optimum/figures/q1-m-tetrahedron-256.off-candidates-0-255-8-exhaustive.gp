reset
set encoding utf8
set title "tetrahedron-256.off candidates 0-255:8: Q1 against m\nsolver exhaustive; best of 1 run per point" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
set xlabel "m, number of contact points"
set ylabel "Q1 (dimensionless: torques scaled by lambda)"
set key left top title "friction"
set xtics 1
set offsets 0.3, 0.3, graph 0.05, graph 0.05
set yrange [0:*]
plot "q1-m-tetrahedron-256.off-candidates-0-255-8-exhaustive.dat" index 0 using 1:2 with linespoints lw 2 pt 7 ps 0.9 lc rgb "#0072b2" title "mu = 0.05", \
     "q1-m-tetrahedron-256.off-candidates-0-255-8-exhaustive.dat" index 1 using 1:2 with linespoints lw 2 pt 7 ps 0.9 lc rgb "#d55e00" title "mu = 0.1", \
     "q1-m-tetrahedron-256.off-candidates-0-255-8-exhaustive.dat" index 2 using 1:2 with linespoints lw 2 pt 7 ps 0.9 lc rgb "#009e73" title "mu = 0.2"
