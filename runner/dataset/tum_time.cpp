#include "runner/dataset/tum_time.h"

#include <cstdio>

namespace slamperf::dataset {

std::string format_tum_seconds(int64_t t_ns) {
  // Magnitude as unsigned so INT64_MIN does not overflow.
  const bool negative = t_ns < 0;
  const uint64_t magnitude = negative ? ~static_cast<uint64_t>(t_ns) + 1 : static_cast<uint64_t>(t_ns);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%llu.%09llu", negative ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1000000000u),
                static_cast<unsigned long long>(magnitude % 1000000000u));
  return buf;
}

}  // namespace slamperf::dataset
