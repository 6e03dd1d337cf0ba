// Cluster selection from hwloc topologies (XU3 4+4 with CPU kinds; TX2 with one kind, where the
// board profile decides) and --pin parsing.
#include <gtest/gtest.h>

#include "power/pinning/cpu_topology.h"
#include "runner/common/error.h"
#include "tests/power/power_fixtures.h"

using namespace slamperf::power;

namespace {

CpuTopology topology(const std::string& name) {
  return CpuTopology::load_xml(slamperf::test::fixture("topology") / (name + ".xml"));
}

const std::vector<std::pair<std::string, std::vector<int>>> kXu3 = {{"little", {0, 1, 2, 3}}, {"big", {4, 5, 6, 7}}};
const std::vector<std::pair<std::string, std::vector<int>>> kTx2 = {{"little", {0, 3, 4, 5}}, {"big", {1, 2}}};

}  // namespace

TEST(Pinning, Xu3BigAndLittleComeFromHwlocCpuKinds) {
  auto t = topology("odroid-xu3");
  ASSERT_EQ(t.kinds().size(), 2u);
  auto big = choose_cpus(t, parse_pin("big"), {}, "odroid-xu3");
  EXPECT_EQ(big.cpus, (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(big.others, (std::vector<int>{0, 1, 2, 3}));  // where the sampler goes
  EXPECT_NE(big.source.find("hwloc cpukind 1"), std::string::npos) << big.source;
  EXPECT_NE(big.source.find("FrequencyMaxMHz=2000"), std::string::npos) << big.source;
  auto little = choose_cpus(t, parse_pin("little"), kXu3, "odroid-xu3");
  EXPECT_EQ(little.cpus, (std::vector<int>{0, 1, 2, 3}));
  auto all = choose_cpus(t, parse_pin("all"), kXu3, "odroid-xu3");
  EXPECT_EQ(all.cpus.size(), 8u);
  EXPECT_TRUE(all.others.empty());
  auto list = choose_cpus(t, parse_pin("cpus:1,5-6"), kXu3, "odroid-xu3");
  EXPECT_EQ(list.cpus, (std::vector<int>{1, 5, 6}));
  // Binding against a loaded XML topology succeeds without touching this machine's affinity.
  EXPECT_EQ(t.bind_process(big.cpus), "");
}

TEST(Pinning, Tx2WithOneCpuKindFallsBackToTheBoardProfile) {
  auto t = topology("jetson-tx2");
  EXPECT_EQ(t.kinds().size(), 1u);  // Denver2 and A57 share their max frequency
  auto big = choose_cpus(t, parse_pin("big"), kTx2, "jetson-tx2");
  EXPECT_EQ(big.cpus, (std::vector<int>{1, 2}));
  EXPECT_EQ(big.others, (std::vector<int>{0, 3, 4, 5}));
  EXPECT_NE(big.source.find("board profile jetson-tx2 cluster 'big'"), std::string::npos) << big.source;
}

TEST(Pinning, ImpossibleRequestsAreClearErrors) {
  auto t = topology("jetson-tx2");
  try {
    choose_cpus(t, parse_pin("big"), {{"a57", {0, 1, 2, 3}}}, "jetson-nano");
    FAIL();
  } catch (const slamperf::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("declares no 'big' cluster (clusters: a57)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(choose_cpus(t, parse_pin("cpus:9"), kTx2, "jetson-tx2"), slamperf::UserError);
  EXPECT_THROW(parse_pin("medium"), slamperf::UsageError);
  EXPECT_THROW(parse_pin("cpus:"), slamperf::UsageError);
  EXPECT_THROW(parse_pin("cpus:3-1"), slamperf::UsageError);
  EXPECT_THROW(parse_pin("cpus:1,x"), slamperf::UsageError);
}

TEST(Pinning, ThisMachineBindsForReal) {
  auto t = CpuTopology::load_system();
  const auto all = t.all_cpus();
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(t.bind_process({all.back()}), "");
  EXPECT_EQ(t.current_binding(), (std::vector<int>{all.back()}));
  EXPECT_EQ(t.bind_process(all), "");
}
