// Allocator interposition for the `slamperf` executable (SLAMBench's sb_malloc, without its
// std::map): the executable's malloc family and operator new/delete take precedence over
// libc's for every library, plugins included, forward to glibc's __libc_* entry points and
// count bytes with malloc_usable_size. Not built under sanitizers (they own malloc).
#include <malloc.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "runner/run/heap_counters.h"

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* ptr, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* ptr);
}

namespace heap = slamperf::run::heap;

namespace {
inline void* counted(void* p) {
  if (p) heap::on_alloc(static_cast<int64_t>(malloc_usable_size(p)));
  return p;
}
inline void uncount(void* p) {
  if (p) heap::on_free(static_cast<int64_t>(malloc_usable_size(p)));
}
struct MarkAvailable {
  MarkAvailable() { heap::mark_tracking_available(); }
} mark_available;
}  // namespace

extern "C" {

void* malloc(size_t size) { return counted(__libc_malloc(size)); }

void free(void* ptr) {
  uncount(ptr);
  __libc_free(ptr);
}

void* calloc(size_t n, size_t size) { return counted(__libc_calloc(n, size)); }

void* realloc(void* ptr, size_t size) {
  size_t old = ptr ? malloc_usable_size(ptr) : 0;
  void* p = __libc_realloc(ptr, size);
  if (p) {
    if (ptr) heap::on_free(static_cast<int64_t>(old));
    heap::on_alloc(static_cast<int64_t>(malloc_usable_size(p)));
  } else if (ptr && size == 0) {
    heap::on_free(static_cast<int64_t>(old));  // realloc(p, 0) freed p
  }
  return p;
}

void* memalign(size_t alignment, size_t size) { return counted(__libc_memalign(alignment, size)); }

int posix_memalign(void** out, size_t alignment, size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = counted(__libc_memalign(alignment, size));
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}

void* aligned_alloc(size_t alignment, size_t size) {
  return counted(__libc_memalign(alignment, size));
}

void* valloc(size_t size) { return counted(__libc_memalign(4096, size)); }

}  // extern "C"

// operator new/delete: replaced here too, so libraries built with their own operator new
// (or a libstdc++ that bypasses malloc's PLT) are counted the same way.
namespace {
void* new_impl(size_t size) {
  if (size == 0) size = 1;
  while (true) {
    if (void* p = malloc(size)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}
void* new_aligned_impl(size_t size, std::align_val_t al) {
  if (size == 0) size = 1;
  size_t a = static_cast<size_t>(al);
  if (a < sizeof(void*)) a = sizeof(void*);
  while (true) {
    if (void* p = counted(__libc_memalign(a, size))) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}
}  // namespace

void* operator new(size_t size) { return new_impl(size); }
void* operator new[](size_t size) { return new_impl(size); }
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  try { return new_impl(size); } catch (...) { return nullptr; }
}
void* operator new[](size_t size, const std::nothrow_t&) noexcept {
  try { return new_impl(size); } catch (...) { return nullptr; }
}
void* operator new(size_t size, std::align_val_t al) { return new_aligned_impl(size, al); }
void* operator new[](size_t size, std::align_val_t al) { return new_aligned_impl(size, al); }
void* operator new(size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try { return new_aligned_impl(size, al); } catch (...) { return nullptr; }
}
void* operator new[](size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try { return new_aligned_impl(size, al); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, size_t) noexcept { free(p); }
void operator delete[](void* p, size_t) noexcept { free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, size_t, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { free(p); }
