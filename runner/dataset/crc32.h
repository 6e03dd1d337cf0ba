// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF), the
// checksum of zlib/PNG/gzip, so a frame's CRC can be checked with any standard tool.
#pragma once

#include <cstdint>
#include <span>

namespace slamperf::dataset {

// crc32(b) == crc32_update(crc32_update(0, b[0..k)), b[k..n)): chunks can be fed in turn.
uint32_t crc32_update(uint32_t crc, std::span<const uint8_t> data);
inline uint32_t crc32(std::span<const uint8_t> data) { return crc32_update(0, data); }

}  // namespace slamperf::dataset
