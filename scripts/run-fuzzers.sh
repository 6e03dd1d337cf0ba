#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`: clang + ASan + UBSan), writes the seed corpus
# (valid containers of every sensor type) and fuzzes the container reader for
# FUZZ_SECONDS (default 60), then the index-file parsers (TUM lists and trajectories, EuRoC
# csv, KITTI poses, Redwood .log; seeds in runner/convert/fuzz/seeds) for INDEX_FUZZ_SECONDS
# (default 30). Exits non-zero on a crash, leak, timeout or sanitizer report; the reproducer
# is left in build/fuzz/artifacts/.
# Usage: scripts/run-fuzzers.sh            FUZZ_SECONDS=300 INDEX_FUZZ_SECONDS=300 scripts/run-fuzzers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
INDEX_FUZZ_SECONDS=${INDEX_FUZZ_SECONDS:-30}
BUILD=build/fuzz

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "${JOBS:-$(nproc)}"

corpus=$BUILD/corpus/container_reader
index_corpus=$BUILD/corpus/index_files
rm -rf "$BUILD/seeds" && mkdir -p "$corpus" "$index_corpus" "$BUILD/artifacts"
"$BUILD/bin/make_fuzz_corpus" "$BUILD/seeds"

# The corpus dir collects what the fuzzer finds (kept between runs); seeds are read-only input.
"$BUILD/bin/fuzz_container_reader" "$corpus" "$BUILD/seeds" \
  -max_total_time="$FUZZ_SECONDS" -max_len=16384 -timeout=10 -rss_limit_mb=3072 \
  -artifact_prefix="$BUILD/artifacts/" -print_final_stats=1
echo "run-fuzzers: container reader fuzzed for ${FUZZ_SECONDS} s without a crash"

"$BUILD/bin/fuzz_index_files" "$index_corpus" runner/convert/fuzz/seeds \
  -max_total_time="$INDEX_FUZZ_SECONDS" -max_len=4096 -timeout=10 -rss_limit_mb=3072 \
  -artifact_prefix="$BUILD/artifacts/" -print_final_stats=1
echo "run-fuzzers: index-file parsers fuzzed for ${INDEX_FUZZ_SECONDS} s without a crash"
