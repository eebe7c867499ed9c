reset
set encoding utf8
set title "Each solver's best Q1 case by case, as a percentage of the best known Q1 of the case\n(the markers of a case side by side; x: m, mu, the cases of cases.csv in its order)" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
set xlabel "case (m, mu)" offset 0,-0.5
set ylabel "best Q1 (% of the best known)"
set xtics ("4, 0.05" 0, "4, 0.1" 1, "4, 0.2" 2, "5, 0.05" 3, "5, 0.1" 4, "5, 0.2" 5, "3, 0.05" 6, "3, 0.1" 7, "3, 0.2" 8, "4, 0.05" 9, "4, 0.1" 10, "4, 0.2" 11, "5, 0.05" 12, "5, 0.1" 13, "5, 0.2" 14, "6, 0.05" 15, "6, 0.1" 16, "6, 0.2" 17, "4, 0.05" 18, "4, 0.1" 19, "4, 0.2" 20, "5, 0.05" 21, "5, 0.1" 22, "5, 0.2" 23, "6, 0.05" 24, "6, 0.1" 25, "6, 0.2" 26, "3, 0.05" 27, "3, 0.1" 28, "3, 0.2" 29, "4, 0.05" 30, "4, 0.1" 31, "4, 0.2" 32, "5, 0.05" 33, "5, 0.1" 34, "5, 0.2" 35, "6, 0.05" 36, "6, 0.1" 37, "6, 0.2" 38, "4, 0.05" 39, "4, 0.1" 40, "4, 0.2" 41, "5, 0.05" 42, "5, 0.1" 43, "5, 0.2" 44, "6, 0.05" 45, "6, 0.1" 46, "6, 0.2" 47) rotate by 90 right font ",8"
set xrange [-0.6:47.6]
set yrange [0:110]
set ytics 20
set grid noxtics ytics
set key outside right top vertical
set label "dodecahedron-60.off candidates 0-59:2" at -0.3, graph 0.04 left rotate by 90 font ",9" noenhanced
set arrow from 5.5, graph 0 to 5.5, graph 1 nohead lc rgb "#808080"
set label "ellipse-2x1-400.xy candidates 0-399:25" at 5.7, graph 0.04 left rotate by 90 font ",9" noenhanced
set arrow from 17.5, graph 0 to 17.5, graph 1 nohead lc rgb "#808080"
set label "pawn-312.off candidates 0-311:12" at 17.7, graph 0.04 left rotate by 90 font ",9" noenhanced
set arrow from 26.5, graph 0 to 26.5, graph 1 nohead lc rgb "#808080"
set label "rectangle-3x1.xy" at 26.7, graph 0.04 left rotate by 90 font ",9" noenhanced
set arrow from 38.5, graph 0 to 38.5, graph 1 nohead lc rgb "#808080"
set label "tetrahedron-256.off candidates 0-255:8" at 38.7, graph 0.04 left rotate by 90 font ",9" noenhanced
plot "solvers.dat" index 0 using 1:2 with points pt 7 ps 1.1 lc rgb "#0072b2" title "swap", \
     "solvers.dat" index 1 using 1:2 with points pt 5 ps 1.1 lc rgb "#d55e00" title "exhaustive", \
     "solvers.dat" index 2 using 1:2 with points pt 9 ps 1.1 lc rgb "#009e73" title "anneal"
