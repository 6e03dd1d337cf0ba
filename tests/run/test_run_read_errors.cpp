// A frame that fails its CRC check as the run goes is reported at its own frame, prefetching
// and with --preload alike.
#include "runner/dataset/container.h"
#include "runner/dataset/testing/sample_sequence.h"
#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
namespace ds = slamperf::dataset;
namespace dt = slamperf::dataset::testing;
using namespace slamperf::test;

namespace {

// A copy of the shared sequence whose rgb frame `k` (the primary sensor of test-noop) has one
// payload byte flipped: its CRC no longer matches.
fs::path with_bad_rgb_frame(const TempDir& dir, size_t k) {
  const fs::path copy = dir / "bad.spseq";
  fs::copy_file(rgbd_sequence(), copy);
  uint64_t offset = 0;
  {
    const auto c = ds::Container::open(copy);
    const ds::SensorDesc* rgb = c.find_sensor(ds::SensorType::Rgb);
    offset = c.frame(c.frames_of(rgb->id)[k]).offset;
  }
  auto bytes = dt::read_bytes(copy);
  bytes[offset + 100] ^= 0x5A;
  dt::write_bytes(copy, bytes);
  return copy;
}

}  // namespace

TEST(RunReadErrors, CrcFailureIsReportedAtItsOwnFrame) {
  TempDir dir;
  const fs::path bad = with_bad_rgb_frame(dir, 5);
  for (const char* mode : {"", "--preload"}) {
    TempDir out;
    auto r = run_on(bad, out, "-a test-noop " + std::string(mode));
    EXPECT_EQ(r.exit_code, 3) << mode << "\n" << r.err;
    auto block = algorithm_block(read_json(out / "summary.json"), "test-noop");
    EXPECT_EQ(block["status"], "failed") << mode;
    EXPECT_EQ(block["failure_frame"], 5) << mode << " " << block["error"];
    EXPECT_NE(block["error"].get<std::string>().find("CRC mismatch"), std::string::npos) << block["error"];
    // Prefetching, the frames before the bad one are measured; preloading, none is.
    EXPECT_EQ(block["frames"]["processed"], std::string(mode).empty() ? 5 : 0) << mode;
  }
}
