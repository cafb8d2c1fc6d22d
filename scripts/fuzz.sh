#!/usr/bin/env bash
# Fuzzes the input readers with libFuzzer under ASan and UBSan (docs/RELIABILITY.md): builds the
# targets of tests/fuzz/ with clang 14 into build-fuzz/ (scripts/setup.sh with SFNN_FUZZ=1), then
# runs each for SECONDS (default 600) from its saved corpus in tests/fuzz/corpus/<target>/.
#
#   scripts/fuzz.sh                  # every target, 600 s each
#   scripts/fuzz.sh 60 mesh robot    # these targets, 60 s each
#   SFNN_FUZZ_RUNS=1000000 scripts/fuzz.sh 3600 config   # stop at 1M executions or 1 hour
#   SFNN_FUZZ_SAVE=1 scripts/fuzz.sh # then merge what added coverage into tests/fuzz/corpus/
#
# New inputs go to build-fuzz/corpus/<target>/; a finding is written to build-fuzz/findings/
# <target>/ and stops that target (the script exits non-zero). Replay one with
# build-fuzz/bin/fuzz/<target> FILE, then add it to tests/fuzz/corpus/<target>/ once fixed: ctest
# replays that folder (fuzz_replay.<target>) on every run.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(config robot mesh); fi

SFNN_FUZZ=1 scripts/setup.sh

export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

status=0
for target in "${targets[@]}"; do
  program=build-fuzz/bin/fuzz/$target
  if [ ! -x "$program" ]; then echo "fuzz: no target '$target' (config, robot, mesh)" >&2; exit 2; fi
  mkdir -p "build-fuzz/corpus/$target" "build-fuzz/findings/$target"
  log=build-fuzz/fuzz-$target.log
  echo "fuzz: $target for ${seconds} s (log in $log)"
  # -timeout: one input taking longer is a hang; -rss_limit_mb: a process growing past it is a
  # finding (README "Limits" keep every accepted input well under it).
  if ! "$program" -max_total_time="$seconds" -runs="${SFNN_FUZZ_RUNS:--1}" -timeout=60 \
      -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$target/" \
      "build-fuzz/corpus/$target" "tests/fuzz/corpus/$target" > "$log" 2>&1; then
    echo "fuzz: $target: FINDING, see $log and build-fuzz/findings/$target/" >&2
    status=1
  fi
  grep -E "^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|cov: " "$log" | tail -n 4 || true
  if [ "${SFNN_FUZZ_SAVE:-0}" = 1 ]; then
    "$program" -merge=1 "tests/fuzz/corpus/$target" "build-fuzz/corpus/$target" >> "$log" 2>&1
    echo "fuzz: $target: corpus now $(ls "tests/fuzz/corpus/$target" | wc -l) files"
  fi
done
exit $status
