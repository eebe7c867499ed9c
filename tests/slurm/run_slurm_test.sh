#!/usr/bin/env bash
# A sweep in 3 shards as a real 3-task Slurm job array, merged and compared with the unsharded
# sweep. Starts munged, slurmctld and slurmd (as root, configuration from slurm.conf.in, every
# file under WORK) and stops them at the end. Exit 77 (ctest: skipped) where that cannot start:
# not root, Slurm or munge not installed (Debian: slurmd slurmctld slurm-client munge), or a
# cluster that does not come up within 30 seconds or runs no job within 60. Every step is
# bounded (about 390 s in all, under ctest's 450).
#   run_slurm_test.sh HOLDFAST SOURCE_DIR WORK_DIR
set -uo pipefail
holdfast=$1 source=$2 work=$3
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; for log in "$work"/*.log "$work"/munge/*.log; do [ -f "$log" ] && { echo "--- $log"; tail -20 "$log"; }; done; exit 1; }

[ "$(id -u)" -eq 0 ] || skip "the Slurm test starts daemons as root"
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool is not installed (apt-get install slurmd slurmctld slurm-client munge)"
done

rm -rf "$work" && mkdir -p "$work"/{state,spool,munge} || fail "cannot create $work"
work=$(cd "$work" && pwd)
chmod 700 "$work/munge"
host=$(hostname -s)
# Ports of their own, from the process id, so that concurrent test trees do not collide.
ctld_port=$((20000 + ($$ % 10000) * 2)) slurmd_port=$((20001 + ($$ % 10000) * 2))
sed -e "s|@HOST@|$host|g" -e "s|@WORK@|$work|g" -e "s|@CTLD_PORT@|$ctld_port|" -e "s|@SLURMD_PORT@|$slurmd_port|" \
    -e "s|@CPUS@|$(nproc)|" "$source/tests/slurm/slurm.conf.in" > "$work/slurm.conf"
export SLURM_CONF=$work/slurm.conf

stop() {
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null
  done
  sleep 1
}
trap stop EXIT
trap 'exit 1' TERM INT  # so that the EXIT trap stops the daemons when ctest gives up

dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none && chmod 400 "$work/munge/munge.key"
timeout 20 munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
       --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" \
  || skip "munged does not start"
timeout 20 slurmctld -f "$work/slurm.conf" || skip "slurmctld does not start"
timeout 20 slurmd -f "$work/slurm.conf" || skip "slurmd does not start"
# Every Slurm client call is bounded (a controller that does not answer makes sinfo and sbatch
# retry for minutes: a CI machine ran past ctest's 300 s), and so is the whole wait.
up="" started=$SECONDS
while [ $((SECONDS - started)) -lt 30 ]; do
  state=$(timeout 5 sinfo -h -N -o "%T" 2>/dev/null | head -1)
  case "$state" in idle*|mix*|alloc*) up=yes; break ;; esac
  sleep 0.5
done
[ -n "$up" ] || skip "the one-node cluster did not come up in 30 s (node state '${state:-none}')"
# A node that reports idle may still not start jobs (seen on a CI machine: the array waited until
# ctest's timeout). A trivial job first, bounded: a cluster that runs none is skipped, with its logs.
if ! timeout 60 sbatch --wait --job-name=holdfast-probe --output="$work/probe.out" --wrap=true > "$work/probe-sbatch.out" 2>&1; then
  cat "$work/probe-sbatch.out"; timeout 5 squeue 2>&1 | head -5
  for log in "$work"/*.log; do [ -f "$log" ] && { echo "--- $log"; tail -20 "$log"; }; done
  skip "the one-node cluster did not run a trivial job within 60 s"
fi

sweep=(sweep --model "$source/datasets/square.xy" --model "$source/datasets/lshape.xy" --model "$source/datasets/octahedron.off"
       --solver swap --solver rnd=swap:sampling=random --solver exhaustive --points 3-4 --mu 0.1,0.3 --seeds 2 --jobs 1 --quiet)
timeout 60 "$holdfast" "${sweep[@]}" --output "$work/all" > "$work/all.out" || fail "the unsharded sweep"

# The job array of the README: task i runs shard i of 3.
printf -v command '%q ' "$holdfast" "${sweep[@]}"
timeout 120 sbatch --wait --array=1-3 --job-name=holdfast-sweep --output="$work/task-%a.out" \
       --wrap="$command --shard \${SLURM_ARRAY_TASK_ID}/3 --output $work/part\${SLURM_ARRAY_TASK_ID}" \
       > "$work/sbatch.out" 2>&1 || { cat "$work/sbatch.out" "$work"/task-*.out; timeout 5 squeue 2>&1 | head -5; fail "the job array (not done within 120 s, or a task failed)"; }
timeout 60 "$holdfast" sweep merge "$work/part1" "$work/part2" "$work/part3" --output "$work/merged" || fail "the merge"

# The same rows and traces, apart from timings.
. "$source/tests/slurm/same_logs.sh" && declare -F same_logs_apart_from_timings > /dev/null || fail "tests/slurm/same_logs.sh did not load"
same_logs_apart_from_timings "$work/all" "$work/merged" "the unsharded sweep's"
rows=$(wc -l < "$work/merged/runs.jsonl")
[ "$rows" -gt 0 ] || fail "no rows"
for i in 1 2 3; do [ -s "$work/part$i/runs.jsonl" ] || fail "task $i wrote no rows"; done
echo "slurm job array: 3 tasks, $rows rows merged, the same as the unsharded sweep apart from timings"
