// A heap prepared for a command that reads whole files and computes on them in one pass
// (`slamperf eval`): such a process spends more time in first-touch page faults than in its
// arithmetic, most of all on virtual machines and small boards, where one fault costs
// microseconds. Large blocks are taken from one heap region instead of mappings of their own
// (glibc returns those on free, so the next block faults all its pages in again), freed memory
// is kept for reuse, and the region is offered to the kernel for transparent huge pages (one
// fault per 2 MiB where THP is enabled, "always" or "madvise"; ignored where it is not).
#pragma once

#include <cstddef>

namespace slamperf {

// Grows the heap by about `bytes` in one step. A no-op outside glibc and under sanitizers
// (which own malloc).
void reserve_bulk_heap(std::size_t bytes);

}  // namespace slamperf
