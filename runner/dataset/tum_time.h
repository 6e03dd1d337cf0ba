// Exact conversion of int64 nanoseconds to the "seconds with 9 decimals" of TUM text files.
#pragma once

#include <cstdint>
#include <string>

namespace slamperf::dataset {

// 1305031102175304000 -> "1305031102.175304000"; -1 -> "-0.000000001". Integer arithmetic
// only, so no timestamp is ever rounded.
std::string format_tum_seconds(int64_t t_ns);

}  // namespace slamperf::dataset
