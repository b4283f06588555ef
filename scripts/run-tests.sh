#!/usr/bin/env bash
# Command 2 of the README: install what is missing, build, run the default test suite with ctest.
# Slow cases carry the ctest label "slow"; run them with PNEUMA_TEST_ALL=1. Then the libFuzzer
# targets (scripts/fuzz.sh, a clang build of their own) run PNEUMA_FUZZ_SECONDS each (default
# 30; 0 skips them).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNEUMA_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
label_args=(-LE slow)
[ "${PNEUMA_TEST_ALL:-0}" = 1 ] && label_args=()
cd "$build"
ctest --output-on-failure -j "${PNEUMA_JOBS:-2}" "${label_args[@]}" "$@"
fuzz_seconds="${PNEUMA_FUZZ_SECONDS:-30}"
if [ "$fuzz_seconds" != 0 ]; then
  PNEUMA_FUZZ_SECONDS="$fuzz_seconds" "$root/scripts/fuzz.sh"
fi
