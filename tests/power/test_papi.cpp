// PAPI per frame: the real library's failure codes on this PMU-less VM (warning, run goes on),
// and counting through a fake that returns PAPI's real codes.
#include <gtest/gtest.h>

#include <array>
#include <fstream>

#include "power/papi/frame_counters.h"
#include "tests/support/test_support.h"

using namespace slamperf::power;

namespace {

constexpr int kVersion = 0x07000000;

// Behaves like PAPI 7.0: events from `known` can be added, others give -7 (ENOEVNT);
// counters advance by `step` per read.
class FakePapi final : public PapiApi {
 public:
  FakePapi(std::vector<std::string> known, int add_error = -7, int start_error = 0)
      : known_(std::move(known)), add_error_(add_error), start_error_(start_error) {}
  int library_init() override { return kVersion; }
  int version_current() const override { return kVersion; }
  int create_eventset(int* es) override { *es = 3; return 0; }
  int set_inherit(int) override { return 0; }
  int add_named_event(int, const std::string& name) override {
    for (const auto& k : known_) if (k == name) { ++added_; return 0; }
    return add_error_;
  }
  int start(int) override { return added_ == 0 ? -17 : start_error_; }  // ENOCMP on an empty set
  int reset(int) override { base_ = now_; return 0; }
  int read(int, long long* v) override {
    now_ += 1000;
    for (int i = 0; i < added_; ++i) v[i] = (now_ - base_) * (i + 1);
    return 0;
  }
  int stop(int, long long*) override { return 0; }
  std::string strerror(int c) override {
    switch (c) {
      case -7: return "Event does not exist";
      case -15: return "Permission level does not permit operation";
      case -17: return "Component Index isn't set";
      case -25: return "Component containing event is disabled";
      default: return "error";
    }
  }
  std::string disabled_reason() override { return add_error_ == -25 ? "Error libpfm4 no default PMU found" : ""; }

 private:
  std::vector<std::string> known_;
  int add_error_, start_error_;
  int added_ = 0;
  long long now_ = 0, base_ = 0;
};

}  // namespace

TEST(FrameCounters, CountsPerFrameThroughTheAdapter) {
  slamperf::test::TempDir dir;
  std::ofstream(dir / "paranoid") << "2\n";
  FrameCounters c(std::make_unique<FakePapi>(std::vector<std::string>{"PAPI_TOT_CYC", "PAPI_TOT_INS"}),
                  {"PAPI_TOT_CYC", "PAPI_L1_DCM", "PAPI_TOT_INS"}, (dir / "paranoid").string());
  EXPECT_TRUE(c.setup());
  ASSERT_EQ(c.warnings().size(), 1u);
  EXPECT_NE(c.warnings()[0].find("PAPI_L1_DCM unavailable: Event does not exist (-7)"), std::string::npos);
  EXPECT_NE(c.warnings()[0].find("perf_event_paranoid=2"), std::string::npos);
  std::array<int64_t, 3> v{};
  c.frame_begin();
  c.frame_end(v);
  EXPECT_EQ(v[0], 1000);
  EXPECT_EQ(v[1], -1);   // the event that could not be added
  EXPECT_EQ(v[2], 2000);
}

TEST(FrameCounters, DisabledComponentIsAWarningNamingTheReason) {
  FrameCounters c(std::make_unique<FakePapi>(std::vector<std::string>{}, -25), {"PAPI_TOT_CYC"}, "/nonexistent");
  EXPECT_FALSE(c.setup());
  ASSERT_EQ(c.warnings().size(), 2u);
  EXPECT_NE(c.warnings()[0].find("Component containing event is disabled (-25)"), std::string::npos);
  EXPECT_NE(c.warnings()[0].find("Error libpfm4 no default PMU found"), std::string::npos);
  EXPECT_NE(c.warnings()[1].find("PAPI_start: Component Index isn't set (-17)"), std::string::npos);
  std::array<int64_t, 1> v{};
  c.frame_begin();
  c.frame_end(v);
  EXPECT_EQ(v[0], -1);
}

TEST(FrameCounters, PermissionErrorAtStartIsAWarning) {
  FrameCounters c(std::make_unique<FakePapi>(std::vector<std::string>{"PAPI_TOT_CYC"}, -7, -15), {"PAPI_TOT_CYC"},
                  "/nonexistent");
  EXPECT_FALSE(c.setup());
  ASSERT_EQ(c.warnings().size(), 1u);
  EXPECT_NE(c.warnings()[0].find("(-15)"), std::string::npos);
}

// The real libpapi on this machine. On the CI VM (no PMU) every event fails with -25 or -7 and
// start with -17; on a machine with a PMU the same calls count. Either way: no crash, and
// either counting or a warning that names the reason.
TEST(FrameCounters, RealPapiCountsOrExplainsWhyNot) {
  auto api = make_system_papi();
  if (!api) GTEST_SKIP() << "built without PAPI";
  FrameCounters c(std::move(api), {"PAPI_TOT_CYC", "perf::TASK-CLOCK"});
  const bool counting = c.setup();
  std::array<int64_t, 2> v{};
  c.frame_begin();
  volatile double x = 0;
  for (int i = 0; i < 100000; ++i) x = x + i;
  c.frame_end(v);
  if (counting) {
    EXPECT_TRUE(v[0] > 0 || v[1] > 0);
  } else {
    ASSERT_FALSE(c.warnings().empty());
    bool named = false;
    for (const auto& w : c.warnings())
      named = named || w.find("(-25)") != std::string::npos || w.find("(-7)") != std::string::npos ||
              w.find("(-17)") != std::string::npos || w.find("(-15)") != std::string::npos;
    EXPECT_TRUE(named) << c.warnings()[0];
    EXPECT_EQ(v[0], -1);
  }
}
