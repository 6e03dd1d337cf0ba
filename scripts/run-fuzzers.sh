#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`: clang + ASan + UBSan), writes the seed corpus
# (valid containers of every sensor type) and fuzzes the container reader for
# FUZZ_SECONDS (default 60). Exits non-zero on a crash, leak, timeout or sanitizer report;
# the reproducer is left in build/fuzz/artifacts/.
# Usage: scripts/run-fuzzers.sh            FUZZ_SECONDS=300 scripts/run-fuzzers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
BUILD=build/fuzz

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "${JOBS:-$(nproc)}"

corpus=$BUILD/corpus/container_reader
rm -rf "$BUILD/seeds" && mkdir -p "$corpus" "$BUILD/artifacts"
"$BUILD/bin/make_fuzz_corpus" "$BUILD/seeds"

# The corpus dir collects what the fuzzer finds (kept between runs); seeds are read-only input.
"$BUILD/bin/fuzz_container_reader" "$corpus" "$BUILD/seeds" \
  -max_total_time="$FUZZ_SECONDS" -max_len=16384 -timeout=10 -rss_limit_mb=3072 \
  -artifact_prefix="$BUILD/artifacts/" -print_final_stats=1
echo "run-fuzzers: container reader fuzzed for ${FUZZ_SECONDS} s without a crash"
