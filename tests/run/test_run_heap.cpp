// Heap attribution: the allocator interposer counts the plugin's allocations per frame (live
// and peak) and not the runner's own.
#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

using namespace slamperf::test;

TEST(RunHeap, KnownAllocationsPerFrameAreAttributedToThePlugin) {
  TempDir out;
  const int64_t keep = 1 << 20, temp = 4 << 20;
  auto r = run_slamperf("run -i '" + rgbd_sequence().string() + "' -a test-alloc=a -p a.keep-bytes=" +
                        std::to_string(keep) + " -p a.temp-bytes=" + std::to_string(temp) + " -o '" +
                        out.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto frames = read_frames(out / "frames.csv");
  ASSERT_EQ(frames.rows.size(), 12u);
  auto col = [&](size_t row, const char* name) {
    return std::stoll(frames.rows[row][static_cast<size_t>(frames.column(name))]);
  };
  for (size_t i = 1; i < frames.rows.size(); ++i) {
    int64_t grew = col(i, "heap_bytes") - col(i - 1, "heap_bytes");
    EXPECT_GE(grew, keep) << "frame " << i;
    EXPECT_LT(grew, keep + 64 * 1024) << "frame " << i << ": runner allocations leaked into the count?";
    int64_t peak_over_start = col(i, "heap_peak_bytes") - col(i - 1, "heap_bytes");
    EXPECT_GE(peak_over_start, temp + keep) << "frame " << i;
    EXPECT_LT(peak_over_start, temp + keep + 64 * 1024) << "frame " << i;
  }
  auto a = algorithm_block(read_json(out / "summary.json"), "a");
  EXPECT_GE(a["memory"]["heap_peak_bytes"].get<int64_t>(), 12 * keep + temp);
  // Two allocations a frame (the kept and the temporary block), and now and then its list of
  // kept blocks growing.
  const double per_frame = a["harness"]["algorithm_allocations_per_frame"].get<double>();
  EXPECT_GE(per_frame, 2.0) << a["harness"].dump();
  EXPECT_LT(per_frame, 3.0) << a["harness"].dump();
  EXPECT_GT(a["memory"]["rss_peak_bytes"].get<int64_t>(), 12 * keep);

  // The no-op plugin allocates nothing per frame, and the runner's loop nothing either.
  TempDir noop;
  auto n = run_slamperf("run -i '" + rgbd_sequence().string() + "' -a test-noop -o '" + noop.path().string() + "'");
  ASSERT_EQ(n.exit_code, 0) << n.err;
  auto nf = read_frames(noop / "frames.csv");
  int c = nf.column("heap_bytes");
  EXPECT_EQ(nf.rows.front()[static_cast<size_t>(c)], nf.rows.back()[static_cast<size_t>(c)]);
  auto block = algorithm_block(read_json(noop / "summary.json"), "test-noop");
  EXPECT_EQ(block["harness"]["runner_allocations_steady_state"], 0) << block["harness"].dump();
  EXPECT_EQ(block["harness"]["algorithm_allocations_per_frame"], 0.0) << block["harness"].dump();
}
