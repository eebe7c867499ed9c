# Draws every figure of the report as SVG and PNG (gnuplot 5.4 with its cairo terminals):
#   cd figures && gnuplot render.gp
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-dodecahedron-60.off-candidates-0-59-2-swap.svg"
load "q1-m-dodecahedron-60.off-candidates-0-59-2-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-dodecahedron-60.off-candidates-0-59-2-swap.png"
load "q1-m-dodecahedron-60.off-candidates-0-59-2-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-dodecahedron-60.off-candidates-0-59-2-swap.svg"
load "q1-map-dodecahedron-60.off-candidates-0-59-2-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-dodecahedron-60.off-candidates-0-59-2-swap.png"
load "q1-map-dodecahedron-60.off-candidates-0-59-2-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-dodecahedron-60.off-candidates-0-59-2-exhaustive.svg"
load "q1-m-dodecahedron-60.off-candidates-0-59-2-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-dodecahedron-60.off-candidates-0-59-2-exhaustive.png"
load "q1-m-dodecahedron-60.off-candidates-0-59-2-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-dodecahedron-60.off-candidates-0-59-2-exhaustive.svg"
load "q1-map-dodecahedron-60.off-candidates-0-59-2-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-dodecahedron-60.off-candidates-0-59-2-exhaustive.png"
load "q1-map-dodecahedron-60.off-candidates-0-59-2-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-dodecahedron-60.off-candidates-0-59-2-anneal.svg"
load "q1-m-dodecahedron-60.off-candidates-0-59-2-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-dodecahedron-60.off-candidates-0-59-2-anneal.png"
load "q1-m-dodecahedron-60.off-candidates-0-59-2-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-dodecahedron-60.off-candidates-0-59-2-anneal.svg"
load "q1-map-dodecahedron-60.off-candidates-0-59-2-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-dodecahedron-60.off-candidates-0-59-2-anneal.png"
load "q1-map-dodecahedron-60.off-candidates-0-59-2-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-swap.svg"
load "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-swap.png"
load "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-swap.svg"
load "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-swap.png"
load "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-exhaustive.svg"
load "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-exhaustive.png"
load "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-exhaustive.svg"
load "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-exhaustive.png"
load "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-anneal.svg"
load "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-anneal.png"
load "q1-m-ellipse-2x1-400.xy-candidates-0-399-25-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-anneal.svg"
load "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-anneal.png"
load "q1-map-ellipse-2x1-400.xy-candidates-0-399-25-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-pawn-312.off-candidates-0-311-12-swap.svg"
load "q1-m-pawn-312.off-candidates-0-311-12-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-pawn-312.off-candidates-0-311-12-swap.png"
load "q1-m-pawn-312.off-candidates-0-311-12-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-pawn-312.off-candidates-0-311-12-swap.svg"
load "q1-map-pawn-312.off-candidates-0-311-12-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-pawn-312.off-candidates-0-311-12-swap.png"
load "q1-map-pawn-312.off-candidates-0-311-12-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-pawn-312.off-candidates-0-311-12-exhaustive.svg"
load "q1-m-pawn-312.off-candidates-0-311-12-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-pawn-312.off-candidates-0-311-12-exhaustive.png"
load "q1-m-pawn-312.off-candidates-0-311-12-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-pawn-312.off-candidates-0-311-12-exhaustive.svg"
load "q1-map-pawn-312.off-candidates-0-311-12-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-pawn-312.off-candidates-0-311-12-exhaustive.png"
load "q1-map-pawn-312.off-candidates-0-311-12-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-pawn-312.off-candidates-0-311-12-anneal.svg"
load "q1-m-pawn-312.off-candidates-0-311-12-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-pawn-312.off-candidates-0-311-12-anneal.png"
load "q1-m-pawn-312.off-candidates-0-311-12-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-pawn-312.off-candidates-0-311-12-anneal.svg"
load "q1-map-pawn-312.off-candidates-0-311-12-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-pawn-312.off-candidates-0-311-12-anneal.png"
load "q1-map-pawn-312.off-candidates-0-311-12-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-rectangle-3x1.xy-swap.svg"
load "q1-m-rectangle-3x1.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-rectangle-3x1.xy-swap.png"
load "q1-m-rectangle-3x1.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-rectangle-3x1.xy-swap.svg"
load "q1-map-rectangle-3x1.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-rectangle-3x1.xy-swap.png"
load "q1-map-rectangle-3x1.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-rectangle-3x1.xy-exhaustive.svg"
load "q1-m-rectangle-3x1.xy-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-rectangle-3x1.xy-exhaustive.png"
load "q1-m-rectangle-3x1.xy-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-rectangle-3x1.xy-exhaustive.svg"
load "q1-map-rectangle-3x1.xy-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-rectangle-3x1.xy-exhaustive.png"
load "q1-map-rectangle-3x1.xy-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-rectangle-3x1.xy-anneal.svg"
load "q1-m-rectangle-3x1.xy-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-rectangle-3x1.xy-anneal.png"
load "q1-m-rectangle-3x1.xy-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-rectangle-3x1.xy-anneal.svg"
load "q1-map-rectangle-3x1.xy-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-rectangle-3x1.xy-anneal.png"
load "q1-map-rectangle-3x1.xy-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-tetrahedron-256.off-candidates-0-255-8-swap.svg"
load "q1-m-tetrahedron-256.off-candidates-0-255-8-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-tetrahedron-256.off-candidates-0-255-8-swap.png"
load "q1-m-tetrahedron-256.off-candidates-0-255-8-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-tetrahedron-256.off-candidates-0-255-8-swap.svg"
load "q1-map-tetrahedron-256.off-candidates-0-255-8-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-tetrahedron-256.off-candidates-0-255-8-swap.png"
load "q1-map-tetrahedron-256.off-candidates-0-255-8-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-tetrahedron-256.off-candidates-0-255-8-exhaustive.svg"
load "q1-m-tetrahedron-256.off-candidates-0-255-8-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-tetrahedron-256.off-candidates-0-255-8-exhaustive.png"
load "q1-m-tetrahedron-256.off-candidates-0-255-8-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-tetrahedron-256.off-candidates-0-255-8-exhaustive.svg"
load "q1-map-tetrahedron-256.off-candidates-0-255-8-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-tetrahedron-256.off-candidates-0-255-8-exhaustive.png"
load "q1-map-tetrahedron-256.off-candidates-0-255-8-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-tetrahedron-256.off-candidates-0-255-8-anneal.svg"
load "q1-m-tetrahedron-256.off-candidates-0-255-8-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-tetrahedron-256.off-candidates-0-255-8-anneal.png"
load "q1-m-tetrahedron-256.off-candidates-0-255-8-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-tetrahedron-256.off-candidates-0-255-8-anneal.svg"
load "q1-map-tetrahedron-256.off-candidates-0-255-8-anneal.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-tetrahedron-256.off-candidates-0-255-8-anneal.png"
load "q1-map-tetrahedron-256.off-candidates-0-255-8-anneal.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "gaps.svg"
load "gaps.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "gaps.png"
load "gaps.gp"
set output
set terminal svg size 1080,540 dynamic font "DejaVu Sans,12" background rgb "white"
set output "solvers.svg"
load "solvers.gp"
set output
set terminal pngcairo size 1080,540 font "DejaVu Sans,10" background rgb "white"
set output "solvers.png"
load "solvers.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-60.off-candidates-0-59-2-m4.svg"
load "trace-dodecahedron-60.off-candidates-0-59-2-m4.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-60.off-candidates-0-59-2-m4.png"
load "trace-dodecahedron-60.off-candidates-0-59-2-m4.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-dodecahedron-60.off-candidates-0-59-2-m5.svg"
load "trace-dodecahedron-60.off-candidates-0-59-2-m5.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-dodecahedron-60.off-candidates-0-59-2-m5.png"
load "trace-dodecahedron-60.off-candidates-0-59-2-m5.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-candidates-0-399-25-m3.svg"
load "trace-ellipse-2x1-400.xy-candidates-0-399-25-m3.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-candidates-0-399-25-m3.png"
load "trace-ellipse-2x1-400.xy-candidates-0-399-25-m3.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-candidates-0-399-25-m4.svg"
load "trace-ellipse-2x1-400.xy-candidates-0-399-25-m4.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-candidates-0-399-25-m4.png"
load "trace-ellipse-2x1-400.xy-candidates-0-399-25-m4.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.svg"
load "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.png"
load "trace-ellipse-2x1-400.xy-candidates-0-399-25-m5.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-ellipse-2x1-400.xy-candidates-0-399-25-m6.svg"
load "trace-ellipse-2x1-400.xy-candidates-0-399-25-m6.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-ellipse-2x1-400.xy-candidates-0-399-25-m6.png"
load "trace-ellipse-2x1-400.xy-candidates-0-399-25-m6.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-312.off-candidates-0-311-12-m4.svg"
load "trace-pawn-312.off-candidates-0-311-12-m4.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-312.off-candidates-0-311-12-m4.png"
load "trace-pawn-312.off-candidates-0-311-12-m4.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-312.off-candidates-0-311-12-m5.svg"
load "trace-pawn-312.off-candidates-0-311-12-m5.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-312.off-candidates-0-311-12-m5.png"
load "trace-pawn-312.off-candidates-0-311-12-m5.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-pawn-312.off-candidates-0-311-12-m6.svg"
load "trace-pawn-312.off-candidates-0-311-12-m6.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-pawn-312.off-candidates-0-311-12-m6.png"
load "trace-pawn-312.off-candidates-0-311-12-m6.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1.xy-m3.svg"
load "trace-rectangle-3x1.xy-m3.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1.xy-m3.png"
load "trace-rectangle-3x1.xy-m3.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1.xy-m4.svg"
load "trace-rectangle-3x1.xy-m4.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1.xy-m4.png"
load "trace-rectangle-3x1.xy-m4.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1.xy-m5.svg"
load "trace-rectangle-3x1.xy-m5.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1.xy-m5.png"
load "trace-rectangle-3x1.xy-m5.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-rectangle-3x1.xy-m6.svg"
load "trace-rectangle-3x1.xy-m6.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-rectangle-3x1.xy-m6.png"
load "trace-rectangle-3x1.xy-m6.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-candidates-0-255-8-m4.svg"
load "trace-tetrahedron-256.off-candidates-0-255-8-m4.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-candidates-0-255-8-m4.png"
load "trace-tetrahedron-256.off-candidates-0-255-8-m4.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-candidates-0-255-8-m5.svg"
load "trace-tetrahedron-256.off-candidates-0-255-8-m5.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-candidates-0-255-8-m5.png"
load "trace-tetrahedron-256.off-candidates-0-255-8-m5.gp"
set output
set terminal svg size 1080,855 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-tetrahedron-256.off-candidates-0-255-8-m6.svg"
load "trace-tetrahedron-256.off-candidates-0-255-8-m6.gp"
set output
set terminal pngcairo size 1080,855 font "DejaVu Sans,10" background rgb "white"
set output "trace-tetrahedron-256.off-candidates-0-255-8-m6.png"
load "trace-tetrahedron-256.off-candidates-0-255-8-m6.gp"
set output
