#!/usr/bin/env bash
# Builds Pneuma and runs the benchmarks; results (JSON) go to build/bench-results/.
# usage: scripts/bench.sh [NAME...]   names: driver_noop labels (default: all)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNEUMA_BUILD_DIR:-$root/build}"
bin="$build/bin"
"$root/scripts/build.sh" >/dev/null
results="$build/bench-results"
data="$build/bench-data"
mkdir -p "$results" "$data"
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(driver_noop labels)
for n in "${names[@]}"; do
  case "$n" in
    driver_noop)
      "$bin/bench_driver_noop" --json "$results/driver_noop.json" ;;
    labels)
      # the sample phantom (3 mm in, 1.5 mm out) and a 1 mm phantom (1 mm in and out)
      "$bin/bench_run_timed" --name labels_sample --repeats 3 --goal 30 --json "$results/labels_sample.json" -- \
        "$bin/pneuma-labels" --segmentation "$root/sample_data/phantom/segmentation.nii.gz" \
        --ct "$root/sample_data/phantom/ct.nii.gz" --tissue "$data/tissue.nii.gz" --labels "$data/labels.json" -q
      if [ ! -f "$data/phantom_1mm/segmentation.nii.gz" ]; then
        "$bin/pneuma-phantom" --segmentation "$data/phantom_1mm/segmentation.nii.gz" --ct "$data/phantom_1mm/ct.nii.gz" \
          --set spacing=1 --set phases=0 -q
      fi
      "$bin/bench_run_timed" --name labels_1mm --repeats 1 --goal 180 --json "$results/labels_1mm.json" -- \
        "$bin/pneuma-labels" --segmentation "$data/phantom_1mm/segmentation.nii.gz" \
        --ct "$data/phantom_1mm/ct.nii.gz" --tissue "$data/tissue_1mm.nii.gz" --labels "$data/labels_1mm.json" \
        --set spacing=1 -q ;;
    *) echo "unknown benchmark $n" >&2; exit 2 ;;
  esac
done
echo "results: $results/"
