reset
set encoding utf8
set title "Each solver's best Q1 case by case, as a percentage of the best known Q1 of the case\n(the markers of a case side by side; x: m, mu, the cases of cases.csv in its order)" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
set xlabel "case (m, mu)" offset 0,-0.5
set ylabel "best Q1 (% of the best known)"
set xtics ("4, 0.1" 0, "4, 0.5" 1, "3, 0.1" 2, "3, 0.5" 3, "4, 0.1" 4, "4, 0.5" 5, "4, 0.1" 6, "4, 0.5" 7, "3, 0.1" 8, "3, 0.5" 9, "4, 0.1" 10, "4, 0.5" 11) rotate by 90 right font ",8"
set xrange [-0.6:11.6]
set yrange [0:110]
set ytics 20
set grid noxtics ytics
set key outside right top vertical
set label "cube.off" at -0.3, graph 0.04 left rotate by 90 font ",9" noenhanced
set arrow from 1.5, graph 0 to 1.5, graph 1 nohead lc rgb "#808080"
set label "lshape.xy" at 1.7, graph 0.04 left rotate by 90 font ",9" noenhanced
set arrow from 5.5, graph 0 to 5.5, graph 1 nohead lc rgb "#808080"
set label "octahedron.off" at 5.7, graph 0.04 left rotate by 90 font ",9" noenhanced
set arrow from 7.5, graph 0 to 7.5, graph 1 nohead lc rgb "#808080"
set label "square.xy" at 7.7, graph 0.04 left rotate by 90 font ",9" noenhanced
plot "solvers.dat" index 0 using 1:2 with points pt 7 ps 1.1 lc rgb "#0072b2" title "swap", \
     "solvers.dat" index 1 using 1:2 with points pt 5 ps 1.1 lc rgb "#d55e00" title "swap-random", \
     "solvers.dat" index 2 using 1:2 with points pt 9 ps 1.1 lc rgb "#009e73" title "exhaustive"
