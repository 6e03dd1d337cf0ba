// Explicit little-endian encoding of fixed-width fields, independent of the host byte order.
// ByteWriter appends to a vector; ByteReader decodes a span and never reads past its end:
// every read is bounds-checked and a short buffer throws UserError "<file>: offset <n>: ...".
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace slamperf::dataset {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>& out) : out_(out) {}
  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void i64(int64_t v) { put(static_cast<uint64_t>(v), 8); }
  void f64(double v) { put(std::bit_cast<uint64_t>(v), 8); }
  void bytes(std::span<const uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void text(const std::string& s) { out_.insert(out_.end(), s.begin(), s.end()); }
  size_t size() const { return out_.size(); }

 private:
  void put(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  std::vector<uint8_t>& out_;
};

// Decodes `data`, which starts at byte `base_offset` of `file` (used in error messages).
class ByteReader {
 public:
  ByteReader(std::span<const uint8_t> data, uint64_t base_offset, std::string file)
      : data_(data), base_(base_offset), file_(std::move(file)) {}

  uint8_t u8() { return static_cast<uint8_t>(get(1)); }
  uint16_t u16() { return static_cast<uint16_t>(get(2)); }
  uint32_t u32() { return static_cast<uint32_t>(get(4)); }
  uint64_t u64() { return get(8); }
  int64_t i64() { return static_cast<int64_t>(get(8)); }
  double f64() { return std::bit_cast<double>(get(8)); }
  std::span<const uint8_t> bytes(uint64_t n) {
    require(n);
    auto s = data_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  std::string text(uint64_t n) {
    auto b = bytes(n);
    return std::string(b.begin(), b.end());
  }
  void skip(uint64_t n) { bytes(n); }

  uint64_t offset() const { return base_ + pos_; }  // absolute file offset of the next byte
  uint64_t remaining() const { return data_.size() - pos_; }
  const std::string& file() const { return file_; }
  // Throws UserError "<file>: offset <current>: <reason>".
  [[noreturn]] void fail(const std::string& reason) const;
  [[noreturn]] void fail_at(uint64_t offset, const std::string& reason) const;

 private:
  void require(uint64_t n) const;
  uint64_t get(int n) {
    require(static_cast<uint64_t>(n));
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(data_[pos_ + i]) << (8 * i);
    pos_ += static_cast<uint64_t>(n);
    return v;
  }

  std::span<const uint8_t> data_;
  uint64_t base_;
  uint64_t pos_ = 0;
  std::string file_;
};

// "<file>: offset <n>: <reason>" — the one format of every container error.
std::string offset_error(const std::string& file, uint64_t offset, const std::string& reason);

}  // namespace slamperf::dataset
