reset
set encoding utf8
set title "" noenhanced font ",12"
set grid lc rgb "#d0d0d0"
set border lc rgb "#404040"
set key noenhanced box lc rgb "#c0c0c0" opaque
unset title
set multiplot layout 1,2 title "ellipse-2x1-400.xy candidates 0-399:25, m = 5: best Q1 so far, median over each label's runs (seeds x 3 values of mu), shaded worst to best" noenhanced font ",12"
set ylabel "best Q1 so far (% of the best known Q1 of the case)"
set yrange [0:105]
set logscale x
set format x "10^{%L}"
set style fill transparent solid 0.18 noborder
set xlabel "quality evaluations (log scale)"
set key right bottom
plot "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 0 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 0 using 1:2 with lines lw 2 lc rgb "#0072b2" title "swap (9 runs)", \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 2 using 1:3:4 with filledcurves lc rgb "#d55e00" notitle, \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 2 using 1:2 with lines lw 2 lc rgb "#d55e00" title "exhaustive (3 runs)", \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 4 using 1:3:4 with filledcurves lc rgb "#009e73" notitle, \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 4 using 1:2 with lines lw 2 lc rgb "#009e73" title "anneal (9 runs)"
set xlabel "wall time since the solve began (s, log scale)"
unset key
plot "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 1 using 1:3:4 with filledcurves lc rgb "#0072b2" notitle, \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 1 using 1:2 with lines lw 2 lc rgb "#0072b2" title "swap (9 runs)", \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 3 using 1:3:4 with filledcurves lc rgb "#d55e00" notitle, \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 3 using 1:2 with lines lw 2 lc rgb "#d55e00" title "exhaustive (3 runs)", \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 5 using 1:3:4 with filledcurves lc rgb "#009e73" notitle, \
     "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.dat" index 5 using 1:2 with lines lw 2 lc rgb "#009e73" title "anneal (9 runs)"
unset multiplot
