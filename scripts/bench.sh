#!/usr/bin/env bash
# Builds Pneuma and runs every benchmark; results (JSON) go to build/bench-results/.
# usage: scripts/bench.sh [NAME...]   (names: driver_noop; default all)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNEUMA_BUILD_DIR:-$root/build}"
"$root/scripts/build.sh" >/dev/null
mkdir -p "$build/bench-results"
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(driver_noop)
for n in "${names[@]}"; do
  "$build/bin/bench_$n" --json "$build/bench-results/$n.json"
done
echo "results: $build/bench-results/"
