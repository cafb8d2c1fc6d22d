#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then runs every test through ctest: the GoogleTest suites and a
# short smoke run of every benchmark program.
#
#   scripts/test.sh               # Release build in build/
#   scripts/test.sh --sanitize    # ASan + UBSan build in build-sanitize/, every test but the
#                                 # benchmark smoke runs; any report fails the test
# Other arguments go to ctest (e.g. -R Mesh).
set -euo pipefail
cd "$(dirname "$0")/.."
build=build
if [ "${1:-}" = "--sanitize" ]; then
  shift
  export SFNN_SANITIZE=1
  build=build-sanitize
  export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1"
  export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi
scripts/setup.sh
started=$SECONDS
status=0
ctest --test-dir "$build" --output-on-failure -j"${SFNN_JOBS:-$(nproc)}" "$@" || status=$?
echo "test: ctest took $((SECONDS - started)) s; set-up and tests $SECONDS s in all"
exit "$status"
