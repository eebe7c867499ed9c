reset
set encoding utf8
set title "pawn-312.off candidates 0-311:12: Q1 over m and mu\nsolver swap; best of 3 runs per point" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
set xlabel "m, number of contact points"
set ylabel "friction coefficient mu"
set cblabel "Q1 (dimensionless)"
set xtics ("4" 0, "5" 1, "6" 2)
set ytics ("0.05" 0, "0.1" 1, "0.2" 2)
set xrange [-0.5:2.5]
set yrange [-0.5:2.5]
set cbrange [0:0.05061477553]
set grid noxtics noytics
unset key
set tics out nomirror
set palette defined (0 "#440154", 0.25 "#3b528b", 0.5 "#21918c", 0.75 "#5ec962", 1 "#fde725")
set style textbox opaque noborder
plot "q1-map-pawn-312.off-candidates-0-311-12-swap.dat" using 1:2:3 with image, '' using 1:2:4 with labels boxed font ",9"
