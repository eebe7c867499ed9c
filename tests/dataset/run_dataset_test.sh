#!/usr/bin/env bash
# A generated dataset laid out as YCB or Dex-Net lay theirs out (every object a folder holding
# textured.obj), swept in 4 shards through GNU parallel, merged and reported. Every object stays
# a model of its own though every file has the same name: one row per object in runs.csv and
# cases.csv, one Q1 figure per object. Exit 77 (ctest: skipped) without GNU parallel.
#   run_dataset_test.sh HOLDFAST WORK_DIR [OBJECTS]
set -uo pipefail
holdfast=$1 work=$2 objects=${3:-1000}
fail() { echo "FAILED: $*"; exit 1; }
command -v parallel >/dev/null 2>&1 || { echo "SKIPPED: GNU parallel is not installed (apt-get install parallel)"; exit 77; }

rm -rf "$work" && mkdir -p "$work/objects" || fail "cannot create $work"
# Object i: the tetrahedron (0,0,0), (a,0,0), (0,1,0), (0,0,1), a from 1.00 to 10.99, faces outward.
for ((i = 0; i < objects; ++i)); do
  printf -v dir '%s/objects/%04d' "$work" "$i"
  mkdir -p "$dir"
  printf 'v 0 0 0\nv %d.%02d 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' \
         $((1 + i / 100)) $((i % 100)) > "$dir/textured.obj"
done
cat > "$work/objects.toml" <<TOML
name = "objects"
root = "objects"
points = [4]
mu = [0.5]
cone-edges = [4]
quality = "q1"              # the runs are not what is tested: the cheapest that still runs

[[solver]]
id = "exhaustive"

[[model]]
path = "*/textured.obj"
TOML

parallel --halt now,fail=1 -j2 "$holdfast" sweep "$work/objects.toml" --shard {}/4 --output "$work/part{}" --quiet \
  ::: 1 2 3 4 > "$work/parallel.out" 2>&1 || { tail -5 "$work/parallel.out"; fail "a shard of the sweep"; }
"$holdfast" sweep merge "$work"/part{1,2,3,4} --output "$work/merged" > "$work/merge.out" 2>&1 \
  || { cat "$work/merge.out"; fail "the merge"; }
"$holdfast" report "$work/merged" -o "$work/report" --no-figures > "$work/report.out" 2>&1 \
  || { cat "$work/report.out"; fail "the report"; }

# A column of a CSV file by its header's name (no field of these files holds a comma or a quote
# before the model column).
column() { awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i; next } { print $c }' "$1"; }
rows=$(($(wc -l < "$work/merged/runs.csv") - 1))
[ "$rows" -eq "$objects" ] || fail "runs.csv has $rows rows, expected $objects"
models=$(column "$work/merged/runs.csv" model | sort -u | wc -l)
[ "$models" -eq "$objects" ] || fail "runs.csv names $models models, expected $objects"
ids=$(column "$work/merged/runs.csv" run_id | sort -u | wc -l)
[ "$ids" -eq "$objects" ] || fail "$ids distinct run ids, expected $objects"
[ "$(column "$work/merged/runs.csv" model | grep -cx '0042/textured.obj')" -eq 1 ] || fail "no model 0042/textured.obj (the path below the root)"
cases=$(($(wc -l < "$work/report/cases.csv") - 1))
[ "$cases" -eq "$objects" ] || fail "cases.csv has $cases rows, expected $objects"
figures=$(ls "$work/report/figures" | grep -c '^q1-m-.*\.gp$')
[ "$figures" -eq "$objects" ] || fail "$figures Q1 figures, expected $objects"
echo "OK: $objects objects, $rows rows, $cases cases, $figures Q1 figures"
