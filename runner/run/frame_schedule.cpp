#include "runner/run/frame_schedule.h"

#include <algorithm>

#include "runner/common/error.h"

namespace slamperf::run {

FrameSchedule build_schedule(const dataset::Container& c, const std::vector<uint16_t>& sensor_ids,
                             uint16_t primary, int64_t start, std::optional<int64_t> frames) {
  FrameSchedule schedule;
  auto primaries = c.frames_of(primary);
  schedule.primary_total = static_cast<int64_t>(primaries.size());
  if (start >= schedule.primary_total)
    throw UserError("--start " + std::to_string(start) + " is past the last frame: '" +
                    c.path().string() + "' has " + std::to_string(schedule.primary_total) +
                    " frames of sensor '" + c.sensors()[primary].name + "'");
  int64_t end = frames ? std::min(schedule.primary_total, start + *frames) : schedule.primary_total;
  schedule.primary_in_window = end - start;
  // Other sensors' measurements before frame 0 are delivered too; after --start K only those
  // from frame K's timestamp on.
  int64_t begin_ns = start == 0 ? INT64_MIN : c.frame(primaries[start]).timestamp_ns;
  int64_t end_ns = end < schedule.primary_total ? c.frame(primaries[end]).timestamp_ns : INT64_MAX;
  uint32_t first_primary = primaries[start];
  uint32_t stop_primary = end < schedule.primary_total ? primaries[end] : UINT32_MAX;

  int64_t frame = start - 1;
  std::vector<size_t> last_of_sensor(c.sensors().size(), SIZE_MAX);
  for (size_t i = 0; i < c.frame_count(); ++i) {
    const auto& e = c.frame(i);
    if (std::find(sensor_ids.begin(), sensor_ids.end(), e.sensor_id) == sensor_ids.end()) continue;
    bool is_primary = e.sensor_id == primary;
    if (is_primary ? (i < first_primary || i >= stop_primary)
                   : (e.timestamp_ns < begin_ns || e.timestamp_ns >= end_ns))
      continue;
    if (is_primary) ++frame;
    Delivery d;
    d.entry = static_cast<uint32_t>(i);
    d.sensor_id = e.sensor_id;
    d.primary = is_primary;
    d.frame = std::max(frame, start);
    d.timestamp_ns = e.timestamp_ns;
    size_t& last = last_of_sensor[e.sensor_id];
    if (last != SIZE_MAX) schedule.items[last].next_same_sensor_ns = e.timestamp_ns;
    last = schedule.items.size();
    schedule.items.push_back(d);
  }
  return schedule;
}

}  // namespace slamperf::run
