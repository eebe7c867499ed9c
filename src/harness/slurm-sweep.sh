#!/usr/bin/env bash
# A sweep (a config, such as a dataset's: a root and one glob) as a Slurm job array, then its merge
# and report as one job that waits for every task:
#
#   src/harness/slurm-sweep.sh submit OUT TASKS CONFIG [SWEEP_FLAG...]
#       submits the array (task i runs shard i of TASKS into OUT/part-i) and the finishing job
#       (OUT/merged, then OUT/report), and prints both job ids.
#   src/harness/slurm-sweep.sh task OUT TASKS CONFIG [SWEEP_FLAG...]
#       what each array task runs: its shard from SLURM_ARRAY_TASK_ID. With --resume, so that a
#       requeued or resubmitted task continues its folder rather than starting over.
#   src/harness/slurm-sweep.sh finish OUT TASKS
#       the merge of OUT/part-1 .. OUT/part-TASKS into OUT/merged, and its report in OUT/report.
#
# HOLDFAST names the program (default: holdfast on PATH). SLURM_SWEEP_SBATCH: more sbatch options
# for both jobs ("--cpus-per-task=2 --partition=x --time=1:00:00"); each task runs with
# SLURM_CPUS_PER_TASK jobs (1 without --cpus-per-task). HOLDFAST_REPORT_FLAGS: flags of the
# report (--no-figures skips gnuplot).
# Bad usage: exit 2 and one line naming the problem.
set -uo pipefail

usage() { echo "slurm-sweep.sh: $*" >&2; exit 2; }
holdfast=${HOLDFAST:-holdfast}

[ $# -ge 3 ] || usage "usage: slurm-sweep.sh submit|task OUT TASKS CONFIG [SWEEP_FLAG...], or finish OUT TASKS"
mode=$1 out=$2 tasks=$3
shift 3
[[ "$tasks" =~ ^[1-9][0-9]*$ ]] || usage "TASKS $tasks: not a whole number of at least 1"
command -v "$holdfast" > /dev/null 2>&1 || usage "HOLDFAST $holdfast: no such program"

case "$mode" in
  submit)
    [ $# -ge 1 ] || usage "submit: no CONFIG given"
    [ -f "$1" ] || usage "CONFIG $1: no such file"
    command -v sbatch > /dev/null 2>&1 || usage "sbatch is not on PATH (not a Slurm submit host)"
    mkdir -p "$out/logs" || usage "OUT $out: cannot create the folder"
    # Absolute paths: the jobs may start in another folder.
    out=$(cd "$out" && pwd)
    config=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
    shift
    self=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/$(basename "${BASH_SOURCE[0]}")
    program=$(command -v "$holdfast")
    [[ "$program" = /* ]] || program=$(pwd)/$program
    read -r -a extra <<< "${SLURM_SWEEP_SBATCH:-}"
    printf -v task_command '%q ' env HOLDFAST="$program" HOLDFAST_REPORT_FLAGS="${HOLDFAST_REPORT_FLAGS:-}" \
      bash "$self" task "$out" "$tasks" "$config" "$@"
    array=$(sbatch --parsable "${extra[@]}" --array=1-"$tasks" --job-name=holdfast-sweep \
                   --output="$out/logs/task-%a.out" --wrap="$task_command") || { echo "slurm-sweep.sh: sbatch refused the array" >&2; exit 1; }
    array=${array%%;*}  # --parsable prints "id" or "id;cluster"
    printf -v finish_command '%q ' env HOLDFAST="$program" HOLDFAST_REPORT_FLAGS="${HOLDFAST_REPORT_FLAGS:-}" \
      bash "$self" finish "$out" "$tasks"
    finish=$(sbatch --parsable "${extra[@]}" --dependency=afterok:"$array" --job-name=holdfast-report \
                    --output="$out/logs/finish.out" --wrap="$finish_command") || { echo "slurm-sweep.sh: sbatch refused the finishing job" >&2; exit 1; }
    echo "array job ${array} (${tasks} tasks, logs in $out/logs), merge and report job ${finish%%;*} after it"
    ;;
  task)
    [ $# -ge 1 ] || usage "task: no CONFIG given"
    [ -n "${SLURM_ARRAY_TASK_ID:-}" ] || usage "task: SLURM_ARRAY_TASK_ID is not set (run it as a task of a job array)"
    # The shard from the task's place in the array, whatever its first id (--array=0-N or 1-N).
    index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
    if [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] && [ "$SLURM_ARRAY_TASK_COUNT" -ne "$tasks" ]; then
      usage "task: the array has $SLURM_ARRAY_TASK_COUNT tasks, not TASKS $tasks"
    fi
    [ "$index" -ge 1 ] && [ "$index" -le "$tasks" ] || usage "task: SLURM_ARRAY_TASK_ID $SLURM_ARRAY_TASK_ID is not a task of 1-$tasks"
    exec "$holdfast" sweep "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet --resume --shard "$index/$tasks" --output "$out/part-$index"
    ;;
  finish)
    parts=()
    for ((i = 1; i <= tasks; ++i)); do parts+=("$out/part-$i"); done
    "$holdfast" sweep merge "${parts[@]}" --output "$out/merged" || exit $?
    read -r -a report_flags <<< "${HOLDFAST_REPORT_FLAGS:-}"
    exec "$holdfast" report "$out/merged" -o "$out/report" "${report_flags[@]}"
    ;;
  *) usage "$mode: not a mode (submit, task or finish)" ;;
esac
