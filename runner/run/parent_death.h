// An algorithm's child process must not outlive the runner: when `slamperf run` is SIGKILLed
// (or crashes) nobody reads its results any more and the frame-timeout watchdog, which lives
// in the parent, is gone too, so a hanging or spinning plugin would stay forever.
#pragma once

#include <sys/types.h>

namespace slamperf::run {

// Call first thing in a forked child, with the parent's pid read before fork(). Asks the
// kernel to SIGKILL this process when the parent dies (PR_SET_PDEATHSIG), then ends it at
// once if the parent already died between fork() and the request (the child was reparented
// then, and the request would never fire).
void end_with_parent(pid_t parent);

// Exit status of a child that stopped because the runner is gone (its result pipe broke).
inline constexpr int kParentGoneExitStatus = 125;

}  // namespace slamperf::run
