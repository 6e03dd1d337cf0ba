#include "runner/run/parent_death.h"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace slamperf::run {

void end_with_parent(pid_t parent) {
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0)
    std::fprintf(stderr, "slamperf run: cannot tie the algorithm process to the runner (prctl: %s); "
                         "it stops only when its result pipe breaks\n", std::strerror(errno));
  if (getppid() != parent) _exit(kParentGoneExitStatus);
}

}  // namespace slamperf::run
