#include "runner/run/heap_counters.h"

namespace slamperf::run::heap {
namespace {
Counters g_counters;
bool g_available = false;
// Initial-exec TLS of the executable: reading it never allocates, so it is safe in malloc.
thread_local bool t_runner_scope = false;
}  // namespace

Counters& counters() { return g_counters; }
bool tracking_available() { return g_available; }
void mark_tracking_available() { g_available = true; }
bool in_runner_scope() { return t_runner_scope; }
void set_runner_scope(bool on) { t_runner_scope = on; }

}  // namespace slamperf::run::heap
