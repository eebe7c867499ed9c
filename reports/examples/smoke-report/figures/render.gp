# Draws every figure of the report as SVG and PNG (gnuplot 5.4 with its cairo terminals):
#   cd figures && gnuplot render.gp
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-cube.off-swap.svg"
load "q1-m-cube.off-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-cube.off-swap.png"
load "q1-m-cube.off-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-cube.off-swap-random.svg"
load "q1-m-cube.off-swap-random.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-cube.off-swap-random.png"
load "q1-m-cube.off-swap-random.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-cube.off-exhaustive.svg"
load "q1-m-cube.off-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-cube.off-exhaustive.png"
load "q1-m-cube.off-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-lshape.xy-swap.svg"
load "q1-m-lshape.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-lshape.xy-swap.png"
load "q1-m-lshape.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-lshape.xy-swap.svg"
load "q1-map-lshape.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-lshape.xy-swap.png"
load "q1-map-lshape.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-lshape.xy-swap-random.svg"
load "q1-m-lshape.xy-swap-random.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-lshape.xy-swap-random.png"
load "q1-m-lshape.xy-swap-random.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-lshape.xy-swap-random.svg"
load "q1-map-lshape.xy-swap-random.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-lshape.xy-swap-random.png"
load "q1-map-lshape.xy-swap-random.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-lshape.xy-exhaustive.svg"
load "q1-m-lshape.xy-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-lshape.xy-exhaustive.png"
load "q1-m-lshape.xy-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-lshape.xy-exhaustive.svg"
load "q1-map-lshape.xy-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-lshape.xy-exhaustive.png"
load "q1-map-lshape.xy-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-octahedron.off-swap.svg"
load "q1-m-octahedron.off-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-octahedron.off-swap.png"
load "q1-m-octahedron.off-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-octahedron.off-swap-random.svg"
load "q1-m-octahedron.off-swap-random.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-octahedron.off-swap-random.png"
load "q1-m-octahedron.off-swap-random.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-octahedron.off-exhaustive.svg"
load "q1-m-octahedron.off-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-octahedron.off-exhaustive.png"
load "q1-m-octahedron.off-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-square.xy-swap.svg"
load "q1-m-square.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-square.xy-swap.png"
load "q1-m-square.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-square.xy-swap.svg"
load "q1-map-square.xy-swap.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-square.xy-swap.png"
load "q1-map-square.xy-swap.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-square.xy-swap-random.svg"
load "q1-m-square.xy-swap-random.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-square.xy-swap-random.png"
load "q1-m-square.xy-swap-random.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-square.xy-swap-random.svg"
load "q1-map-square.xy-swap-random.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-square.xy-swap-random.png"
load "q1-map-square.xy-swap-random.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-m-square.xy-exhaustive.svg"
load "q1-m-square.xy-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-m-square.xy-exhaustive.png"
load "q1-m-square.xy-exhaustive.gp"
set output
set terminal svg size 720,480 dynamic font "DejaVu Sans,12" background rgb "white"
set output "q1-map-square.xy-exhaustive.svg"
load "q1-map-square.xy-exhaustive.gp"
set output
set terminal pngcairo size 720,480 font "DejaVu Sans,10" background rgb "white"
set output "q1-map-square.xy-exhaustive.png"
load "q1-map-square.xy-exhaustive.gp"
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
set terminal svg size 1080,605 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-cube.off-m4.svg"
load "trace-cube.off-m4.gp"
set output
set terminal pngcairo size 1080,605 font "DejaVu Sans,10" background rgb "white"
set output "trace-cube.off-m4.png"
load "trace-cube.off-m4.gp"
set output
set terminal svg size 1080,605 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-lshape.xy-m3.svg"
load "trace-lshape.xy-m3.gp"
set output
set terminal pngcairo size 1080,605 font "DejaVu Sans,10" background rgb "white"
set output "trace-lshape.xy-m3.png"
load "trace-lshape.xy-m3.gp"
set output
set terminal svg size 1080,605 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-lshape.xy-m4.svg"
load "trace-lshape.xy-m4.gp"
set output
set terminal pngcairo size 1080,605 font "DejaVu Sans,10" background rgb "white"
set output "trace-lshape.xy-m4.png"
load "trace-lshape.xy-m4.gp"
set output
set terminal svg size 1080,605 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-octahedron.off-m4.svg"
load "trace-octahedron.off-m4.gp"
set output
set terminal pngcairo size 1080,605 font "DejaVu Sans,10" background rgb "white"
set output "trace-octahedron.off-m4.png"
load "trace-octahedron.off-m4.gp"
set output
set terminal svg size 1080,605 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-square.xy-m3.svg"
load "trace-square.xy-m3.gp"
set output
set terminal pngcairo size 1080,605 font "DejaVu Sans,10" background rgb "white"
set output "trace-square.xy-m3.png"
load "trace-square.xy-m3.gp"
set output
set terminal svg size 1080,605 dynamic font "DejaVu Sans,12" background rgb "white"
set output "trace-square.xy-m4.svg"
load "trace-square.xy-m4.gp"
set output
set terminal pngcairo size 1080,605 font "DejaVu Sans,10" background rgb "white"
set output "trace-square.xy-m4.png"
load "trace-square.xy-m4.gp"
set output
