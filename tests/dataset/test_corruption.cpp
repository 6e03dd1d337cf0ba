// Bad input: truncation at every offset, every single-bit flip, forged fields behind valid
// CRCs, newer versions. Each gives a UserError naming the file and offset (or a FAILED
// validate check) and never a crash; the asan preset runs these under ASan + UBSan.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include <algorithm>

#include "runner/common/error.h"
#include "runner/dataset/container.h"
#include "runner/dataset/testing/sample_sequence.h"
#include "tests/dataset/corrupt_bytes.h"
#include "tests/support/test_support.h"

namespace ds = slamperf::dataset;
namespace dt = slamperf::dataset::testing;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

std::vector<uint8_t> sample_bytes(ds::Compression codec = ds::Compression::Lz4) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.frames = 2;
  spec.writer.compression = codec;
  dt::write_sample(dir / "s.spseq", spec);
  return dt::read_bytes(dir / "s.spseq");
}

// Opens, validates and reads every frame. Returns false if anything reported a problem.
bool open_validate_read(std::vector<uint8_t> bytes, std::string* first_error = nullptr) {
  try {
    auto c = ds::Container::open_buffer(std::move(bytes), "mem.spseq");
    bool ok = true;
    for (const auto& check : ds::validate(c))
      if (!check.ok) {
        if (ok && first_error) *first_error = check.detail;
        ok = false;
      }
    std::vector<uint8_t> scratch;
    for (size_t i = 0; i < c.frame_count(); ++i) {
      try {
        auto p = c.read(i, scratch);
        EXPECT_EQ(p.size(), c.frame(i).raw_size);
      } catch (const slamperf::UserError&) {
        ok = false;
      }
    }
    return ok;
  } catch (const slamperf::UserError& e) {
    if (first_error) *first_error = e.what();
    return false;
  }
}

std::string open_error(const std::vector<uint8_t>& bytes) {
  try {
    ds::Container::open_buffer(bytes, "mem.spseq");
  } catch (const slamperf::UserError& e) {
    return e.what();
  }
  return "";
}

TEST(Corruption, TruncationAtEveryOffsetIsRefusedWithFileAndOffset) {
  const auto bytes = sample_bytes();
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::string error = open_error(std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(n)));
    ASSERT_FALSE(error.empty()) << "truncated to " << n << " bytes was accepted";
    ASSERT_THAT(error, HasSubstr("mem.spseq: offset ")) << n;
    ASSERT_EQ(error.find('\n'), std::string::npos);
  }
}

TEST(Corruption, TruncatedFilesAreRefusedInBothReadModes) {
  slamperf::test::TempDir dir;
  const auto bytes = sample_bytes();
  for (size_t n : {size_t{0}, size_t{5}, size_t{31}, size_t{100}, bytes.size() / 2, bytes.size() - 1}) {
    dt::write_bytes(dir / "t.spseq", std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(n)));
    for (auto mode : {ds::ReadMode::Mmap, ds::ReadMode::Stream}) {
      try {
        ds::Container::open(dir / "t.spseq", mode);
        ADD_FAILURE() << "truncated to " << n << " accepted";
      } catch (const slamperf::UserError& e) {
        EXPECT_THAT(e.what(), HasSubstr((dir / "t.spseq").string() + ": offset ")) << n;
      }
    }
  }
}

TEST(Corruption, EverySingleBitFlipIsDetected) {
  for (auto codec : {ds::Compression::None, ds::Compression::Zstd}) {
    const auto bytes = sample_bytes(codec);
    for (size_t at = 0; at < bytes.size(); ++at) {
      auto flipped = bytes;
      flipped[at] ^= static_cast<uint8_t>(1u << (at % 8));
      ASSERT_FALSE(open_validate_read(flipped)) << "flip at byte " << at << " went unnoticed (" << ds::to_string(codec) << ")";
    }
  }
}

TEST(Corruption, RandomGarbageNeverCrashes) {
  uint32_t state = 12345;
  auto next = [&] { return state = state * 1664525u + 1013904223u; };
  const auto bytes = sample_bytes();
  for (int round = 0; round < 300; ++round) {
    auto damaged = bytes;
    for (int k = 0; k < 1 + round % 16; ++k) damaged[next() % damaged.size()] = static_cast<uint8_t>(next());
    if (round % 2) dt::reseal(damaged);  // let half of them past the section CRCs
    open_validate_read(damaged);
  }
}

TEST(Corruption, NewerFormatVersionIsRefusedClearly) {
  auto bytes = sample_bytes();
  dt::put_u32(bytes, 8, 2);
  dt::reseal(bytes);
  EXPECT_THAT(open_error(bytes), HasSubstr("mem.spseq: offset 8: format version 2 is newer than the version 1 this build reads"));
}

TEST(Corruption, GarbageAfterTheMagicIsCorruptNotNewer) {
  auto bytes = sample_bytes();
  for (size_t k = 8; k < 32; ++k) bytes[k] = static_cast<uint8_t>(0xa5 ^ k);  // version field 0xa6a7a4a5
  const std::string error = open_error(bytes);
  EXPECT_THAT(error, HasSubstr("offset 28: file header CRC mismatch"));
  EXPECT_THAT(error, HasSubstr("the file is corrupt"));
  EXPECT_THAT(error, Not(HasSubstr("upgrade")));
  dt::put_u32(bytes, 8, 2);  // a newer version with a broken CRC is still a broken header
  EXPECT_THAT(open_error(bytes), HasSubstr("corrupt"));
}

TEST(Corruption, NewerSensorSchemaVersionIsRefusedClearly) {
  auto bytes = sample_bytes();
  const auto l = dt::layout_of(bytes);
  const size_t first_sensor = l.table + 12;
  bytes[first_sensor + 4] = 7;  // schema version of sensor 0 (rgb)
  dt::reseal(bytes);
  EXPECT_THAT(open_error(bytes), HasSubstr("offset " + std::to_string(first_sensor + 4) +
                                           ": sensor 0 (rgb) has schema version 7, newer than the 1 this build reads"));
}

TEST(Corruption, NotAContainer) {
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13};
  png.resize(200);
  EXPECT_THAT(open_error(png), HasSubstr("mem.spseq: offset 0: not a slamperf container"));
  EXPECT_THAT(open_error({}), HasSubstr("mem.spseq: offset 0: file is 0 bytes"));
}

TEST(Corruption, MissingFileAndDirectoryAreUserErrors) {
  slamperf::test::TempDir dir;
  try {
    ds::Container::open(dir / "nope.spseq");
    ADD_FAILURE();
  } catch (const slamperf::UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nope.spseq: cannot open: No such file"));
  }
  EXPECT_THROW(ds::Container::open(dir.path(), ds::ReadMode::Stream), slamperf::UserError);
}

TEST(Corruption, UnsortedIndexBehindValidCrcFailsOrdering) {
  auto bytes = sample_bytes();
  const auto l = dt::layout_of(bytes);
  // Swap entries 1 and 2 (different sensors, different times).
  std::swap_ranges(bytes.begin() + static_cast<long>(dt::index_entry(l, 1)),
                   bytes.begin() + static_cast<long>(dt::index_entry(l, 2)),
                   bytes.begin() + static_cast<long>(dt::index_entry(l, 2)));
  dt::reseal(bytes);
  auto c = ds::Container::open_buffer(bytes, "mem.spseq");
  auto checks = ds::validate(c);
  auto ordering = std::find_if(checks.begin(), checks.end(), [](auto& k) { return k.name == "ordering"; });
  ASSERT_NE(ordering, checks.end());
  EXPECT_FALSE(ordering->ok);
  EXPECT_THAT(ordering->detail, HasSubstr("mem.spseq: offset "));
  EXPECT_THAT(ordering->detail, HasSubstr("is not after"));
}

TEST(Corruption, FrameHeaderDisagreeingWithIndexFailsIndexCheck) {
  auto bytes = sample_bytes();
  const auto l = dt::layout_of(bytes);
  const size_t record = dt::get_u64(bytes, dt::index_entry(l, 3) + 16);
  bytes[record + 8] ^= 0x10;  // the record's timestamp
  dt::reseal_frame_header(bytes, record);
  std::string error;
  EXPECT_FALSE(open_validate_read(bytes, &error));
  EXPECT_THAT(error, HasSubstr("offset " + std::to_string(record) + ": frame 3"));
  EXPECT_THAT(error, HasSubstr("frame header disagrees with the index"));
}

TEST(Corruption, IndexPointingOutsideTheFrameDataIsRefused) {
  auto bytes = sample_bytes();
  const auto l = dt::layout_of(bytes);
  const size_t entry = dt::index_entry(l, 0);
  dt::put_u64(bytes, entry + 16, l.table);  // record offset = the sensor table
  dt::reseal(bytes);
  EXPECT_THAT(open_error(bytes), HasSubstr("offset " + std::to_string(entry + 16) + ": index entry 0: frame record at"));
  dt::put_u64(bytes, entry + 16, 32);
  dt::put_u64(bytes, entry + 24, ~uint64_t{0});  // stored size that would overflow
  dt::reseal(bytes);
  EXPECT_THAT(open_error(bytes), HasSubstr("lies outside the frame data"));
}

TEST(Corruption, CorruptPayloadIsReportedByReadAndValidate) {
  slamperf::test::TempDir dir;
  dt::SampleSpec spec;
  spec.types = {ds::SensorType::Depth};
  dt::write_sample(dir / "p.spseq", spec);
  auto bytes = dt::read_bytes(dir / "p.spseq");
  auto c0 = ds::Container::open_buffer(bytes, "x");
  const uint64_t payload = c0.frame(1).offset;
  bytes[payload + 5] ^= 0xFF;
  dt::write_bytes(dir / "p.spseq", bytes);
  for (auto mode : {ds::ReadMode::Mmap, ds::ReadMode::Stream}) {
    auto c = ds::Container::open(dir / "p.spseq", mode);
    std::vector<uint8_t> scratch;
    EXPECT_NO_THROW(c.read(0, scratch));
    try {
      c.read(1, scratch);
      ADD_FAILURE() << "CRC mismatch not detected";
    } catch (const slamperf::UserError& e) {
      EXPECT_THAT(e.what(), HasSubstr("p.spseq: offset " + std::to_string(payload) + ": frame 1 (sensor 'depth0'"));
      EXPECT_THAT(e.what(), HasSubstr("CRC mismatch"));
    }
    EXPECT_NO_THROW(c.read_unchecked(1, scratch));
    auto checks = ds::validate(c);
    auto crc = std::find_if(checks.begin(), checks.end(), [](auto& k) { return k.name == "crc"; });
    ASSERT_NE(crc, checks.end());
    EXPECT_FALSE(crc->ok);
  }
}

}  // namespace
