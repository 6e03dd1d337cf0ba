#include "runner/common/error.h"

#include <cstdio>
#include <cstdlib>

namespace slamperf {

void check_failed(const char* file, int line, const char* expr) {
  std::fprintf(stderr, "%s:%d: internal error: check '%s' failed\n", file, line, expr);
  std::abort();
}

}  // namespace slamperf
