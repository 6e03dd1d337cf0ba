#!/usr/bin/env bash
# The `cross` stage of scripts/run-tests.sh: builds the aarch64 and armhf presets and runs their
# test suites under qemu-user, printing the time of each part and which tests skipped and why.
# Usage: scripts/run-cross-tests.sh [aarch64] [armhf]     (default: both)
#
# What runs (SLAMPERF_CROSS_SUITE):
#   ci    (default) the whole suite except the tests labelled `slow`, for both architectures:
#         `cmake --build --target tests-not-slow`, `ctest -LE slow`. The `slow` tests are the
#         300-frame KinectFusion accuracy runs (test_kfusion_accuracy, test_kfusion_run): under
#         qemu-user one of them took 508 s (501 s CPU; 45 s CPU natively), the four about
#         17 minutes on 2 cores per architecture, which does not fit CI's 40 minutes for the whole
#         of .ci/run next to host (~7 min), asan (~3), fuzz (1) and the two emulated suites. The
#         host stage runs them natively with both back-ends; the emulated suites still track
#         40-frame sweeps with kfusion-cpp.
#         Measured (shared 2 cores, load 3-5, warm ccache, after new commits): aarch64 build 97 s
#         + suite 351 s (335 tests); armhf build 143 s + suite 191 s. docs/boards-and-cross.md, "CI".
#   full  everything, `slow` included (what `ctest --preset aarch64` runs; for a nightly job or by
#         hand: several hours on 2 cores). SLAMPERF_FULL_STAGES=1 means the same.
#   core  the core subset of scripts/core-tests.sh only (the old default, about 3 minutes each).
# In every suite the tests labelled `deploy-e2e` (tests/deploy/test_deploy_e2e) are left out of
# the emulated ctest: they play the board with an sshd on this machine and deploy a bundle to it,
# so they run from the host build (scripts/deploy-e2e-tests.sh, the `aarch64-deploy` part below,
# deploys the aarch64 bundle); run emulated they took 120-165 s each (and failed as of fe251a3).
# OpenCL tests run on the sysroot's PoCL (qemu/emulator.sh), which compiles each kernel program
# with the target's LLVM inside the emulator: about a minute per kfusion program on aarch64, and
# longer on armhf, once per run into the kernel cache. The `ci` suite checks every kernel of
# both OpenCL back-ends against the CPU code, but kfusion's kernel agreement at 108x84 only (the
# 320x240 copies run the same kernels), not the portable and GPU-shaped variants of the kfusion
# program (two more programs to compile; the host stage checks them on PoCL) and, of
# kfusion-opencl's plugin tests, not the two that track whole sweeps (OPENCL_EMULATED_EXCLUDE);
# `full` runs them all.
# Tests that cannot work under qemu-user skip with a message, which is printed after each suite
# (scripts/ctest-skips.sh).
#
# Hook: after the aarch64 build, scripts/deploy-e2e-tests.sh (when present and executable) runs as
# the timed part `aarch64-deploy` with the aarch64 build directory as its argument.
#
# Environment: JOBS (default nproc), SLAMPERF_SYSROOT_CACHE (sysroots, kept between runs),
#   SLAMPERF_CROSS_SUITE (above). Build directories (build/<preset>), ccache and the sysroots are
#   kept between runs on the same machine; ctest's cost data in the build directory makes the
#   next run start the longest tests first.
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@"); [ ${#presets[@]} -gt 0 ] || presets=(aarch64 armhf)
JOBS=${JOBS:-$(nproc)}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=1
suite=${SLAMPERF_CROSS_SUITE:-ci}
[ "${SLAMPERF_FULL_STAGES:-0}" != 1 ] || suite=full
case $suite in ci|full|core) ;; *) echo "run-cross-tests: SLAMPERF_CROSS_SUITE must be ci, full or core (got '$suite')" >&2; exit 2 ;; esac

source scripts/core-tests.sh
source scripts/timed-parts.sh
# emulated_tests <preset> <sysroot> <build dir> <ctest args...>: ctest, then the skipped tests
# and why (also when some failed). The sysroot has PoCL, so an OpenCL test that skipped for want
# of a platform means the emulated OpenCL set-up broke: that fails the suite.
emulated_tests() {
  local preset=$1 sysroot=$2 junit=$PWD/$3/Testing/emulated-tests.xml rc=0 skips; shift 3
  rm -f "$junit"
  ctest --preset "$preset" -j "$JOBS" --output-junit "$junit" "$@" || rc=$?
  skips=$(scripts/ctest-skips.sh "$junit" "$preset: skipped under emulation" || true)
  echo "$skips"
  if ls "$sysroot"/usr/lib/*-linux-gnu*/libpocl.so.2 >/dev/null 2>&1 &&
     grep -q "skipped: .*no OpenCL platform" <<<"$skips"; then
    echo "run-cross-tests: $preset: OpenCL tests found no platform although $sysroot has PoCL (see qemu/emulator.sh)" >&2
    rc=1
  fi
  return $rc
}

# make_sysroot <arch>: qemu/make-sysroot.sh once, its path kept in $sysroot for the suite.
make_sysroot() {
  sysroot=$(qemu/make-sysroot.sh "$1")
  echo "$sysroot"
}

OPENCL_EMULATED_EXCLUDE='KernelAgreement\..*/320x240|KernelAgreement\.(PortableKernelCode|GpuShapes)|TracksAShortSweepAndWritesTheSurface/kfusion_opencl|KFusionOpencl\.IcpLoopOnTheDeviceTracksLikeTheHostLoop'
echo "run-cross-tests: suite '$suite' for ${presets[*]}"
qemu/setup-binfmt.sh || echo "note: binfmt_misc unavailable; ARM programs started by tests go through qemu/emulator.sh"
for preset in "${presets[@]}"; do
  case $preset in
    aarch64|jetson-*) arch=arm64 ;;
    armhf|odroid-*) arch=armhf ;;
    *) echo "run-cross-tests: unknown preset '$preset'" >&2; exit 2 ;;
  esac
  dir=build/$preset
  part "$preset-sysroot" make_sysroot "$arch"
  part "$preset-configure" cmake --preset "$preset"
  case $suite in
    full) part "$preset-build" cmake --build --preset "$preset" -j "$JOBS" ;;
    ci)   part "$preset-build" cmake --build --preset "$preset" -j "$JOBS" --target tests-not-slow ;;
    core) part "$preset-build" cmake --build --preset "$preset" -j "$JOBS" --target "${CORE_TESTS[@]}" ;;
  esac
  if [ "$preset" = aarch64 ] && [ -x scripts/deploy-e2e-tests.sh ]; then
    part aarch64-deploy scripts/deploy-e2e-tests.sh "$dir"
  fi
  echo "note: tests labelled 'deploy-e2e' are not run emulated: they run from the host build against the aarch64 bundle (part aarch64-deploy)"
  echo "note: OpenCL tests run on the $arch sysroot's PoCL; the first test of each kernel program compiles it inside the emulator"
  case $suite in
    full) part "$preset-test" emulated_tests "$preset" "$sysroot" "$dir" -LE '^deploy-e2e$' ;;
    ci)
      echo "note: tests labelled 'slow' (300-frame kfusion accuracy runs: test_kfusion_accuracy, test_kfusion_run) are not run under emulation in CI (too slow for its budget; the host stage runs them; SLAMPERF_CROSS_SUITE=full runs them here)"
      # Their executables are not built (target tests-not-slow), so their placeholder tests
      # <exe>_NOT_BUILT are excluded too; every other executable was built by the part above.
      echo "note: OpenCL tests left to the full suite under emulation: kfusion's kernel agreement at 320x240 (the same kernels run at 108x84), its portable and GPU-shaped program variants (checked by the host stage) and kfusion-opencl's two whole-sweep plugin tests"
      part "$preset-test" emulated_tests "$preset" "$sysroot" "$dir" -LE '^(slow|deploy-e2e)$' -E "_NOT_BUILT\$|$OPENCL_EMULATED_EXCLUDE" ;;
    core) part "$preset-test" emulated_tests "$preset" "$sysroot" "$dir" -R "$(core_tests_regex)" ;;
  esac
done

print_timings "cross: time per part"
