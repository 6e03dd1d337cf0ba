#!/usr/bin/env bash
# Registers qemu-user-static as the binfmt_misc interpreter of aarch64 and arm ELF binaries, so
# they start directly (QEMU_LD_PREFIX then selects the sysroot). Mounts binfmt_misc if needed.
# Exit status 0 when both interpreters are registered, 1 when this machine does not allow it.
set -uo pipefail
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
BINFMT=/proc/sys/fs/binfmt_misc

if [ ! -e "$BINFMT/register" ]; then
  $SUDO mount -t binfmt_misc binfmt_misc "$BINFMT" 2>/dev/null || { echo "setup-binfmt: cannot mount $BINFMT" >&2; exit 1; }
fi
ok=0
for name in qemu-aarch64 qemu-arm; do
  if [ -e "$BINFMT/$name" ] && grep -q enabled "$BINFMT/$name"; then ok=$((ok + 1)); continue; fi
  if command -v update-binfmts >/dev/null && [ -e "/usr/share/binfmts/$name" ]; then
    $SUDO update-binfmts --import "$name" >/dev/null 2>&1 || true
    $SUDO update-binfmts --enable "$name" >/dev/null 2>&1 || true
  fi
  if [ -e "$BINFMT/$name" ] && grep -q enabled "$BINFMT/$name"; then
    ok=$((ok + 1))
  else
    echo "setup-binfmt: could not register $name" >&2
  fi
done
[ $ok -eq 2 ] && echo "setup-binfmt: qemu-aarch64 and qemu-arm registered in $BINFMT"
[ $ok -eq 2 ]
