#!/usr/bin/env bash
# Regenerates sample_data/phantom/ exactly (tests/regression checks that the committed files
# equal what this command makes). The ground-truth displacement fields are left out of the
# committed copy for size; `pneuma run phantom` writes them to out/sample/phantom/4dct/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNEUMA_BUILD_DIR:-$root/build}"
out="${1:-$root/sample_data/phantom}"
"$build/bin/pneuma-phantom" \
  --segmentation "$out/segmentation.nii.gz" \
  --ct "$out/ct.nii.gz" \
  --fourdct "$out/4dct" \
  --report "$out/phantom_report.json" \
  --set write_fields=false
