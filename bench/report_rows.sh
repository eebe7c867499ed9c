#!/usr/bin/env bash
# The report of a large run log: OBJECTS generated 2D objects laid out as YCB's (every object a
# folder holding part.xy, the same name in each), 100 runs each (m 3-12 x 10 mu, swap), swept
# in 4 shards through GNU parallel, merged, then `holdfast report --no-figures` timed on it
# (the tables and figure scripts; drawing 2 figures per object is gnuplot's time, not counted).
#   bench/report_rows.sh HOLDFAST WORK_DIR [OBJECTS]      (1000 objects: 10^5 rows)
set -euo pipefail
holdfast=$1 work=$2 objects=${3:-1000}
rm -rf "$work" && mkdir -p "$work/objects"
# Object i: a 12-gon whose vertex k lies at radius 1 + 0.5 * ((i * 7 + k * 5) mod 11) / 11.
awk -v n="$objects" -v dir="$work/objects" 'BEGIN {
  for (i = 0; i < n; ++i) {
    folder = sprintf("%s/%04d", dir, i); system("mkdir -p " folder); file = folder "/part.xy"
    for (k = 0; k < 12; ++k) {
      r = 1 + 0.5 * ((i * 7 + k * 5) % 11) / 11; a = 2 * 3.14159265358979 * k / 12
      printf "%.6f %.6f\n", r * cos(a), r * sin(a) > file
    }
    close(file)
  }
}'
cat > "$work/objects.toml" <<TOML
name = "report-rows"
root = "objects"
points = "3-12"
mu = [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]

[[model]]
path = "*/part.xy"
TOML
start=$(date +%s.%N)
parallel --halt now,fail=1 -j2 "$holdfast" sweep "$work/objects.toml" --jobs 1 --quiet --shard {}/4 --output "$work/part{}" ::: 1 2 3 4
"$holdfast" sweep merge "$work"/part{1,2,3,4} --output "$work/merged" > /dev/null
swept=$(date +%s.%N)
echo "rows: $(($(wc -l < "$work/merged/runs.csv") - 1)) in runs.csv; sweep and merge $(echo "$swept - $start" | bc) s"
for attempt in 1 2 3; do
  /usr/bin/time -f "report: %e s wall, %M KB peak" "$holdfast" report "$work/merged" -o "$work/report" --no-figures > /dev/null
done
echo "cases.csv: $(($(wc -l < "$work/report/cases.csv") - 1)) rows"
