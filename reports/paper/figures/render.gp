# Draws every figure of the report as SVG and PNG (gnuplot 5.4 with its cairo terminals):
#   cd figures && gnuplot render.gp
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-dodecahedron-960.off-swap.svg"
load "q1-m-dodecahedron-960.off-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-dodecahedron-960.off-swap.png"
load "q1-m-dodecahedron-960.off-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-dodecahedron-960.off-swap.svg"
load "q1-map-dodecahedron-960.off-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-dodecahedron-960.off-swap.png"
load "q1-map-dodecahedron-960.off-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-ellipse-2x1-400.xy-swap.svg"
load "q1-m-ellipse-2x1-400.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-ellipse-2x1-400.xy-swap.png"
load "q1-m-ellipse-2x1-400.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-ellipse-2x1-400.xy-swap.svg"
load "q1-map-ellipse-2x1-400.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-ellipse-2x1-400.xy-swap.png"
load "q1-map-ellipse-2x1-400.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-pawn-1248.off-swap.svg"
load "q1-m-pawn-1248.off-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-pawn-1248.off-swap.png"
load "q1-m-pawn-1248.off-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-pawn-1248.off-swap.svg"
load "q1-map-pawn-1248.off-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-pawn-1248.off-swap.png"
load "q1-map-pawn-1248.off-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-rectangle-3x1-256.xy-swap.svg"
load "q1-m-rectangle-3x1-256.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-rectangle-3x1-256.xy-swap.png"
load "q1-m-rectangle-3x1-256.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-rectangle-3x1-256.xy-swap.svg"
load "q1-map-rectangle-3x1-256.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-rectangle-3x1-256.xy-swap.png"
load "q1-map-rectangle-3x1-256.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-tetrahedron-256.off-swap.svg"
load "q1-m-tetrahedron-256.off-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-tetrahedron-256.off-swap.png"
load "q1-m-tetrahedron-256.off-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-tetrahedron-256.off-swap.svg"
load "q1-map-tetrahedron-256.off-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-tetrahedron-256.off-swap.png"
load "q1-map-tetrahedron-256.off-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "gaps.svg"
load "gaps.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "gaps.png"
load "gaps.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-960.off-m4.svg"
load "trace-dodecahedron-960.off-m4.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-960.off-m4.png"
load "trace-dodecahedron-960.off-m4.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-960.off-m5.svg"
load "trace-dodecahedron-960.off-m5.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-960.off-m5.png"
load "trace-dodecahedron-960.off-m5.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-960.off-m6.svg"
load "trace-dodecahedron-960.off-m6.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-960.off-m6.png"
load "trace-dodecahedron-960.off-m6.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-960.off-m7.svg"
load "trace-dodecahedron-960.off-m7.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-960.off-m7.png"
load "trace-dodecahedron-960.off-m7.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-960.off-m8.svg"
load "trace-dodecahedron-960.off-m8.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-960.off-m8.png"
load "trace-dodecahedron-960.off-m8.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-960.off-m9.svg"
load "trace-dodecahedron-960.off-m9.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-960.off-m9.png"
load "trace-dodecahedron-960.off-m9.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-960.off-m10.svg"
load "trace-dodecahedron-960.off-m10.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-960.off-m10.png"
load "trace-dodecahedron-960.off-m10.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-960.off-m11.svg"
load "trace-dodecahedron-960.off-m11.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-960.off-m11.png"
load "trace-dodecahedron-960.off-m11.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m3.svg"
load "trace-ellipse-2x1-400.xy-m3.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m3.png"
load "trace-ellipse-2x1-400.xy-m3.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m4.svg"
load "trace-ellipse-2x1-400.xy-m4.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m4.png"
load "trace-ellipse-2x1-400.xy-m4.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m5.svg"
load "trace-ellipse-2x1-400.xy-m5.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m5.png"
load "trace-ellipse-2x1-400.xy-m5.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m6.svg"
load "trace-ellipse-2x1-400.xy-m6.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m6.png"
load "trace-ellipse-2x1-400.xy-m6.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m7.svg"
load "trace-ellipse-2x1-400.xy-m7.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m7.png"
load "trace-ellipse-2x1-400.xy-m7.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m8.svg"
load "trace-ellipse-2x1-400.xy-m8.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m8.png"
load "trace-ellipse-2x1-400.xy-m8.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m9.svg"
load "trace-ellipse-2x1-400.xy-m9.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m9.png"
load "trace-ellipse-2x1-400.xy-m9.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m10.svg"
load "trace-ellipse-2x1-400.xy-m10.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m10.png"
load "trace-ellipse-2x1-400.xy-m10.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m11.svg"
load "trace-ellipse-2x1-400.xy-m11.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-m11.png"
load "trace-ellipse-2x1-400.xy-m11.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-1248.off-m4.svg"
load "trace-pawn-1248.off-m4.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-1248.off-m4.png"
load "trace-pawn-1248.off-m4.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-1248.off-m5.svg"
load "trace-pawn-1248.off-m5.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-1248.off-m5.png"
load "trace-pawn-1248.off-m5.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-1248.off-m6.svg"
load "trace-pawn-1248.off-m6.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-1248.off-m6.png"
load "trace-pawn-1248.off-m6.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-1248.off-m7.svg"
load "trace-pawn-1248.off-m7.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-1248.off-m7.png"
load "trace-pawn-1248.off-m7.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-1248.off-m8.svg"
load "trace-pawn-1248.off-m8.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-1248.off-m8.png"
load "trace-pawn-1248.off-m8.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-1248.off-m9.svg"
load "trace-pawn-1248.off-m9.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-1248.off-m9.png"
load "trace-pawn-1248.off-m9.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-1248.off-m10.svg"
load "trace-pawn-1248.off-m10.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-1248.off-m10.png"
load "trace-pawn-1248.off-m10.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-1248.off-m11.svg"
load "trace-pawn-1248.off-m11.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-1248.off-m11.png"
load "trace-pawn-1248.off-m11.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m3.svg"
load "trace-rectangle-3x1-256.xy-m3.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m3.png"
load "trace-rectangle-3x1-256.xy-m3.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m4.svg"
load "trace-rectangle-3x1-256.xy-m4.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m4.png"
load "trace-rectangle-3x1-256.xy-m4.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m5.svg"
load "trace-rectangle-3x1-256.xy-m5.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m5.png"
load "trace-rectangle-3x1-256.xy-m5.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m6.svg"
load "trace-rectangle-3x1-256.xy-m6.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m6.png"
load "trace-rectangle-3x1-256.xy-m6.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m7.svg"
load "trace-rectangle-3x1-256.xy-m7.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m7.png"
load "trace-rectangle-3x1-256.xy-m7.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m8.svg"
load "trace-rectangle-3x1-256.xy-m8.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m8.png"
load "trace-rectangle-3x1-256.xy-m8.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m9.svg"
load "trace-rectangle-3x1-256.xy-m9.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m9.png"
load "trace-rectangle-3x1-256.xy-m9.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m10.svg"
load "trace-rectangle-3x1-256.xy-m10.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m10.png"
load "trace-rectangle-3x1-256.xy-m10.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m11.svg"
load "trace-rectangle-3x1-256.xy-m11.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1-256.xy-m11.png"
load "trace-rectangle-3x1-256.xy-m11.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-m4.svg"
load "trace-tetrahedron-256.off-m4.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-m4.png"
load "trace-tetrahedron-256.off-m4.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-m5.svg"
load "trace-tetrahedron-256.off-m5.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-m5.png"
load "trace-tetrahedron-256.off-m5.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-m6.svg"
load "trace-tetrahedron-256.off-m6.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-m6.png"
load "trace-tetrahedron-256.off-m6.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-m7.svg"
load "trace-tetrahedron-256.off-m7.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-m7.png"
load "trace-tetrahedron-256.off-m7.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-m8.svg"
load "trace-tetrahedron-256.off-m8.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-m8.png"
load "trace-tetrahedron-256.off-m8.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-m9.svg"
load "trace-tetrahedron-256.off-m9.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-m9.png"
load "trace-tetrahedron-256.off-m9.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-m10.svg"
load "trace-tetrahedron-256.off-m10.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-m10.png"
load "trace-tetrahedron-256.off-m10.gp"
set output
set terminal svg size 1080,465 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-m11.svg"
load "trace-tetrahedron-256.off-m11.gp"
set output
set terminal pngcairo size 1080,465 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-m11.png"
load "trace-tetrahedron-256.off-m11.gp"
set output
set terminal svg size 1080,540 dynamic font "DejaVu Sans,12" background rgb "white"
set output "baseline-dodecahedron-960.off.svg"
load "baseline-dodecahedron-960.off.gp"
set output
set terminal pngcairo size 1080,540 font "DejaVu Sans,10" background rgb "white"
set output "baseline-dodecahedron-960.off.png"
load "baseline-dodecahedron-960.off.gp"
set output
set terminal svg size 1080,540 dynamic font "DejaVu Sans,12" background rgb "white"
set output "baseline-ellipse-2x1-400.xy.svg"
load "baseline-ellipse-2x1-400.xy.gp"
set output
set terminal pngcairo size 1080,540 font "DejaVu Sans,10" background rgb "white"
set output "baseline-ellipse-2x1-400.xy.png"
load "baseline-ellipse-2x1-400.xy.gp"
set output
set terminal svg size 1080,540 dynamic font "DejaVu Sans,12" background rgb "white"
set output "baseline-pawn-1248.off.svg"
load "baseline-pawn-1248.off.gp"
set output
set terminal pngcairo size 1080,540 font "DejaVu Sans,10" background rgb "white"
set output "baseline-pawn-1248.off.png"
load "baseline-pawn-1248.off.gp"
set output
set terminal svg size 1080,540 dynamic font "DejaVu Sans,12" background rgb "white"
set output "baseline-rectangle-3x1-256.xy.svg"
load "baseline-rectangle-3x1-256.xy.gp"
set output
set terminal pngcairo size 1080,540 font "DejaVu Sans,10" background rgb "white"
set output "baseline-rectangle-3x1-256.xy.png"
load "baseline-rectangle-3x1-256.xy.gp"
set output
set terminal svg size 1080,540 dynamic font "DejaVu Sans,12" background rgb "white"
set output "baseline-tetrahedron-256.off.svg"
load "baseline-tetrahedron-256.off.gp"
set output
set terminal pngcairo size 1080,540 font "DejaVu Sans,10" background rgb "white"
set output "baseline-tetrahedron-256.off.png"
load "baseline-tetrahedron-256.off.gp"
set output
