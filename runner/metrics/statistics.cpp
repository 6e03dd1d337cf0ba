#include "runner/metrics/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace slamperf::metrics {

Statistics compute_statistics(std::span<const double> errors) {
  if (errors.empty()) throw std::invalid_argument("statistics of an empty error array");
  Statistics s;
  s.n = errors.size();
  const double n = static_cast<double>(s.n);
  double sum = 0, sse = 0;
  s.min = s.max = errors[0];
  for (double e : errors) {
    sum += e;
    sse += e * e;
    s.min = std::min(s.min, e);
    s.max = std::max(s.max, e);
  }
  s.sse = sse;
  s.mean = sum / n;
  s.rmse = std::sqrt(sse / n);
  // Population variance from deviations (two-pass, as numpy: no cancellation).
  double squared_deviations = 0;
  for (double e : errors) squared_deviations += (e - s.mean) * (e - s.mean);
  s.stddev = std::sqrt(squared_deviations / n);
  std::vector<double> sorted(errors.begin(), errors.end());
  const std::size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + mid, sorted.end());
  s.median = sorted[mid];
  if (sorted.size() % 2 == 0) {
    const double lower = *std::max_element(sorted.begin(), sorted.begin() + mid);
    s.median = (lower + s.median) / 2;  // numpy: mean of the two middle values
  }
  return s;
}

nlohmann::json to_json(const Statistics& stats) {
  return {{"rmse", stats.rmse}, {"mean", stats.mean},     {"median", stats.median},
          {"std", stats.stddev}, {"min", stats.min},      {"max", stats.max}};
}

}  // namespace slamperf::metrics
