// PluginHost's table of concurrent phase tickets: tickets from any thread, stale tickets,
// a full table, collection by the runner thread.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "runner/run/param_store.h"
#include "runner/run/plugin_host.h"

using namespace slamperf::run;

namespace {

struct HostFixture : ::testing::Test {
  void SetUp() override {
    host.set_stage(PluginHost::Stage::Init);
    phase = h()->add_phase(h(), "mapping");
    ASSERT_EQ(phase, 0);
    host.set_stage(PluginHost::Stage::Running);
  }
  const slamperf_host* h() const { return host.raw(); }
  size_t drain() { return host.drain_concurrent(out); }

  ParamStore params;
  PluginHost host{params, true, "/tmp", nullptr};
  std::vector<ConcurrentPhaseWire> out = std::vector<ConcurrentPhaseWire>(PluginHost::kMaxOpenTickets);
  int32_t phase = -1;
};

}  // namespace

TEST_F(HostFixture, TicketsBelongToTheFrameTheyBeganIn) {
  EXPECT_EQ(h()->concurrent_phase_begin(h(), phase), -1) << "outside a frame";
  host.begin_frame(7);
  const int32_t t = h()->concurrent_phase_begin(h(), phase);
  host.end_frame();
  ASSERT_GE(t, 0);
  EXPECT_EQ(drain(), 0u) << "still open";
  EXPECT_EQ(host.open_tickets(), 1u);
  std::thread([&] { h()->concurrent_phase_end(h(), t); }).join();
  ASSERT_EQ(drain(), 1u);
  EXPECT_EQ(out[0].frame, 7);
  EXPECT_EQ(out[0].phase, phase);
  EXPECT_GE(out[0].ns, 0);
  EXPECT_EQ(host.open_tickets(), 0u);
  EXPECT_TRUE(host.ran_concurrently(0));
  EXPECT_EQ(host.misuse_count(), 1u) << "the begin outside a frame";
}

TEST_F(HostFixture, AStaleTicketNeverEndsTheWorkOfAReusedSlot) {
  host.begin_frame(0);
  std::vector<int32_t> first;
  for (size_t i = 0; i < PluginHost::kMaxOpenTickets; ++i) first.push_back(h()->concurrent_phase_begin(h(), phase));
  EXPECT_EQ(h()->concurrent_phase_begin(h(), phase), -1) << "table full";
  for (int32_t t : first) h()->concurrent_phase_end(h(), t);
  EXPECT_EQ(drain(), PluginHost::kMaxOpenTickets);
  // Every slot is reused by a new ticket; the old ones must not end them.
  std::vector<int32_t> second;
  for (size_t i = 0; i < PluginHost::kMaxOpenTickets; ++i) second.push_back(h()->concurrent_phase_begin(h(), phase));
  host.end_frame();
  for (int32_t t : second) ASSERT_GE(t, 0);
  for (int32_t t : first) h()->concurrent_phase_end(h(), t);
  EXPECT_EQ(drain(), 0u);
  EXPECT_EQ(host.concurrent_ticket_misuse_count(), PluginHost::kMaxOpenTickets);
  EXPECT_EQ(host.open_tickets(), PluginHost::kMaxOpenTickets);
}

TEST_F(HostFixture, TicketsEndFromManyThreadsAtOnce) {
  host.begin_frame(3);
  std::vector<int32_t> tickets;
  for (size_t i = 0; i < PluginHost::kMaxOpenTickets; ++i) tickets.push_back(h()->concurrent_phase_begin(h(), phase));
  host.end_frame();
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      // Each thread tries every ticket: exactly one end per ticket wins, the rest are misuse.
      for (size_t i = 0; i < tickets.size(); ++i) h()->concurrent_phase_end(h(), tickets[(i + 64 * k) % tickets.size()]);
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(drain(), PluginHost::kMaxOpenTickets);
  EXPECT_EQ(host.concurrent_ticket_misuse_count(), 3 * PluginHost::kMaxOpenTickets);
  EXPECT_EQ(host.open_tickets(), 0u);
}

TEST_F(HostFixture, StartMovesTheBeginningToWhenTheWorkIsTaken) {
  host.begin_frame(2);
  const int32_t t = h()->concurrent_phase_begin(h(), phase);
  host.end_frame();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // queued
  std::thread([&] {
    h()->concurrent_phase_start(h(), t);
    h()->concurrent_phase_end(h(), t);
  }).join();
  ASSERT_EQ(drain(), 1u);
  EXPECT_LT(out[0].ns, 50'000'000) << "the time queued is not counted";
  h()->concurrent_phase_start(h(), t);  // after its end
  h()->concurrent_phase_start(h(), -5);
  EXPECT_EQ(host.concurrent_ticket_misuse_count(), 2u);
}

TEST_F(HostFixture, AnEndRacingAStartOnAnotherThreadStillEndsTheWork) {
  host.begin_frame(1);
  std::vector<int32_t> tickets;
  for (size_t i = 0; i < PluginHost::kMaxOpenTickets; ++i) tickets.push_back(h()->concurrent_phase_begin(h(), phase));
  host.end_frame();
  // A start that loses the race to its end is misuse; the end itself always wins.
  std::thread starter([&] {
    for (int32_t t : tickets) h()->concurrent_phase_start(h(), t);
  });
  std::thread ender([&] {
    for (int32_t t : tickets) h()->concurrent_phase_end(h(), t);
  });
  starter.join();
  ender.join();
  EXPECT_EQ(drain(), PluginHost::kMaxOpenTickets);
  EXPECT_LE(host.concurrent_ticket_misuse_count(), PluginHost::kMaxOpenTickets);
  EXPECT_EQ(host.open_tickets(), 0u);
}
