#!/usr/bin/env bash
# Creates (once) the root file system a cross build compiles against and its tests run in under
# qemu-user: Debian's packages for the target architecture, resolved by apt and unpacked with
# mmdebstrap --variant=extract into a folder of their own, so nothing of the host's dpkg
# database changes. (Installing the :arm64/:armhf -dev packages into the host root instead makes
# apt remove the host's libopencv-dev: libgdal32, libgdcm-dev and libopenexr-dev are not
# Multi-Arch co-installable.)
#
# Usage: qemu/make-sysroot.sh <arm64|armhf> [--suite SUITE] [--dir DIR] [--packages LIST] [--list]
#   default DIR: ${SLAMPERF_SYSROOT_CACHE:-$HOME/.cache/slamperf/sysroots}/debian-SUITE-ARCH
#   --packages: comma-separated, replaces the default set (e.g. "libc6" for a bare board root)
# Prints the sysroot's path on stdout. Re-running with the same arguments is a no-op.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
arch=${1:?usage: $0 <arm64|armhf> [--suite SUITE] [--dir DIR] [--packages LIST]}; shift
case $arch in arm64|armhf) ;; *) echo "$0: unknown architecture '$arch' (arm64 or armhf)" >&2; exit 2 ;; esac
suite=bookworm dir="" packages="" list_only=0
while [ $# -gt 0 ]; do
  case $1 in
    --suite) suite=$2; shift 2 ;;
    --dir) dir=$2; shift 2 ;;
    --packages) packages=$2; shift 2 ;;
    --list) list_only=1; shift ;;
    *) echo "$0: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ -n "$dir" ] || dir="${SLAMPERF_SYSROOT_CACHE:-$HOME/.cache/slamperf/sysroots}/debian-$suite-$arch"

# The target's -dev packages: every library/header package of scripts/install-deps.sh (so a
# dependency another part of the project adds there reaches the cross builds too), with
# libopencv-dev replaced by the modules we use (the meta package pulls VTK, Qt and GDAL), and
# libopencv-contrib-dev by the one contrib module the opencv-rgbd plugin uses (below).
host_packages() {
  sed -n '/^HOST_PKGS=(/,/^)/p' "$here/../scripts/install-deps.sh" | sed '1d;$d' | tr -s ' \t' '\n' | sed '/^$/d'
}
DEFAULT_PACKAGES=(libc6-dev libstdc++-12-dev)
want_rgbd=0
while IFS= read -r p; do
  case $p in
    libopencv-dev) DEFAULT_PACKAGES+=(libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
                                      libopencv-calib3d-dev libopencv-features2d-dev) ;;
    libopencv-contrib-dev) want_rgbd=1 ;;
    libclang-rt-*|libbenchmark-dev|libpagmo-dev) ;;   # optional / desktop-only tools
    pocl-opencl-icd) DEFAULT_PACKAGES+=("$p") ;;      # the OpenCL driver the emulated tests use
    lib*-dev|*-opencl-dev|*-headers|nlohmann-json3-dev) DEFAULT_PACKAGES+=("$p") ;;
  esac
done < <(host_packages)
if [ -n "$packages" ]; then want_rgbd=0; fi   # an explicit list is taken as it is
if [ -z "$packages" ]; then packages=$(IFS=,; echo "${DEFAULT_PACKAGES[*]}"); fi
if [ $list_only -eq 1 ]; then echo "$packages"; exit 0; fi
stamp="$dir/.slamperf-sysroot"
want="suite=$suite arch=$arch packages=$packages"

# --variant=extract runs no maintainer scripts, so the links update-alternatives would make are
# missing: libblas.so.3 and liblapack.so.3 (needed by libopencv_core, libarmadillo, ...) exist
# only as usr/lib/<triplet>/{blas,lapack}/. Link them where the linker and the loader look.
# Cheap and idempotent: also repairs a sysroot unpacked before this step existed.
provide_alternatives() {
  local root=$1 libdir lib
  for libdir in "$root"/usr/lib/*-linux-gnu*; do
    for lib in "$libdir"/blas/lib*.so* "$libdir"/lapack/lib*.so*; do
      [ -e "$lib" ] || continue
      [ -e "$libdir/${lib##*/}" ] || ln -s "$(basename "$(dirname "$lib")")/${lib##*/}" "$libdir/${lib##*/}"
    done
  done
}
mirror=${SLAMPERF_DEBIAN_MIRROR:-http://deb.debian.org/debian}
sources=("deb $mirror $suite main")
case $suite in
  bookworm|trixie) sources+=("deb ${mirror%/debian}/debian-security $suite-security main") ;;
esac

# OpenCV's contrib modules come in one Debian package (libopencv-contrib406, ~40 libraries
# needing Qt, HDF5, Tesseract; its -dev package pulls viz -> VTK). The opencv-rgbd plugin uses
# only cv::rgbd, whose library needs core, imgproc, calib3d and flann, already here: take just
# libopencv_rgbd and its headers out of the two packages, downloaded by apt for the target
# architecture with a configuration of its own (nothing of the host's apt state changes).
# Idempotent, like provide_alternatives: also completes a sysroot unpacked before this step.
provide_opencv_rgbd() {
  local root=$1 libdir apt_dir rc=0
  libdir=$(echo "$root"/usr/lib/*-linux-gnu*)
  [ -e "$libdir/libopencv_core.so.406" ] || return 0
  [ ! -e "$libdir/libopencv_rgbd.so.406" ] || [ ! -e "$root/usr/include/opencv4/opencv2/rgbd.hpp" ] || return 0
  apt_dir=$(mktemp -d)
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/debs"
  touch "$apt_dir/status"
  printf '%s\n' "${sources[@]}" | sed "s/^deb /deb [arch=$arch] /" >"$apt_dir/sources.list"
  local opts=(-o Dir::Etc::SourceList="$apt_dir/sources.list" -o Dir::Etc::SourceParts=/dev/null
              -o Dir::State::Lists="$apt_dir/lists" -o Dir::State::status="$apt_dir/status"
              -o Dir::Cache="$apt_dir/cache" -o APT::Architecture="$arch" -o APT::Architectures="$arch"
              -o Debug::NoLocking=1 -o APT::Sandbox::User=root -qq)
  echo "make-sysroot: adding OpenCV's rgbd module to $root ..." >&2
  if apt-get "${opts[@]}" update >&2 &&
     (cd "$apt_dir/debs" && apt-get "${opts[@]}" download "libopencv-contrib406:$arch" "libopencv-contrib-dev:$arch" >&2); then
    for deb in "$apt_dir"/debs/*.deb; do
      dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$root" --wildcards --no-wildcards-match-slash \
        './usr/lib/*/libopencv_rgbd.so*' './usr/include/opencv4/opencv2/rgbd.hpp' './usr/include/opencv4/opencv2/rgbd' \
        './usr/include/opencv4/opencv2/rgbd/*' 2>/dev/null || true
    done
    [ -e "$libdir/libopencv_rgbd.so.406" ] || { echo "make-sysroot: libopencv_rgbd.so.406 not in the packages" >&2; rc=1; }
  else
    echo "make-sysroot: could not download OpenCV's contrib packages for $arch" >&2; rc=1
  fi
  rm -rf "$apt_dir"
  return $rc
}

# PoCL compiles each kernel with the target's LLVM (inside the emulator) and then links it by
# running `<triple>-ld` through clang's driver. The emulator starts that as a host program, so
# give it the host's cross linker for the target, taking the library folders it is passed from
# the sysroot where they exist there (the paths are the target's; clang may also name the host's
# cross libgcc folder, which is kept). Written next to the packages, found through PATH
# (qemu/emulator.sh); the sysroot is located from the script's own path, so it may be moved.
provide_pocl_linker() {
  local root=$1 triple host_ld tools=$1/.slamperf-host-tools
  [ -n "$(ls "$root"/usr/lib/*-linux-gnu*/libpocl.so.2 2>/dev/null)" ] || return 0
  case $arch in
    arm64) triple=aarch64-unknown-linux-gnu host_ld=aarch64-linux-gnu-ld ;;
    armhf) triple=armv7-unknown-linux-gnueabihf host_ld=arm-linux-gnueabihf-ld ;;
  esac
  mkdir -p "$tools"
  cat >"$tools/$triple-ld" <<EOS
#!/bin/sh
# Links a PoCL kernel for $triple with the host's $host_ld (see qemu/make-sysroot.sh).
root=\$(cd "\$(dirname "\$0")/.." && pwd)
for arg do
  shift
  case \$arg in
    -L/*) if [ -d "\$root\${arg#-L}" ]; then set -- "\$@" "-L\$root\${arg#-L}"; else set -- "\$@" "\$arg"; fi ;;
    *) set -- "\$@" "\$arg" ;;
  esac
done
exec $host_ld --sysroot="\$root" "\$@"
EOS
  chmod +x "$tools/$triple-ld"
}

if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
  provide_alternatives "$dir"
  provide_pocl_linker "$dir"
  if [ $want_rgbd -eq 1 ]; then provide_opencv_rgbd "$dir"; fi
  echo "$dir"; exit 0
fi

command -v mmdebstrap >/dev/null || { echo "$0: mmdebstrap not found (run scripts/install-cross-deps.sh)" >&2; exit 127; }
tmp="$dir.tmp.$$"
rm -rf "$tmp"
mkdir -p "$(dirname "$dir")"
echo "make-sysroot: unpacking Debian $suite $arch into $dir ..." >&2
mmdebstrap --quiet --mode=root --variant=extract --architectures="$arch" --include="$packages" \
  "$suite" "$tmp" "${sources[@]}" >&2
rm -f "$tmp"/var/cache/apt/archives/*.deb   # the unpacked files are all we need
if [ $want_rgbd -eq 1 ]; then provide_opencv_rgbd "$tmp"; fi
"$here/relative-symlinks.sh" "$tmp" >&2
provide_alternatives "$tmp"
provide_pocl_linker "$tmp"
rm -rf "$dir"
mv "$tmp" "$dir"
echo "$want" >"$stamp"
echo "$dir"
