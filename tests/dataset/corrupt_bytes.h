// Helpers to forge container bytes in tests: patch fields and re-seal the CRCs, so a test
// can reach the checks behind the CRCs (versions, ordering, record headers).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "runner/dataset/crc32.h"

namespace slamperf::dataset::testing {

inline uint64_t get_u64(const std::vector<uint8_t>& b, size_t at) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t{b[at + static_cast<size_t>(i)]} << (8 * i);
  return v;
}
inline void put_u32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<size_t>(i)] = static_cast<uint8_t>(v >> (8 * i));
}
inline void put_u64(std::vector<uint8_t>& b, size_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + static_cast<size_t>(i)] = static_cast<uint8_t>(v >> (8 * i));
}
inline uint32_t crc_of(const std::vector<uint8_t>& b, size_t at, size_t n) {
  return crc32(std::span(b).subspan(at, n));
}

struct Layout {
  uint64_t trailer, table, table_size, index, index_size;
};
inline Layout layout_of(const std::vector<uint8_t>& b) {
  const uint64_t t = b.size() - 48;
  return {t, get_u64(b, t), get_u64(b, t + 8), get_u64(b, t + 16), get_u64(b, t + 24)};
}

// Recomputes header, table, index and trailer CRCs after a patch (FORMAT.md offsets).
// Sections whose (possibly damaged) offsets lie outside the file are left alone.
inline void reseal(std::vector<uint8_t>& b) {
  if (b.size() < 80) return;
  const Layout l = layout_of(b);
  auto inside = [&](uint64_t at, uint64_t n) { return at <= b.size() && n <= b.size() - at; };
  put_u32(b, 28, crc_of(b, 0, 28));
  if (inside(l.table, l.table_size)) put_u32(b, l.trailer + 32, crc_of(b, l.table, l.table_size));
  if (inside(l.index, l.index_size)) put_u32(b, l.trailer + 36, crc_of(b, l.index, l.index_size));
  put_u32(b, l.trailer + 40, crc_of(b, l.trailer, 40));
}
// Re-seals the frame header of the record at `record`.
inline void reseal_frame_header(std::vector<uint8_t>& b, size_t record) { put_u32(b, record + 44, crc_of(b, record, 44)); }

inline size_t index_entry(const Layout& l, size_t i) { return l.index + 16 + 48 * i; }

}  // namespace slamperf::dataset::testing
