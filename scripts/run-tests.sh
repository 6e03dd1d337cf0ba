#!/usr/bin/env bash
# Installs dependencies, builds and runs every test suite: host, sanitizers (ASan+UBSan),
# fuzzers and — when their toolchains are set up — the aarch64/armhf builds under QEMU.
# Usage: scripts/run-tests.sh [stage ...]   (stages: host asan fuzz cross; default: all)
# The host stage builds and runs everything; asan runs the core subset of scripts/core-tests.sh
# unless SLAMPERF_FULL_STAGES=1; cross runs the whole aarch64 and armhf suites emulated except the
# tests labelled `slow` (scripts/run-cross-tests.sh says why; SLAMPERF_CROSS_SUITE=full|core).
# Budget: the whole run under 40 minutes on 2 cores (measured times: docs/boards-and-cross.md, "CI").
set -euo pipefail
cd "$(dirname "$0")/.."
stages=("$@"); [ ${#stages[@]} -gt 0 ] || stages=(host asan fuzz cross)
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1 CCACHE_MAXSIZE=8G
JOBS=${JOBS:-$(nproc)}

scripts/install-deps.sh

source scripts/timed-parts.sh
want() { [[ " ${stages[*]} " == *" $1 "* ]]; }

if want host; then
  part host-configure cmake --preset host
  part host-build cmake --build --preset host -j "$JOBS"
  part host-test ctest --preset host -j "$JOBS"
fi
source scripts/core-tests.sh
if want asan; then
  part asan-configure cmake --preset asan
  if [ "${SLAMPERF_FULL_STAGES:-0}" = 1 ]; then
    part asan-build cmake --build --preset asan -j "$JOBS"
    part asan-test ctest --preset asan -j "$JOBS"
  else
    part asan-build cmake --build --preset asan -j "$JOBS" --target "${CORE_TESTS[@]}"
    part asan-test ctest --preset asan -j "$JOBS" -R "$(core_tests_regex)"
  fi
fi
if want fuzz && [ -x scripts/run-fuzzers.sh ]; then
  part fuzz scripts/run-fuzzers.sh
fi
if want cross && [ -x scripts/run-cross-tests.sh ]; then
  part cross scripts/run-cross-tests.sh
fi

print_timings "time per part"
