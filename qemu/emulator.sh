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
# The sysroot's PoCL, when it has one (qemu/make-sysroot.sh). qemu-user applies QEMU_LD_PREFIX to
# open() but not to faccessat(), with which PoCL looks for its kernel library next to its own
# file: so the ICD loader is given libpocl by its host path, and PoCL then finds the library
# there. (A file, not a vendors folder: a 32-bit guest's readdir fails on a 64-bit host's
# directory offsets.) Kernels compile once into the cache in the sysroot and are linked by the host's
# cross linker (.slamperf-host-tools). OCL_ICD_VENDORS set by the caller wins.
# (A glob, not ls: this runs at every emulated process start.)
libpocl=""
for candidate in "$sysroot"/usr/lib/*-linux-gnu*/libpocl.so.2; do
  if [ -e "$candidate" ]; then libpocl=$candidate; break; fi
done
if [ -n "$libpocl" ] && [ -z "${OCL_ICD_VENDORS:-}" ]; then
  export OCL_ICD_VENDORS=$libpocl
  export PATH="$sysroot/.slamperf-host-tools:$PATH"
  export POCL_CACHE_DIR=${POCL_CACHE_DIR:-$sysroot/var/cache/pocl-kcache}
fi
# A shell script (a bundle's launcher, say) runs on the host shell; everything ARM inside it is
# started through binfmt_misc where registered.
if head -c 2 "$1" 2>/dev/null | grep -q '#!'; then exec "$@"; fi
exec "$qemu" "$@"
