#include "runner/run/preload_budget.h"

#include <sys/sysinfo.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "runner/common/error.h"

namespace slamperf::run {
namespace {

// "3.0 TiB (3298534883328 bytes)".
std::string describe_bytes(uint64_t bytes) {
  static const char* const kUnits[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB"};
  double value = static_cast<double>(bytes);
  size_t unit = 0;
  while (value >= 1024 && unit + 1 < std::size(kUnits)) {
    value /= 1024;
    ++unit;
  }
  char text[64];
  if (unit == 0)
    std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
  else
    std::snprintf(text, sizeof text, "%.1f %s (%llu bytes)", value, kUnits[unit], static_cast<unsigned long long>(bytes));
  return text;
}

// MemAvailable in bytes, or 0 when the kernel does not report it.
uint64_t meminfo_available() {
  std::ifstream in("/proc/meminfo");
  const std::string key = "MemAvailable:";
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return std::strtoull(line.c_str() + key.size(), nullptr, 10) * 1024;  // kB
  return 0;
}

}  // namespace

uint64_t preload_bytes(const dataset::Container& container, const FrameSchedule& schedule) {
  uint64_t total = 0;
  for (const Delivery& d : schedule.items) total += container.frame(d.entry).raw_size;  // each <= 1 GiB
  return total;
}

uint64_t available_memory_bytes() {
  uint64_t available = meminfo_available();
  if (available == 0) {
    struct sysinfo si {};
    if (sysinfo(&si) == 0)
      available = (static_cast<uint64_t>(si.freeram) + si.bufferram) * si.mem_unit;
  }
  return std::min<uint64_t>(available, std::numeric_limits<size_t>::max());
}

void check_preload_fits(const dataset::Container& container, const FrameSchedule& schedule,
                        const std::string& alias) {
  const uint64_t needed = preload_bytes(container, schedule);
  const uint64_t available = available_memory_bytes();
  if (needed <= available) return;
  throw UserError(container.path().string() + ": --preload needs " + describe_bytes(needed) + " to hold the " +
                  std::to_string(schedule.items.size()) + " decoded frames of '" + alias + "', but only " +
                  describe_bytes(available) + " of memory is available; run without --preload");
}

}  // namespace slamperf::run
