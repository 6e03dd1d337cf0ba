// Which dataset frames the frame loop delivers, in which order: every frame of the selected
// sensors, in container order, inside the window [--start K, K + --frames N) of primary-sensor
// frames. Computed once before the loop, so the loop itself only walks an array.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "runner/dataset/container.h"

namespace slamperf::run {

struct Delivery {
  uint32_t entry = 0;            // index into the container's frame list
  uint16_t sensor_id = 0;
  bool primary = false;
  int64_t frame = 0;             // index of the latest primary frame delivered (K before it)
  int64_t timestamp_ns = 0;
  int64_t next_same_sensor_ns = INT64_MAX;  // for realtime skipping
};

struct FrameSchedule {
  std::vector<Delivery> items;
  int64_t primary_in_window = 0;
  int64_t primary_total = 0;
};

// Throws UserError when --start is past the last primary frame.
FrameSchedule build_schedule(const dataset::Container& container,
                             const std::vector<uint16_t>& sensor_ids, uint16_t primary,
                             int64_t start, std::optional<int64_t> frames);

}  // namespace slamperf::run
