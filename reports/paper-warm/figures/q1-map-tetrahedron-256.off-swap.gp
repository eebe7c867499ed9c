reset
set encoding utf8
set title "tetrahedron-256.off: Q1 over m and mu\nsolver swap; best of 1 run per point" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
set xlabel "m, number of contact points"
set ylabel "friction coefficient mu"
set cblabel "Q1 (dimensionless)"
set xtics ("4" 0, "5" 1, "6" 2, "7" 3, "8" 4, "9" 5, "10" 6, "11" 7)
set ytics ("0.01" 0, "0.05" 1, "0.1" 2, "0.15" 3, "0.2" 4, "0.25" 5)
set xrange [-0.5:7.5]
set yrange [-0.5:5.5]
set cbrange [0:0.4371787339]
set grid noxtics noytics
unset key
set tics out nomirror
set palette defined (0 "#440154", 0.25 "#3b528b", 0.5 "#21918c", 0.75 "#5ec962", 1 "#fde725")
set style textbox opaque noborder
plot "q1-map-tetrahedron-256.off-swap.dat" using 1:2:3 with image, '' using 1:2:4 with labels boxed font ",9"
