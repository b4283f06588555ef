#!/usr/bin/env bash
# Installs the Debian packages Pneuma needs, skipping those already present.
# Idempotent: a second call installs nothing and takes well under a second.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config ccache
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer
  clang libclang-rt-dev
  # geometry, imaging, visualisation, linear algebra (ITK links FFTW, which its -dev package
  # only recommends)
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev
  libinsighttoolkit5-dev libfftw3-dev libvtk9-dev libeigen3-dev
  libsuitesparse-dev libopenblas0-pthread
  # configuration, command line, logging, JSON, hashing
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libssl-dev zlib1g-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # offscreen rendering and plots
  xvfb xauth gnuplot-nox
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "pneuma: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "pneuma: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "pneuma: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
