#!/usr/bin/env bash
# Installs the Debian 12 packages scole-sim needs, skipping those already present.
# Usage (as root): scripts/install-deps.sh [--fuzz]   (see docs/building.md)
#   --fuzz: also clang-14 and its libFuzzer/sanitizer runtimes, llvm-14 (llvm-symbolizer) and
#           libomp-14-dev (SUNDIALS' CMake config asks for OpenMP): scripts/fuzz.sh, .ci/run.
set -euo pipefail
fuzz=0
for arg in "$@"; do
  case "$arg" in
    --fuzz) fuzz=1 ;;
    *) echo "install-deps: unknown argument '$arg' (allowed: --fuzz)" >&2; exit 2 ;;
  esac
done
pkgs=(cmake g++ make pkgconf
  libeigen3-dev libsundials-dev liburdfdom-dev libassimp-dev
  libosmesa6-dev libgl-dev libyaml-cpp-dev libgtest-dev libgmock-dev libpng-dev
  libfreetype-dev fonts-dejavu-core libstb-dev
  libopenmpi-dev openmpi-bin libbenchmark-dev libhdf5-dev
  libplplot-dev plplot-driver-cairo libspectra-dev libssl-dev python3)
[ "$fuzz" = 0 ] || pkgs+=(clang-14 libclang-rt-14-dev llvm-14 libomp-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
