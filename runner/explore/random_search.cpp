#include <cmath>
#include <random>

#include "runner/explore/optimizer.h"

namespace slamperf::explore {

void run_random_search(const OptimizerSetup& setup, const EvaluateBatch& evaluate) {
  std::mt19937_64 engine(setup.seed);
  // 53 random bits: the same uniform double from the same seed with any standard library.
  auto uniform = [&] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  for (;;) {
    std::vector<std::vector<double>> xs(setup.batch);
    for (auto& x : xs)
      for (const auto& d : setup.dimensions) {
        if (d.integer)
          x.push_back(std::min(d.upper, d.lower + std::floor(uniform() * (d.upper - d.lower + 1))));
        else
          x.push_back(d.lower + uniform() * (d.upper - d.lower));
      }
    std::vector<Fitness> fs;
    if (!evaluate(xs, fs)) return;
  }
}

}  // namespace slamperf::explore
