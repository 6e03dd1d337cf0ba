// The machine a run happened on, for manifest.json: CPU model and count, kernel, memory,
// frequency governors (grouped), hostname.
#pragma once

#include <nlohmann/json.hpp>

namespace slamperf::run {

nlohmann::json host_info();

}  // namespace slamperf::run
