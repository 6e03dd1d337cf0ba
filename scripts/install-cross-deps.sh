#!/usr/bin/env bash
# Installs what the aarch64 and armhf cross builds and their emulated tests need, from Debian 12:
# the cross compilers, qemu-user-static + binfmt-support, mmdebstrap (which unpacks the target's
# -dev packages into a sysroot of their own: qemu/make-sysroot.sh), rsync/ssh (deploy).
# Idempotent; run as root. Called by scripts/install-deps.sh.
# Usage: scripts/install-cross-deps.sh [--with-sysroots]
#
# Why not `dpkg --add-architecture arm64` + the :arm64 -dev packages in the host root: apt then
# removes the host's libopencv-dev (libgdal32, libgdcm-dev and libopenexr-dev are not Multi-Arch
# co-installable), and arm64 and armhf exclude each other for the same reason. The same holds
# for pocl-opencl-icd for the target ("held broken packages"): it goes into the sysroots too,
# and the emulated OpenCL tests run on it (qemu/emulator.sh).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
here=$(cd "$(dirname "$0")" && pwd)

HOST_TOOLS=(
  g++-aarch64-linux-gnu gcc-aarch64-linux-gnu g++-arm-linux-gnueabihf gcc-arm-linux-gnueabihf
  qemu-user-static binfmt-support mmdebstrap
  rsync openssh-server openssh-client file patchelf
)
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
missing=()
for p in "${HOST_TOOLS[@]}"; do installed "$p" || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Register the ARM interpreters with binfmt_misc where this machine allows it, so ARM binaries
# (and scripts of a deployed bundle) start directly. Not fatal: tests go through the emulator.
"$here/../qemu/setup-binfmt.sh" || echo "install-cross-deps: binfmt_misc not available; tests use qemu/emulator.sh"
if [ "${1:-}" = "--with-sysroots" ]; then
  "$here/../qemu/make-sysroot.sh" arm64 >/dev/null
  "$here/../qemu/make-sysroot.sh" armhf >/dev/null
fi
echo "slamperf cross dependencies installed"
