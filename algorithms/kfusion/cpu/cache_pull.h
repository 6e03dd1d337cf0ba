// Reading a buffer once, a load per cache line, so that a loop about to read it at random finds
// it in this core's caches (kfusion-cpp's integration, whose depth gathers read the whole image).
// Where other threads wrote the buffer, its lines sit in their cores' caches, and a line moving
// between cores can be slow: on this project's 2-vCPU VM one takes about 200 ns (a ping-pong of
// one line, 430 ns a round trip). Gathers wait on such lines a few at a time; an in-order read
// of every line lets the core's prefetchers keep many in flight.
#pragma once

#include <cstddef>

namespace slamperf::kfusion {

constexpr size_t kCacheLineBytes = 64;  // x86-64 and the boards' Cortex-A cores

inline void pull_into_cache(const void* data, size_t bytes) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  unsigned char seen = 0;
  for (size_t i = 0; i < bytes; i += kCacheLineBytes) seen ^= p[i];
  volatile unsigned char sink = seen;  // the loads must happen
  (void)sink;
}

}  // namespace slamperf::kfusion
