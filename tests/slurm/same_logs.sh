# Sourced by the Slurm tests: same_logs_apart_from_timings EXPECTED_DIR MERGED_DIR WHAT fails (by the
# test's `fail`) unless the two run logs' runs.jsonl and traces.jsonl are the same apart from
# every "seconds"; the diffs are left in $work.
untimed() { sed -E 's/"seconds":[-0-9.e+]+/"seconds":0/g' "$1"; }
same_logs_apart_from_timings() {
  local file
  for file in runs.jsonl traces.jsonl; do
    diff <(untimed "$1/$file") <(untimed "$2/$file") > "$work/$file.diff" \
      || { head -5 "$work/$file.diff"; fail "the merged $file differs from $3"; }
  done
}
