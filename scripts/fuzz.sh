#!/usr/bin/env bash
# Coverage-guided fuzzing of the parsers with libFuzzer (clang, AddressSanitizer and
# UndefinedBehaviorSanitizer): builds the `libfuzzer` preset's fuzz targets into build-fuzz/
# and runs each for SECONDS (default 600) from a scratch copy of its seed corpus.
#   scripts/fuzz.sh [SECONDS] [TARGET ...]     targets: maneuver_jsonl cli_values robot_yaml
#                                              recorded_path map_yaml pgm scenarios (default all)
#   FUZZ_PARALLEL=2 scripts/fuzz.sh 600        two targets at a time
# Logs: build-fuzz/fuzz-logs/TARGET.log (libFuzzer's final stats at the end); a crashing input
# is kept as build-fuzz/fuzz-artifacts/TARGET-crash-*. Exit 1 when any target crashed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(maneuver_jsonl cli_values robot_yaml recorded_path map_yaml pgm scenarios)
parallel=${FUZZ_PARALLEL:-1}

scripts/setup.sh clang libclang-rt-14-dev
cmake --preset libfuzzer >/dev/null
cmake --build build-fuzz -j2 --target "${targets[@]/#/fuzz_}"

mkdir -p build-fuzz/fuzz-logs build-fuzz/fuzz-artifacts build-fuzz/fuzz-corpus
run_one() {
  local t=$1 corpus=build-fuzz/fuzz-corpus/$1 dict=()
  rm -rf "$corpus" && mkdir -p "$corpus" && cp tests/fuzz/corpus/"$t"/* "$corpus"/
  [ -f tests/fuzz/"$t".dict ] && dict=(-dict=tests/fuzz/"$t".dict)
  if build-fuzz/tests/fuzz/fuzz_"$t" "${dict[@]}" -max_total_time="$seconds" -print_final_stats=1 \
       -rss_limit_mb=4096 -timeout=20 -artifact_prefix=build-fuzz/fuzz-artifacts/"$t"- \
       "$corpus" >build-fuzz/fuzz-logs/"$t".log 2>&1; then
    echo "fuzz $t: no crash in ${seconds} s, $(grep -o 'stat::number_of_executed_units: [0-9]*' \
      build-fuzz/fuzz-logs/"$t".log | awk '{print $2}') inputs, corpus $(ls "$corpus" | wc -l) files"
  else
    echo "fuzz $t: CRASH (build-fuzz/fuzz-logs/$t.log, build-fuzz/fuzz-artifacts/$t-*)"
    return 1
  fi
}
status=0
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then wait -n || status=1; running=$((running - 1)); fi
done
while [ "$running" -gt 0 ]; do wait -n || status=1; running=$((running - 1)); done
exit $status
