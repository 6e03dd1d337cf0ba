// --preload of a window bigger than the memory available is refused before anything runs,
// with one line naming the file and the sizes; one that fits runs every frame.
#include <algorithm>
#include <cstdint>

#include "runner/dataset/container.h"
#include "runner/dataset/testing/sample_sequence.h"
#include "runner/run/preload_budget.h"
#include "tests/dataset/corrupt_bytes.h"
#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
namespace ds = slamperf::dataset;
namespace dt = slamperf::dataset::testing;
using namespace slamperf::test;

namespace {

// A small file whose index claims `frames` zstd frames of a 16384x16384 RGB camera (768 MiB
// each decoded, the largest the reader accepts), all pointing at one 24 KiB record: consistent
// enough to open, and as big decoded as the test asks for.
void write_forged_huge_window(const fs::path& path, uint64_t frames) {
  dt::SampleSpec spec;
  spec.types = {ds::SensorType::Rgb};
  spec.frames = 1;
  spec.width = 128;
  spec.height = 64;  // 24576 bytes raw: the least a 768 MiB zstd frame can come from
  dt::write_sample(path, spec);
  auto b = dt::read_bytes(path);
  const dt::Layout l = dt::layout_of(b);
  // Sensor table: 12-byte header, the 148-byte record head, the name "rgb0", then width, height.
  dt::put_u32(b, l.table + 12 + 148 + 4, 16384);
  dt::put_u32(b, l.table + 12 + 148 + 8, 16384);
  const std::vector<uint8_t> entry(b.begin() + static_cast<std::ptrdiff_t>(dt::index_entry(l, 0)),
                                   b.begin() + static_cast<std::ptrdiff_t>(dt::index_entry(l, 0) + 48));
  const std::vector<uint8_t> trailer(b.end() - 48, b.end());
  b.resize(l.index + 16);  // keep the index header, rebuild its entries and the trailer
  dt::put_u64(b, l.index + 8, frames);
  for (uint64_t i = 0; i < frames; ++i) {
    const size_t at = b.size();
    b.insert(b.end(), entry.begin(), entry.end());
    dt::put_u64(b, at, dt::get_u64(b, at) + i * 33'333'333);  // timestamps strictly increasing
    b[at + 10] = 2;                                               // zstd
    dt::put_u64(b, at + 32, uint64_t{16384} * 16384 * 3);         // raw size
  }
  const size_t trailer_at = b.size();
  b.insert(b.end(), trailer.begin(), trailer.end());
  dt::put_u64(b, trailer_at + 24, 16 + 48 * frames);  // index size
  dt::reseal(b);
  dt::write_bytes(path, b);
}

}  // namespace

TEST(RunPreload, PreloadThatFitsRunsEveryFrame) {
  TempDir out;
  auto r = run_on(rgbd_sequence(), out, "-a test-noop --preload");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(algorithm_block(read_json(out / "summary.json"), "test-noop")["frames"]["processed"], 12);
}

TEST(RunPreload, PreloadLargerThanTheMemoryIsRefusedBeforeAnythingRuns) {
  TempDir dir, out;
  const uint64_t frame_bytes = uint64_t{16384} * 16384 * 3;
  // Twice the memory available now (at least 4 frames).
  const uint64_t frames = std::max<uint64_t>(4, 2 * slamperf::run::available_memory_bytes() / frame_bytes + 1);
  const fs::path forged = dir / "forged.spseq";
  write_forged_huge_window(forged, frames);
  ASSERT_LT(fs::file_size(forged), 2u << 20) << "the forged file should stay small";
  auto r = run_on(forged, out, "-a test-noop --preload");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(forged.string() + ": --preload needs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::to_string(frames * frame_bytes) + " bytes"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of memory is available"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out / "frames.csv"));
}
