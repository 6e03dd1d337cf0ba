#!/usr/bin/env bash
# Runs one program of a cross build under qemu-user: emulator.sh <qemu-arch> <sysroot> <program> [args...]
# <qemu-arch> is aarch64 or arm; <sysroot> is the root the program's loader and libraries come
# from (QEMU_LD_PREFIX). This is CMAKE_CROSSCOMPILING_EMULATOR of toolchains/*.cmake, and what
# the tests prefix to the `slamperf` executable, so child processes are emulated the same way.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 <aarch64|arm> <sysroot> <program> [args...]" >&2
  exit 2
fi
arch=$1 sysroot=$2; shift 2
qemu=""
for candidate in "qemu-$arch-static" "qemu-$arch"; do
  if command -v "$candidate" >/dev/null; then qemu=$(command -v "$candidate"); break; fi
done
if [ -z "$qemu" ]; then
  echo "$0: qemu-$arch-static not found (run scripts/install-cross-deps.sh)" >&2
  exit 127
fi
if [ ! -d "$sysroot" ]; then
  echo "$0: sysroot $sysroot does not exist (run qemu/make-sysroot.sh)" >&2
  exit 127
fi
export QEMU_LD_PREFIX=$sysroot
# A shell script (a bundle's launcher, say) runs on the host shell; everything ARM inside it is
# started through binfmt_misc where registered.
if head -c 2 "$1" 2>/dev/null | grep -q '#!'; then exec "$@"; fi
exec "$qemu" "$@"
