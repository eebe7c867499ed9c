reset
set encoding utf8
set title "Gap to the best known Q1 of each case, per solver\n(gap = 1 - Q1 / best known; 0 = as good as the best run or the proved optimum)" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
set xlabel "gap to the best known Q1 (%)"
set ylabel "fraction of runs with at most this gap"
set xrange [0:105]
set yrange [0:1.05]
set key at screen 0.5, screen 0.015 center bottom horizontal
set bmargin 6
plot "gaps.dat" index 0 using 1:2 with steps lw 2 lc rgb "#0072b2" title "swap (144 runs)", \
     "gaps.dat" index 1 using 1:2 with steps lw 2 lc rgb "#d55e00" title "exhaustive (48 runs)", \
     "gaps.dat" index 2 using 1:2 with steps lw 2 lc rgb "#009e73" title "anneal (144 runs)"
