// Stopping a long command early (Ctrl-C, `kill`, a dropped ssh session): SIGINT/SIGTERM/SIGHUP
// only set a flag that the command polls. `slamperf run`'s supervisor then stops the running
// child, keeps every frame it measured, marks the algorithm "interrupted", skips the rest and
// completes the result files; `slamperf remote` stops the run on the board and pulls what was
// measured. SIGPIPE is ignored so that a vanished terminal or ssh channel cannot kill the
// command while it writes progress.
#pragma once

#include <string>

namespace slamperf::run {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers (without SA_RESTART: poll() wakes up)
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// The signal that asked the run to stop, or 0.
int interrupt_signal();
// How many stop signals arrived since the guard was installed (a second Ctrl-C insists).
int interrupt_count();

// "SIGINT" for SIGINT.
std::string signal_name(int sig);

// In a forked algorithm child: default dispositions again, so the parent's stop (SIGTERM) and a
// terminal's Ctrl-C end it at once.
void reset_interrupt_handlers_in_child();

}  // namespace slamperf::run
