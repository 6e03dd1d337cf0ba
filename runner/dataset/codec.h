// Lossless per-frame compression with liblz4 and libzstd (both from Debian).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "runner/dataset/container.h"

namespace slamperf::dataset {

// Compresses `raw` into `out` (resized to the compressed size). `level` 0 = codec default:
// lz4 fast mode (level 1..12 selects LZ4HC), zstd level 1 (fastest decoding ratio trade-off
// measured in bench/dataset). Compression::None copies. Throws UserError on a bad level.
void compress(Compression codec, int level, std::span<const uint8_t> raw, std::vector<uint8_t>& out);

// Decompresses exactly out.size() bytes; returns false if `stored` is corrupt or does not
// decode to exactly out.size() bytes. Never reads or writes outside the two spans.
[[nodiscard]] bool decompress(Compression codec, std::span<const uint8_t> stored, std::span<uint8_t> out);

// The zstd level used when WriterOptions::level is 0.
inline constexpr int kZstdDefaultLevel = 1;

}  // namespace slamperf::dataset
