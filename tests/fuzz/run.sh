#!/usr/bin/env bash
# Runs holdfast's libFuzzer targets, one after the other, each for SECONDS.
#
#   tests/fuzz/run.sh SECONDS [TARGET...]     (targets: polygon off obj ply_text ply_binary
#                                              stl_text stl_binary om contacts candidates cli;
#                                              default: all of them)
#
# Configures and builds them first, in build-fuzz/ (or $HOLDFAST_FUZZ_BUILD) with clang++ and
# -DHOLDFAST_BUILD_FUZZERS=ON. Each target starts from its seed corpus: its folder of
# tests/fuzz/corpus/, the datasets of its format and the bad-input files of its format
# (tests/bad-input/files/; for cli, the command lines of tests/bad-input/cases.txt). New inputs go to build-fuzz/fuzz/corpus/TARGET (kept between runs),
# findings to build-fuzz/fuzz/findings/, the log to build-fuzz/fuzz/logs/TARGET.log. The fuzzers
# and the build run under nice -n 19 (the machine is shared).
#
# Exit status: 0 when every target ran its time without a finding; 1 otherwise. One summary line
# per target gives the executions and the coverage (libFuzzer's edge count "cov" and feature
# count "ft").
set -euo pipefail

if [[ $# -lt 1 || ! $1 =~ ^[0-9]+$ ]]; then
  sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
seconds=$1
shift
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${HOLDFAST_FUZZ_BUILD:-$root/build-fuzz}
all_targets=(polygon off obj ply_text ply_binary stl_text stl_binary om contacts candidates sweep_config cli)
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=("${all_targets[@]}")

# The file extensions whose datasets and bad-input files seed each target.
declare -A extensions=([polygon]="xy csv" [off]="off" [obj]="obj" [ply_text]="ply" [ply_binary]="ply"
                       [stl_text]="stl" [stl_binary]="stl" [om]="om" [contacts]="csv" [candidates]="txt" [sweep_config]="toml" [cli]="")
declare -A dictionaries=([off]=off.dict [obj]=obj.dict [ply_text]=ply.dict [ply_binary]=ply.dict
                         [stl_text]=stl.dict [stl_binary]=stl.dict [cli]=cli.dict)
# A reader takes milliseconds: 10 s on one input is a hang. A command line runs a search of up to
# a second (fuzz_cli.cpp bounds it) on an instrumented build.
declare -A timeouts=([cli]=30)

for target in "${targets[@]}"; do
  [[ -v "extensions[$target]" ]] || { echo "unknown target '$target' (expected: ${all_targets[*]})" >&2; exit 2; }
done

if [[ ! -f $build/CMakeCache.txt ]]; then
  nice -n 19 cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DHOLDFAST_BUILD_FUZZERS=ON -DHOLDFAST_BUILD_TESTS=OFF -DHOLDFAST_BUILD_BENCHMARKS=OFF \
    -DHOLDFAST_BUILD_DATASETS=OFF >/dev/null
fi
nice -n 19 cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}"

work=$build/fuzz
mkdir -p "$work/findings" "$work/logs"
failed=0
summary=()
for target in "${targets[@]}"; do
  corpus=$work/corpus/$target
  seeds=$work/seeds/$target
  rm -rf "$seeds"
  mkdir -p "$corpus" "$seeds"
  for extension in ${extensions[$target]}; do
    for file in "$root"/datasets/*."$extension" "$root"/tests/bad-input/files/*."$extension"; do
      [[ -f $file ]] && cp "$file" "$seeds/"
    done
  done
  if [[ $target == cli ]]; then
    # The bad-input command lines, one argument per line, with the names fuzz_cli.cpp gives files
    # in its scratch folder (cases on other datasets, or on a folder, are left out).
    case_number=0
    while IFS= read -r line; do
      [[ $line == '$ '* ]] || continue
      case_number=$((case_number + 1))
      seed=""
      read -ra words <<< "${line#'$ '}"
      for arg in "${words[@]}"; do
        case $arg in
          {files}/*) arg=${arg#'{files}/'} ;;
          {datasets}/square.xy | {datasets}/triangle.xy | {datasets}/lshape.xy | {datasets}/cube.off | \
          {datasets}/tetrahedron.off | {datasets}/octahedron.off | {datasets}/pawn-312.off | {datasets}/pawn-1248.off)
            arg=${arg#'{datasets}/'} ;;
          {out}/*) arg=out-${arg#'{out}/'} ;;
          *'{'*) seed=skip; break ;;
        esac
        seed+="$arg"$'\n'
      done
      [[ $seed == skip ]] || printf '%s' "$seed" > "$seeds/bad-input-$case_number"
    done < "$root/tests/bad-input/cases.txt"
  fi
  options=(-max_total_time="$seconds" -timeout="${timeouts[$target]:-10}" -rss_limit_mb=2560
           -print_final_stats=1 -artifact_prefix="$work/findings/$target-")
  [[ -v "dictionaries[$target]" ]] && options+=(-dict="$root/tests/fuzz/${dictionaries[$target]}")
  log=$work/logs/$target.log
  echo "== $target: $seconds s (log: $log)"
  status=0
  nice -n 19 "$build/tests/fuzz/fuzz_$target" "${options[@]}" "$corpus" "$root/tests/fuzz/corpus/$target" "$seeds" \
    >"$log" 2>&1 || status=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  coverage=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1 || true)
  line="$target: ${executions:-?} executions, ${coverage:-no coverage line}, corpus $(ls "$corpus" | wc -l) inputs"
  if [[ $status -ne 0 ]]; then
    failed=1
    line="$line: FAILED (status $status; see $log and $work/findings/)"
    grep -m 5 -E '^==[0-9]+==ERROR|^SUMMARY|deadly signal|Timeout|out-of-memory|leak' "$log" || true
  fi
  echo "$line"
  summary+=("$line")
done
echo "== summary"
printf '%s\n' "${summary[@]}"
exit $failed
