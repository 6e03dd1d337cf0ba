// The building blocks: CRC-32 against the standard check value, codecs, TUM time strings.
#include <gtest/gtest.h>

#include <numeric>
#include <string_view>

#include "runner/common/error.h"
#include "runner/dataset/codec.h"
#include "runner/dataset/crc32.h"
#include "runner/dataset/tum_time.h"

namespace ds = slamperf::dataset;

namespace {

std::span<const uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

TEST(Crc32, MatchesTheIeeeCheckValue) {
  EXPECT_EQ(ds::crc32(bytes_of("123456789")), 0xCBF43926u);
  EXPECT_EQ(ds::crc32(bytes_of("")), 0u);
  EXPECT_EQ(ds::crc32(bytes_of("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(Crc32, ChunkedEqualsWhole) {
  std::vector<uint8_t> data(1000);
  std::iota(data.begin(), data.end(), 7);
  const uint32_t whole = ds::crc32(data);
  for (size_t split : {0u, 1u, 7u, 8u, 9u, 500u, 999u, 1000u}) {
    uint32_t c = ds::crc32_update(0, std::span(data).first(split));
    c = ds::crc32_update(c, std::span(data).subspan(split));
    EXPECT_EQ(c, whole) << split;
  }
}

TEST(Codec, EveryCodecRoundTripsAndRejectsCorruptInput) {
  std::vector<uint8_t> raw(10000);
  for (size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<uint8_t>((i / 10) & 0xFF);
  for (auto codec : {ds::Compression::None, ds::Compression::Lz4, ds::Compression::Zstd})
    for (int level : {0, 3}) {
      if (codec == ds::Compression::None && level) continue;
      std::vector<uint8_t> stored;
      ds::compress(codec, level, raw, stored);
      if (codec != ds::Compression::None) {
        EXPECT_LT(stored.size(), raw.size() / 4);
      }
      std::vector<uint8_t> back(raw.size());
      ASSERT_TRUE(ds::decompress(codec, stored, back)) << ds::to_string(codec);
      EXPECT_EQ(back, raw);
      std::vector<uint8_t> wrong_size(raw.size() + 1);
      EXPECT_FALSE(ds::decompress(codec, stored, wrong_size));
      if (codec != ds::Compression::None) {
        std::vector<uint8_t> truncated(stored.begin(), stored.begin() + static_cast<long>(stored.size() / 2));
        EXPECT_FALSE(ds::decompress(codec, truncated, back));
      }
    }
}

TEST(Codec, BadLevelAndNameAreUserErrors) {
  std::vector<uint8_t> out;
  EXPECT_THROW(ds::compress(ds::Compression::Lz4, 99, {}, out), slamperf::UserError);
  EXPECT_THROW(ds::compress(ds::Compression::Zstd, 1000, {}, out), slamperf::UserError);
  EXPECT_EQ(ds::parse_compression("zstd"), ds::Compression::Zstd);
  EXPECT_THROW(ds::parse_compression("gzip"), slamperf::UserError);
}

TEST(TumTime, NineDecimalsExactFromNanoseconds) {
  EXPECT_EQ(ds::format_tum_seconds(1305031102175304000), "1305031102.175304000");
  EXPECT_EQ(ds::format_tum_seconds(1403715273262142976), "1403715273.262142976");
  EXPECT_EQ(ds::format_tum_seconds(0), "0.000000000");
  EXPECT_EQ(ds::format_tum_seconds(-1), "-0.000000001");
  EXPECT_EQ(ds::format_tum_seconds(INT64_MIN), "-9223372036.854775808");
}

}  // namespace

namespace {

// The folding (PCLMULQDQ) path must agree with the bytewise definition for every length and
// alignment, including the table-driven tail.
uint32_t crc_bitwise(std::span<const uint8_t> data) {
  uint32_t c = 0xFFFFFFFFu;
  for (uint8_t b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}

TEST(Crc32, AllLengthsAndAlignmentsMatchTheBitwiseDefinition) {
  std::vector<uint8_t> data(4096 + 64);
  uint32_t state = 99;
  for (auto& b : data) b = static_cast<uint8_t>((state = state * 1103515245u + 12345u) >> 16);
  for (size_t offset : {0u, 1u, 7u, 13u})
    for (size_t n = 0; n <= 300; ++n) {
      auto s = std::span(data).subspan(offset, n);
      ASSERT_EQ(ds::crc32(s), crc_bitwise(s)) << "offset " << offset << " length " << n;
    }
  auto big = std::span(data).subspan(3, 4096 + 17);
  EXPECT_EQ(ds::crc32(big), crc_bitwise(big));
}

}  // namespace
