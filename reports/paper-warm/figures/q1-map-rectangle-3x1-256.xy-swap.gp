reset
set encoding utf8
set title "rectangle-3x1-256.xy: Q1 over m and mu\nsolver swap; best of 1 run per point" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
set xlabel "m, number of contact points"
set ylabel "friction coefficient mu"
set cblabel "Q1 (dimensionless)"
set xtics ("3" 0, "4" 1, "5" 2, "6" 3, "7" 4, "8" 5, "9" 6, "10" 7, "11" 8)
set ytics ("0.01" 0, "0.05" 1, "0.1" 2, "0.15" 3, "0.2" 4, "0.25" 5)
set xrange [-0.5:8.5]
set yrange [-0.5:5.5]
set cbrange [0:0.8581390488]
set grid noxtics noytics
unset key
set tics out nomirror
set palette defined (0 "#440154", 0.25 "#3b528b", 0.5 "#21918c", 0.75 "#5ec962", 1 "#fde725")
set style textbox opaque noborder
plot "q1-map-rectangle-3x1-256.xy-swap.dat" using 1:2:3 with image, '' using 1:2:4 with labels boxed font ",9"
