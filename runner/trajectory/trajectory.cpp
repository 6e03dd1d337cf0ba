#include "runner/trajectory/trajectory.h"

namespace slamperf {

std::vector<double> stamps_seconds(const Trajectory& trajectory) {
  std::vector<double> seconds(trajectory.stamps_ns.size());
  for (std::size_t i = 0; i < seconds.size(); ++i) {
    const int64_t stamp = trajectory.stamps_ns[i];
    if (trajectory.stamp_kind == StampKind::FrameIndex) {
      seconds[i] = static_cast<double>(stamp);
    } else {
      // long double holds any int64 exactly; one rounding to double after the division.
      seconds[i] = static_cast<double>(static_cast<long double>(stamp) / 1e9L);
    }
  }
  return seconds;
}

}  // namespace slamperf
