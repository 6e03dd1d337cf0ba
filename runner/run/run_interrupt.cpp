#include "runner/run/run_interrupt.h"

#include <signal.h>
#include <string.h>

#include <atomic>

namespace slamperf::run {
namespace {

std::atomic<int> g_signal{0};
std::atomic<int> g_count{0};
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[3];
struct sigaction g_previous_pipe;

void on_stop_signal(int sig) {
  g_count.fetch_add(1);
  int expected = 0;
  g_signal.compare_exchange_strong(expected, sig);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_signal.store(0);
  g_count.store(0);
  struct sigaction sa{};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  for (int i = 0; i < 3; ++i) sigaction(kStopSignals[i], &sa, &g_previous[i]);
  struct sigaction ignore{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &g_previous_pipe);
}

InterruptGuard::~InterruptGuard() {
  for (int i = 0; i < 3; ++i) sigaction(kStopSignals[i], &g_previous[i], nullptr);
  sigaction(SIGPIPE, &g_previous_pipe, nullptr);
}

int interrupt_signal() { return g_signal.load(); }
int interrupt_count() { return g_count.load(); }

bool is_stop_signal(int sig) {
  for (int s : kStopSignals)
    if (s == sig) return true;
  return false;
}

std::string signal_name(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

void reset_interrupt_handlers_in_child() {
  struct sigaction sa{};
  sigemptyset(&sa.sa_mask);
  for (int sig : kStopSignals) {
    sa.sa_handler = sig == SIGTERM ? SIG_DFL : SIG_IGN;
    sigaction(sig, &sa, nullptr);
  }
}

}  // namespace slamperf::run
