#!/usr/bin/env bash
# Sets up (scripts/setup.sh), then runs every test through ctest: the GoogleTest suites and a
# short smoke run of every benchmark program.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build --output-on-failure -j"${SFNN_JOBS:-$(nproc)}" "$@"
