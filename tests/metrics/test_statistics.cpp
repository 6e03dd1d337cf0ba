#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "runner/metrics/statistics.h"

namespace slamperf::metrics {
namespace {

TEST(Statistics, OddCountNumpyConventions) {
  const std::vector<double> e{3, 1, 2};
  const Statistics s = compute_statistics(e);
  EXPECT_EQ(s.n, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(14.0 / 3));
  EXPECT_DOUBLE_EQ(s.stddev, std::sqrt(2.0 / 3));  // population std (ddof = 0)
  EXPECT_DOUBLE_EQ(s.sse, 14.0);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 3.0);
}

TEST(Statistics, EvenCountMedianIsMeanOfMiddleValues) {
  const std::vector<double> e{4, 1, 10, 2};
  EXPECT_DOUBLE_EQ(compute_statistics(e).median, 3.0);
}

TEST(Statistics, SingleValue) {
  const std::vector<double> e{0.5};
  const Statistics s = compute_statistics(e);
  EXPECT_EQ(s.median, 0.5);
  EXPECT_EQ(s.stddev, 0.0);
  EXPECT_EQ(s.rmse, 0.5);
}

TEST(Statistics, EmptyIsAnError) {
  EXPECT_THROW(compute_statistics(std::vector<double>{}), std::invalid_argument);
}

TEST(Statistics, JsonKeys) {
  const std::vector<double> e{1, 2};
  const auto j = to_json(compute_statistics(e));
  for (const char* key : {"rmse", "mean", "median", "std", "min", "max"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.size(), 6u);
}

}  // namespace
}  // namespace slamperf::metrics
