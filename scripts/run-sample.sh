#!/usr/bin/env bash
# Command 1 of the README: install what is missing, build, run the main job on sample_data/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PNEUMA_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "$root"
"$build/bin/pneuma" run -f pipeline.yaml -j "${PNEUMA_JOBS:-2}" "$@"
echo
echo "pneuma: the validation report is out/sample/report.html (open it in a browser); every stage's results are in out/sample/"
