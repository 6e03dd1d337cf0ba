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

// SIGINT, SIGTERM or SIGHUP: the signals that stop a run.
bool is_stop_signal(int sig);

// "SIGINT" for SIGINT.
std::string signal_name(int sig);

// In a forked algorithm child: SIGTERM ends it at once again (the parent's stop), while SIGINT
// and SIGHUP are ignored. Those come from a terminal's Ctrl-C or a dropped session, which signal
// the whole process group: the parent, which gets them too, then stops the child with SIGTERM
// and records it as interrupted, whichever process the kernel signals first.
void reset_interrupt_handlers_in_child();

}  // namespace slamperf::run
