#!/usr/bin/env bash
# src/harness/slurm-sweep.sh on a generated dataset (OBJECTS folders each holding textured.obj) with
# tests/slurm/fake-sbatch in place of Slurm's sbatch: the array of 3 tasks (each its shard from
# SLURM_ARRAY_TASK_ID), then the merge and report job after it. The merged log must hold the rows
# and traces of a single-process sweep of the same config, apart from timings; each task a part
# of them. Then the script's refusals: a task outside the array, an array of another size, a
# missing config (exit 2, one line).
#   run_array_test.sh HOLDFAST SOURCE_DIR WORK_DIR [OBJECTS]
set -uo pipefail
holdfast=$1 source=$2 work=$3 objects=${4:-24}
fail() { echo "FAILED: $*"; exit 1; }
script=$source/src/harness/slurm-sweep.sh

rm -rf "$work" && mkdir -p "$work/objects" "$work/bin" || fail "cannot create $work"
work=$(cd "$work" && pwd)
# Object i: the tetrahedron (0,0,0), (a,0,0), (0,1,0), (0,0,1), a = 1 + i / 8, faces outward.
for ((i = 0; i < objects; ++i)); do
  printf -v dir '%s/objects/%03d' "$work" "$i"
  mkdir -p "$dir"
  printf 'v 0 0 0\nv %s 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' \
         "$(awk -v i="$i" 'BEGIN { printf "%.3f", 1 + i / 8 }')" > "$dir/textured.obj"
done
cat > "$work/objects.toml" <<TOML
name = "objects"
root = "objects"
points = [4]
mu = [0.3, 0.5]
cone-edges = [4]

[[solver]]
id = "exhaustive"

[[solver]]
id = "swap"

[[model]]
path = "*/textured.obj"
TOML
ln -s "$source/tests/slurm/fake-sbatch" "$work/bin/sbatch"
export PATH=$work/bin:$PATH FAKE_SLURM_STATE=$work/cluster HOLDFAST=$holdfast HOLDFAST_REPORT_FLAGS=--no-figures

(cd "$work" && "$holdfast" sweep objects.toml --jobs 1 --quiet --output "$work/single") > "$work/single.out" 2>&1 \
  || { cat "$work/single.out"; fail "the single-process sweep"; }
(cd "$work" && bash "$script" submit "$work/array" 3 objects.toml) > "$work/submit.out" 2>&1 \
  || { cat "$work/submit.out"; fail "the submission"; }
grep -q -- "--array=1-3" "$work/cluster/calls" || fail "no job array of 3 tasks was submitted: $(cat "$work/cluster/calls")"
grep -q -- "--dependency=afterok:" "$work/cluster/calls" || fail "the merge was not submitted to wait for the array"
for i in 1 2 3; do
  [ -s "$work/array/part-$i/runs.jsonl" ] || { cat "$work/array/logs/task-$i.out"; fail "task $i wrote no rows"; }
done
[ -s "$work/array/report/cases.csv" ] || { cat "$work/array/logs/finish.out"; fail "the finishing job made no report"; }

# The same rows and traces, apart from timings.
. "$source/tests/slurm/same_logs.sh" && declare -F same_logs_apart_from_timings > /dev/null || fail "tests/slurm/same_logs.sh did not load"
same_logs_apart_from_timings "$work/single" "$work/array/merged" "the single-process sweep's"
rows=$(wc -l < "$work/array/merged/runs.jsonl")
[ "$rows" -eq $((objects * 4)) ] || fail "$rows rows merged, expected $((objects * 4)) (2 mu x 2 solvers per object)"
parts=$(cat "$work"/array/part-{1,2,3}/runs.jsonl | wc -l)
[ "$parts" -eq "$rows" ] || fail "the tasks wrote $parts rows in all, the merge has $rows"
cases=$(($(wc -l < "$work/array/report/cases.csv") - 1))
[ "$cases" -eq $((objects * 2)) ] || fail "cases.csv has $cases rows, expected $((objects * 2))"

# A task resubmitted (as Slurm requeues one) continues its folder: nothing runs again.
before=$(md5sum < "$work/array/part-2/runs.jsonl")
(cd "$work" && SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=3 bash "$script" task "$work/array" 3 objects.toml) \
  > "$work/requeue.out" 2>&1 || { cat "$work/requeue.out"; fail "a task run again"; }
[ "$(md5sum < "$work/array/part-2/runs.jsonl")" = "$before" ] || fail "a task run again changed its rows"

# Bad usage: exit 2 and one line naming the problem.
refused() {  # refused WHAT EXPECTED_TEXT COMMAND...
  local what=$1 expected=$2
  shift 2
  "$@" > "$work/refused.out" 2>&1
  local status=$?
  [ "$status" -eq 2 ] || fail "$what: exit status $status, expected 2: $(cat "$work/refused.out")"
  [ "$(wc -l < "$work/refused.out")" -eq 1 ] || fail "$what: not one line: $(cat "$work/refused.out")"
  grep -q -- "$expected" "$work/refused.out" || fail "$what: '$(cat "$work/refused.out")' does not say '$expected'"
}
refused "a task outside the array" "SLURM_ARRAY_TASK_ID 4" env SLURM_ARRAY_TASK_ID=4 bash "$script" task "$work/x" 3 "$work/objects.toml"
refused "an array of another size" "the array has 4 tasks" \
        env SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=4 bash "$script" task "$work/x" 3 "$work/objects.toml"
refused "no array task" "SLURM_ARRAY_TASK_ID is not set" env -u SLURM_ARRAY_TASK_ID bash "$script" task "$work/x" 3 "$work/objects.toml"
refused "a missing config" "CONFIG $work/none.toml: no such file" bash "$script" submit "$work/x" 3 "$work/none.toml"
refused "a task count of 0" "TASKS 0" bash "$script" submit "$work/x" 0 "$work/objects.toml"
echo "OK: $objects objects, a job array of 3 tasks, $rows rows merged (the single-process sweep's apart from timings), $cases cases reported"
