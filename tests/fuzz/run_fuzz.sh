#!/bin/sh
# Runs one libFuzzer target for a fixed time (ctest label fuzz, PNEUMA_FUZZ=ON builds).
# usage: run_fuzz.sh <fuzzer> <seeds> <regressions> <dictionary> <work folder> <seconds> [extra seed files]
# The corpus grows in <work folder>/corpus (kept between runs); a crashing input lands in
# <work folder>/artifacts: copy it into tests/fuzz/regressions/<target>/ when it is fixed.
set -eu
fuzzer=$1 seeds=$2 regressions=$3 dict=$4 work=$5 seconds=$6
shift 6
mkdir -p "$work/corpus" "$work/artifacts"
cp "$seeds"/* "$work/corpus"/
for extra in "$@"; do cp "$extra" "$work/corpus"/; done
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -seed=1 \
  -dict="$dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 "$work/corpus" "$regressions"
