#!/usr/bin/env bash
# The `cross` stage of scripts/run-tests.sh: builds the aarch64 and armhf presets and runs both
# test suites under qemu-user, printing the time of each part.
# Usage: scripts/run-cross-tests.sh [aarch64] [armhf]     (default: both)
# Environment: JOBS (default nproc), SLAMPERF_SYSROOT_CACHE (sysroots, kept between runs),
#   SLAMPERF_FULL_STAGES=1 to build everything and run the whole suite emulated (slow: the
#   default is the core subset of scripts/core-tests.sh, which keeps CI inside its time budget
#   on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@"); [ ${#presets[@]} -gt 0 ] || presets=(aarch64 armhf)
JOBS=${JOBS:-$(nproc)}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=1

source scripts/core-tests.sh
declare -a timings
part() {  # part <name> <command...>: runs and times one part, stops on failure
  local name=$1; shift
  local t0=$SECONDS
  echo "=== [$name] $*"
  "$@"
  timings+=("$name: $((SECONDS - t0)) s")
}

qemu/setup-binfmt.sh || echo "note: binfmt_misc unavailable; ARM programs started by tests go through qemu/emulator.sh"
for preset in "${presets[@]}"; do
  case $preset in
    aarch64|jetson-*) arch=arm64 ;;
    armhf|odroid-*) arch=armhf ;;
    *) echo "run-cross-tests: unknown preset '$preset'" >&2; exit 2 ;;
  esac
  part "$preset-sysroot" qemu/make-sysroot.sh "$arch"
  part "$preset-configure" cmake --preset "$preset"
  if [ "${SLAMPERF_FULL_STAGES:-0}" = 1 ]; then
    part "$preset-build" cmake --build --preset "$preset" -j "$JOBS"
    echo "note: OpenCL tests skip under emulation: the $arch sysroot has the ICD loader but no OpenCL driver (pocl:$arch cannot be installed next to the rest)"
    part "$preset-test" ctest --preset "$preset" -j "$JOBS"
  else
    part "$preset-build" cmake --build --preset "$preset" -j "$JOBS" --target "${CORE_TESTS[@]}"
    part "$preset-test" ctest --preset "$preset" -j "$JOBS" -R "$(core_tests_regex)"
  fi
done

echo "=== cross: time per part"
printf '  %s\n' "${timings[@]}"
