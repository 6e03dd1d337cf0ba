#!/usr/bin/env bash
# Installs every build, test and report dependency of slamperf from Debian 12 packages.
# Idempotent; run as root (or through sudo). Usage: scripts/install-deps.sh [--host-only]
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"

HOST_PKGS=(
  build-essential cmake ninja-build ccache pkg-config git
  libboost-program-options-dev libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libopencv-dev libopencv-contrib-dev libyaml-cpp-dev
  liblz4-dev libzstd-dev libpng-dev libjpeg62-turbo-dev nlohmann-json3-dev libnanoflann-dev libssl-dev
  libhwloc-dev hwloc-nox libpapi-dev papi-tools libgpiod-dev gpiod
  ocl-icd-opencl-dev opencl-c-headers opencl-clhpp-headers pocl-opencl-icd clinfo
  clang libclang-rt-14-dev
  python3 python3-matplotlib python3-numpy python3-jinja2
  chromium
  openssh-server openssh-client rsync patchelf
  libpagmo-dev python3-optuna parallel slurm-wlm munge
)

missing=()
for p in "${HOST_PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ "${1:-}" != "--host-only" ] && [ -x "$(dirname "$0")/install-cross-deps.sh" ]; then
  "$(dirname "$0")/install-cross-deps.sh"
fi
echo "slamperf dependencies installed"
