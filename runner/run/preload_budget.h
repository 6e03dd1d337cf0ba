// --preload decodes every frame of the window into memory before the run. A forged or simply
// too large container could ask for more than the machine has: the allocation would then fail
// inside the algorithm's child (reported as if the algorithm ran out of memory) or wake the
// OOM killer. The runner checks the decoded size against the available memory first.
#pragma once

#include <cstdint>
#include <string>

#include "runner/dataset/container.h"
#include "runner/run/frame_schedule.h"

namespace slamperf::run {

// Bytes --preload holds for `schedule`: every delivered payload, decoded.
uint64_t preload_bytes(const dataset::Container& container, const FrameSchedule& schedule);

// Memory a new allocation can get now without swapping: MemAvailable of /proc/meminfo, else
// free + buffer RAM (sysinfo); never more than the address space can hold.
uint64_t available_memory_bytes();

// Throws UserError naming the container, the algorithm and both sizes when preloading
// `schedule` needs more than available_memory_bytes().
void check_preload_fits(const dataset::Container& container, const FrameSchedule& schedule,
                        const std::string& alias);

}  // namespace slamperf::run
