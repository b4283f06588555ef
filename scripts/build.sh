#!/usr/bin/env bash
# Configures (once) and builds Pneuma into ./build (override with PNEUMA_BUILD_DIR).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNEUMA_BUILD_DIR:-$root/build}"
jobs="${PNEUMA_JOBS:-2}"

launcher=()
# paths under the checkout hash relative to it, so a second clone (CI's) hits the same cache
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${PNEUMA_BUILD_TYPE:-Release}" "${launcher[@]}" "$@"
fi
cmake --build "$build" -j "$jobs"
