#!/usr/bin/env bash
# Rewrites every absolute symlink under a root file system (a sysroot) into a relative one, so
# that /usr/lib/x/libfoo.so -> /lib/x/libfoo.so.1 resolves inside the root instead of on the
# host. Usage: qemu/relative-symlinks.sh ROOT
set -euo pipefail
root=$(cd "${1:?usage: $0 ROOT}" && pwd)
count=0
while IFS= read -r -d '' link; do
  target=$(readlink "$link")
  rel=$(realpath -sm --relative-to="$(dirname "$link")" "$root$target")
  ln -sfn "$rel" "$link"
  count=$((count + 1))
done < <(find "$root" -type l -lname '/*' -print0)
echo "relative-symlinks: $count absolute links made relative under $root"
