// Reading a run's summary.json in tests.
#pragma once
#include <nlohmann/json.hpp>

#include <string>

namespace slamperf::test {

// The block of one algorithm in summary.json's "algorithms", nullptr when it has none.
inline const nlohmann::json* summary_algorithm(const nlohmann::json& summary, const std::string& alias) {
  for (const auto& a : summary["algorithms"])
    if (a["alias"] == alias) return &a;
  return nullptr;
}

}  // namespace slamperf::test
