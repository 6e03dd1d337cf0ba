// Summary statistics of an error array, with numpy's conventions (as evo):
// population std (ddof = 0), median = mean of the two middle values for even n.
#pragma once
#include <cstddef>
#include <nlohmann/json.hpp>
#include <span>

namespace slamperf::metrics {

struct Statistics {
  std::size_t n = 0;
  double rmse = 0, mean = 0, median = 0, stddev = 0, min = 0, max = 0, sse = 0;
};

// Throws std::invalid_argument on an empty array (callers reject empty input earlier).
Statistics compute_statistics(std::span<const double> errors);

// {"rmse","mean","median","std","min","max"}
nlohmann::json to_json(const Statistics& stats);

}  // namespace slamperf::metrics
