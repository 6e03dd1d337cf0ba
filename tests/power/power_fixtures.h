// Shared helpers of the power and boards tests: fixture trees (copied, since readers write
// `enable`) and an analytic sensor model.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <vector>

#include "power/attribution/energy_curve.h"

namespace slamperf::test {

inline std::filesystem::path source_dir() {
  const char* s = std::getenv("SLAMPERF_SOURCE_DIR");
  return s ? s : ".";
}

inline std::filesystem::path fixture(const std::string& name) {
  return source_dir() / "boards" / "fixtures" / name;
}

// A private copy of boards/fixtures/<name> under `dir`.
inline std::filesystem::path copy_fixture(const std::string& name, const std::filesystem::path& dir) {
  const auto to = dir / name;
  std::filesystem::copy(fixture(name), to, std::filesystem::copy_options::recursive);
  return to;
}

inline int64_t ns(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e9)); }

// An averaging sensor (INA231/INA3221): each value is the mean of the true power over its
// conversion window [kT, (k+1)T] and is published at (k+1)T. The sampler reads every `read_s`,
// half a read period off the window grid (as a free-running sampler would be).
inline std::vector<power::Sample> averaging_sensor(const std::function<double(double)>& energy_until,
                                                   double period_s, double read_s, double until_s) {
  std::vector<power::Sample> out;
  for (double t = read_s / 2; t < until_s; t += read_s) {
    const double k = std::floor(t / period_s + 1e-12);  // windows completed by t
    const double a = (k - 1) * period_s, b = k * period_s;
    out.push_back({ns(t), (energy_until(b) - energy_until(a)) / period_s});
  }
  return out;
}

}  // namespace slamperf::test
