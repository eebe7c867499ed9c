#!/bin/sh
# Renders a PLY picture written by holdfast (search/evaluate --ply, info --distance-map) to a
# PNG with gnuplot (Debian's gnuplot-nox): a lit, depth-sorted view of its coloured faces, with
# the picture's title, a key of its colours, or the colour bar of a distance map; each contact
# of a result numbered beside its arrow (the PLY's "label N at x y z" comments). The view is
# framed on a cube around everything drawn, so that no part of the model is cut off at any angle.
#
#   reports/pictures/render-ply.sh IN.ply OUT.png [ELEVATION AZIMUTH [ZOOM]]
#
# ELEVATION and AZIMUTH are gnuplot's `set view` angles in degrees (default 70 and 30: a little
# from above, as one looks at a part on a table); ZOOM is gnuplot's scale of the view (default 1:
# the whole model). The PNG is written to OUT.png.tmp and renamed.
# Only holdfast's own ASCII PLY is read: "3 a b c r g b" faces after x y z vertices.
set -eu

if [ $# -lt 2 ]; then
  echo "usage: $0 IN.ply OUT.png [ELEVATION AZIMUTH [ZOOM]]" >&2
  exit 2
fi
in=$1
out=$2
elevation=${3:-70}
azimuth=${4:-30}
zoom=${5:-1}
command -v gnuplot >/dev/null || { echo "$0: gnuplot is missing (apt-get install gnuplot-nox)" >&2; exit 1; }
[ -r "$in" ] || { echo "$0: $in: cannot read the file" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work" "$out.tmp"' EXIT

# One gnuplot data block per colour (gnuplot 5.4 ignores `fc rgb variable` on polygons, so each
# colour is its own plot clause); a distance map's many colours are rounded to steps of 4 in
# each channel, which no eye tells apart, to keep the clauses few.
awk -v data="$work/faces.dat" -v plot="$work/plot.gp" -v out="$out.tmp" \
    -v elevation="$elevation" -v azimuth="$azimuth" -v zoom="$zoom" '
function quoted(text) { gsub(/\\/, "\\\\", text); gsub(/"/, "\\\"", text); return "\"" text "\"" }
function hex(r, g, b) { return sprintf("#%02x%02x%02x", r, g, b) }
BEGIN { state = "header"; subtitle = ""; note = ""; groups = 0; stops = 0; labels = 0 }
state == "header" {
  if ($1 == "comment") {
    line = $0; sub(/^comment /, "", line)
    if (line ~ /^holdfast (result picture|distance map): /) { title = line; sub(/^holdfast [a-z ]*: /, "", title); next_is_subtitle = 1; next }
    if (next_is_subtitle) { subtitle = line; next_is_subtitle = 0 }
    if ($2 == "colour") names[hex($4, $5, $6)] = $3
    if ($2 == "note") { note = line; sub(/^note /, "", note) }
    if ($2 == "label" && $4 == "at") { label_text[labels] = $3; lx[labels] = $5; ly[labels] = $6; lz[labels] = $7; labels++ }
    if ($2 == "scale") { stop_value[stops] = $3; stop_colour[stops] = hex($4, $5, $6); unit = $7 " " $8; stops++ }
  }
  if ($1 == "element" && $2 == "vertex") vertices = $3
  if ($1 == "element" && $2 == "face") faces = $3
  if ($1 == "end_header") { state = "vertices"; v = 0 }
  next
}
state == "vertices" {
  x[v] = $1; y[v] = $2; z[v] = $3
  if (v == 0) { x0 = x1 = $1; y0 = y1 = $2; z0 = z1 = $3 }
  if ($1 < x0) x0 = $1; if ($1 > x1) x1 = $1
  if ($2 < y0) y0 = $2; if ($2 > y1) y1 = $2
  if ($3 < z0) z0 = $3; if ($3 > z1) z1 = $3
  v++
  if (v == vertices) state = "faces"
  next
}
state == "faces" && NF >= 7 {
  r = $5; g = $6; b = $7
  if (stops > 0) { r = int((r + 2) / 4) * 4; g = int((g + 2) / 4) * 4; b = int((b + 2) / 4) * 4 }
  if (r > 255) r = 255; if (g > 255) g = 255; if (b > 255) b = 255
  key = hex(r, g, b)
  if (!(key in block)) { order[groups++] = key; block[key] = "" }
  block[key] = block[key] sprintf("%s %s %s\n%s %s %s\n%s %s %s\n\n", x[$2], y[$2], z[$2], x[$3], y[$3], z[$3], x[$4], y[$4], z[$4])
}
END {
  if (groups == 0) { print "render-ply: no coloured faces found (is this a holdfast PLY?)" > "/dev/stderr"; exit 2 }
  for (i = 0; i < groups; i++) printf "%s\n", block[order[i]] > data
  print "set terminal pngcairo size 760,600 noenhanced font \"DejaVu Sans,11\"" > plot
  print "set output " quoted(out) > plot
  if (note != "") subtitle = subtitle "\n" note
  print "set title " quoted(title) " . \"\\n\" . " quoted(subtitle) " font \",11\"" > plot
  print "unset border; unset tics; unset xlabel; unset ylabel; unset zlabel" > plot
  print "set view equal xyz" > plot
  # A cube around the vertices and the numbers, centred on them: every view of it fits.
  for (i = 0; i < labels; i++) {
    if (lx[i] < x0) x0 = lx[i]; if (lx[i] > x1) x1 = lx[i]
    if (ly[i] < y0) y0 = ly[i]; if (ly[i] > y1) y1 = ly[i]
    if (lz[i] < z0) z0 = lz[i]; if (lz[i] > z1) z1 = lz[i]
  }
  half = x1 - x0; if (y1 - y0 > half) half = y1 - y0; if (z1 - z0 > half) half = z1 - z0
  half = half / 2; if (half <= 0) half = 1
  printf "set xrange [%.7g:%.7g]\nset yrange [%.7g:%.7g]\nset zrange [%.7g:%.7g]\n", (x0 + x1) / 2 - half, (x0 + x1) / 2 + half, (y0 + y1) / 2 - half, (y0 + y1) / 2 + half, (z0 + z1) / 2 - half, (z0 + z1) / 2 + half > plot
  print "set xyplane relative 0" > plot
  print "set style textbox opaque fc rgb \"white\" border lc rgb \"#404040\"" > plot
  for (i = 0; i < labels; i++) printf "set label %d %s at %.7g, %.7g, %.7g center front boxed font \",12\"\n", i + 1, quoted(label_text[i]), lx[i], ly[i], lz[i] > plot
  print "set view " elevation ", " azimuth ", " zoom > plot
  print "set pm3d depthorder lighting primary 0.55 specular 0.15" > plot
  print "set style fill solid 1.0 noborder" > plot
  print "set key at screen 0.98, screen 0.14 right bottom samplen 1.5 spacing 1.2 box lc rgb \"#c0c0c0\"" > plot
  if (stops > 0) {
    # The colour bar reads the scale from the comments; a clause drawn from no data shows it.
    palette = ""
    for (i = 0; i < stops; i++) palette = palette (i ? ", " : "") stop_value[i] " \"" stop_colour[i] "\""
    print "set palette defined (" palette ")" > plot
    print "set cbrange [" stop_value[0] ":" stop_value[stops - 1] "]" > plot
    print "set colorbox horizontal user origin screen 0.2, screen 0.10 size screen 0.6, screen 0.025" > plot
    print "set cblabel " quoted("distance (" unit "): near dark, far light") > plot
    print "set cbtics" > plot
    print "unset key" > plot
  }
  command = "splot "
  for (i = 0; i < groups; i++) {
    label = (order[i] in names) ? names[order[i]] : ""
    command = command (i ? ", " : "") quoted(data) " index " i " with polygons fc rgb \"" order[i] "\" notitle"
    # Polygons draw no sample in the key: a square point of the colour stands for them.
    if (label != "") keys = keys ", " quoted(data) " index " i " every ::0::0 using 1:2:(NaN) with points pt 5 ps 2 lc rgb \"" order[i] "\" title " quoted(label)
  }
  command = command keys
  if (stops > 0) command = command ", " quoted(data) " index 0 using 1:2:(NaN):(0) with points lc palette notitle"
  print command > plot
}' "$in"
gnuplot "$work/plot.gp"
# For the tests (tests/test_pictures.cpp): the gnuplot script, to check what it draws.
if [ -n "${RENDER_PLY_KEEP_SCRIPT:-}" ]; then cp "$work/plot.gp" "$RENDER_PLY_KEEP_SCRIPT"; fi
mv "$out.tmp" "$out"
