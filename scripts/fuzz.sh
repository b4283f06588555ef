#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer and UBSan on) into ./build-fuzz
# (override with PNEUMA_FUZZ_BUILD_DIR) and runs each for PNEUMA_FUZZ_SECONDS (default 60)
# as the ctest label "fuzz". A crash stops with the input under build-fuzz/fuzz/<target>/artifacts.
# Only what the four targets need is built (no CGAL, VTK, ITK or mechanics: Debian's ITK
# headers refuse clang).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNEUMA_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds="${PNEUMA_FUZZ_SECONDS:-60}"
"$root/scripts/install-deps.sh"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DPNEUMA_FUZZ=ON -DPNEUMA_BUILD_BENCH=OFF -DPNEUMA_FUZZ_SECONDS="$seconds" "${launcher[@]}" > "$build/configure.log" \
  || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "${PNEUMA_JOBS:-2}" --target pneuma_fuzzers
cd "$build"
ctest --output-on-failure -L fuzz "$@"
