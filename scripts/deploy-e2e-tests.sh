#!/usr/bin/env bash
# The `<preset>-deploy` part of the cross stage (scripts/run-cross-tests.sh): deploys a cross
# build to a throwaway sshd on 127.0.0.1 that plays the board and runs benchmarks there under
# qemu-user (binfmt_misc when this machine has it registered, else the bundle launcher's
# SLAMPERF_BOARD_EMULATOR), then runs the aarch64 bundle on a Debian 11 root (glibc 2.31, older
# than the build's 2.36). The test is tests/deploy/test_deploy_e2e.cpp of the host build.
# Usage: scripts/deploy-e2e-tests.sh <cross build dir>      (needs build/host built)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: $0 <cross build dir, e.g. build/aarch64>}
JOBS=${JOBS:-$(nproc)}
[ -x build/host/bin/test_deploy_e2e ] || { echo "deploy-e2e: build/host is not built (run the host stage first)" >&2; exit 2; }

cmake --build "$build" -j "$JOBS" --target bundle-contents
case $(file -b "$build/bin/slamperf") in
  *aarch64*) arch=arm64 board=jetson-nano qemu=qemu-aarch64-static binfmt=qemu-aarch64 ;;
  *ARM*) arch=armhf board=odroid-xu4 qemu=qemu-arm-static binfmt=qemu-arm ;;
  *) echo "deploy-e2e: $build/bin/slamperf is not an ARM build" >&2; exit 2 ;;
esac
export SLAMPERF_DEPLOY_BUILD_DIR=$PWD/$build SLAMPERF_DEPLOY_BOARD=$board
if ! grep -qs enabled "/proc/sys/fs/binfmt_misc/$binfmt"; then
  echo "deploy-e2e: binfmt_misc has no $binfmt; the board runs the bundle through SLAMPERF_BOARD_EMULATOR=$qemu"
  export SLAMPERF_DEPLOY_BOARD_EMULATOR=$qemu
fi
if [ "$arch" = arm64 ]; then
  # A bare Debian 11 board root (libc6 2.31, a shell, coreutils); kept between runs.
  SLAMPERF_OLD_GLIBC_ROOT=$(qemu/make-sysroot.sh arm64 --suite bullseye --packages libc6,libstdc++6,libgcc-s1,dash,coreutils)
  export SLAMPERF_OLD_GLIBC_ROOT
fi
ctest --test-dir build/host -L deploy-e2e --output-on-failure -j "$JOBS"
