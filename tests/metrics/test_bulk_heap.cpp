// reserve_bulk_heap: large blocks come from the reserved heap and their memory is kept for the
// next one, instead of a mapping of their own that is returned on free (and faulted in again).
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>

#include "runner/common/bulk_heap.h"

namespace {

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
TEST(BulkHeap, LargeBlocksComeFromTheHeapAndItsMemoryIsKept) {
  slamperf::reserve_bulk_heap(std::size_t{12} << 20);
  const struct mallinfo2 reserved = mallinfo2();
  EXPECT_GE(reserved.arena, std::size_t{12} << 20);
  for (int round = 0; round < 3; ++round) {
    void* block = std::malloc(std::size_t{6} << 20);  // far above glibc's default 128 KiB threshold
    ASSERT_NE(block, nullptr);
    EXPECT_EQ(mallinfo2().hblks, reserved.hblks) << "the block got a mapping of its own";
    std::free(block);
    EXPECT_GE(mallinfo2().arena, reserved.arena) << "the heap was trimmed after a free";
  }
}
#else
TEST(BulkHeap, LargeBlocksComeFromTheHeapAndItsMemoryIsKept) { GTEST_SKIP() << "not glibc's malloc"; }
#endif

}  // namespace
