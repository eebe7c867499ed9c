#!/usr/bin/env bash
# The report of a large run log: OBJECTS generated 2D objects laid out as YCB's (every object a
# folder holding part.xy, the same name in each), 100 runs each (m 3-12 x 10 mu, swap), swept
# in 4 shards through GNU parallel, merged, then `holdfast report --no-figures` timed on it
# (the tables and figure scripts; drawing 2 + 10 figures per object is gnuplot's time, not
# counted). With BASELINE (another build of holdfast), both are timed on the same log, turn
# about, so that a before and an after are measured under the same load. A log already in WORK
# (WORK/merged, of the same OBJECTS) is reused: the sweep takes minutes, the report seconds.
#   bench/report_rows.sh HOLDFAST WORK_DIR [OBJECTS [BASELINE]]      (1000 objects: 10^5 rows)
# REPORT_ROWS_ATTEMPTS: how many times each is timed (default 3).
set -euo pipefail
holdfast=$1 work=$2 objects=${3:-1000} baseline=${4:-}
if [ "$(cat "$work/objects-swept" 2>/dev/null)" != "$objects" ] || [ ! -s "$work/merged/runs.jsonl" ]; then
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
  echo "$objects" > "$work/objects-swept"
  echo "sweep and merge $(echo "$swept - $start" | bc) s"
fi
echo "rows: $(($(wc -l < "$work/merged/runs.csv") - 1)) in runs.csv, $(wc -l < "$work/merged/traces.jsonl") traces"
for ((attempt = 1; attempt <= ${REPORT_ROWS_ATTEMPTS:-3}; ++attempt)); do
  for program in $baseline "$holdfast"; do
    /usr/bin/time -f "report ($program): %e s wall, %U s user, %S s system, %M KB peak" \
      "$program" report "$work/merged" -o "$work/report-$(basename "$program")" --no-figures > /dev/null
  done
done
if [ -n "$baseline" ]; then  # the same report, byte for byte (but for the command line in summary.md)
  diff -r -q -x summary.md "$work/report-$(basename "$baseline")" "$work/report-$(basename "$holdfast")" \
    && echo "the two reports' tables and figure files are identical"
  diff <(grep -v holdfast "$work/report-$(basename "$baseline")/summary.md") \
       <(grep -v holdfast "$work/report-$(basename "$holdfast")/summary.md") > /dev/null \
    && echo "their summaries too, apart from the lines naming the program"
fi
echo "cases.csv: $(($(wc -l < "$work/report-$(basename "$holdfast")/cases.csv") - 1)) rows," \
     "$(ls "$work/report-$(basename "$holdfast")/figures" | grep -c '\.gp$') figure scripts"
