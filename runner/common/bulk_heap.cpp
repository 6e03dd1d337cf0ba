#include "runner/common/bulk_heap.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace slamperf {

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
void reserve_bulk_heap(std::size_t bytes) {
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  // glibc refuses an mmap threshold above HEAP_MAX_SIZE / 2: 32 MiB for 64-bit, 16 for 32-bit.
  constexpr std::size_t kMaxMmapThreshold = std::size_t{4} * 1024 * 1024 * sizeof(long);
  bytes = std::min((bytes + kHugePage - 1) / kHugePage * kHugePage, kMaxMmapThreshold - kHugePage);
  if (bytes < 2 * kHugePage) return;  // small inputs: the defaults serve them well
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(bytes + kHugePage));
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(2 * bytes));
  mallopt(M_TOP_PAD, static_cast<int>(kHugePage));
  // One block over the whole region makes the heap that large; freed, it stays as the heap's
  // free top, which later allocations split. Its untouched pages cost nothing until used.
  void* block = std::malloc(bytes);
  if (!block) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(block) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(block) + bytes) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // EINVAL without THP
  std::free(block);
}
#else
void reserve_bulk_heap(std::size_t) {}
#endif

}  // namespace slamperf
