// Unit tests of the explorer's parts: the search space, the CSV fields, the Pareto front and
// the hypervolume.
#include <gtest/gtest.h>

#include <cmath>

#include "runner/common/error.h"
#include "runner/explore/pareto_front.h"
#include "runner/explore/search_space.h"
#include "runner/explore/trials_table.h"

using namespace slamperf;
using namespace slamperf::explore;

namespace {

run::ParamStore store() {
  run::ParamStore s;
  std::string error;
  auto declare = [&](slamperf_param_decl d) { EXPECT_TRUE(s.declare(d, error)) << error; };
  slamperf_param_decl d{};
  d.struct_size = sizeof d;
  d.type = SLAMPERF_PARAM_INT, d.name = "count", d.description = "", d.default_value = "5", d.has_range = 1,
  d.min = 1, d.max = 10;
  declare(d);
  d.type = SLAMPERF_PARAM_DOUBLE, d.name = "mu", d.default_value = "0.1", d.min = 0.001, d.max = 1;
  declare(d);
  d = slamperf_param_decl{};
  d.struct_size = sizeof d;
  d.type = SLAMPERF_PARAM_STRING, d.name = "method", d.description = "", d.default_value = "b", d.choices = "a|b|c";
  declare(d);
  d = slamperf_param_decl{};
  d.struct_size = sizeof d;
  d.type = SLAMPERF_PARAM_INT_VECTOR, d.name = "levels", d.description = "", d.default_value = "10,5,4",
  d.has_range = 1, d.min = 0, d.max = 20, d.vector_length = 3;
  declare(d);
  d = slamperf_param_decl{};
  d.struct_size = sizeof d;
  d.type = SLAMPERF_PARAM_STRING, d.name = "label", d.description = "", d.default_value = "x";
  declare(d);
  return s;
}

TEST(ExploreSpace, DefaultsToEveryRangeAndChoiceList) {
  auto space = SearchSpace::build(store(), {}, {});
  ASSERT_EQ(space.params().size(), 4u);  // label has neither
  EXPECT_EQ(space.dimensions().size(), 6u);  // levels gives three
  auto fixed = SearchSpace::build(store(), {}, {"mu"});
  EXPECT_EQ(fixed.params().size(), 3u);
}

TEST(ExploreSpace, DecodesEveryKindOfDimension) {
  auto space = SearchSpace::build(store(), {"count=2:8", "mu=0.001:1:log", "method=a|c", "levels=1:9"}, {});
  const auto& d = space.dimensions();
  ASSERT_EQ(d.size(), 6u);
  EXPECT_TRUE(d[0].integer);
  EXPECT_NEAR(d[1].lower, std::log(0.001), 1e-12);
  EXPECT_EQ(d[2].upper, 1);
  auto v = space.decode({7.6, std::log(0.01), 1, 1.2, 9, 30});
  EXPECT_EQ(v["count"], "8");
  EXPECT_EQ(v["mu"], "0.01");
  EXPECT_EQ(v["method"], "c");
  EXPECT_EQ(v["levels"], "1,9,9");  // clamped into the box
  auto x = space.encode({{"count", "5"}, {"mu", "0.1"}, {"method", "c"}, {"levels", "3,4,5"}});
  EXPECT_EQ(space.decode(x)["levels"], "3,4,5");
  EXPECT_EQ(space.decode(x)["mu"], "0.1");
}

TEST(ExploreSpace, RefusesBadSpecs) {
  EXPECT_THROW(SearchSpace::build(store(), {"count=3:2"}, {}), UsageError);
  EXPECT_THROW(SearchSpace::build(store(), {"count=1.5:3"}, {}), UsageError);
  EXPECT_THROW(SearchSpace::build(store(), {"method=1:2"}, {}), UsageError);
  EXPECT_THROW(SearchSpace::build(store(), {"method=a|a"}, {}), UsageError);
  EXPECT_THROW(SearchSpace::build(store(), {"count=1:5", "count=2:3"}, {}), UsageError);
  EXPECT_THROW(SearchSpace::build(store(), {"mu=0.1:1:cubic"}, {}), UsageError);
}

TEST(ExploreCsv, QuotedFieldsRoundTrip) {
  const std::vector<std::string> fields = {"1", "a,b", "say \"hi\"", ""};
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + csv_field(fields[i]);
  EXPECT_EQ(split_csv_line(line, "t"), fields);
  EXPECT_THROW(split_csv_line("\"open", "t"), UserError);
}

TEST(ExploreFront, KeepsTheNonDominatedPoints) {
  const std::vector<std::vector<double>> points = {{1, 5}, {2, 2}, {3, 3}, {5, 1}, {2, 2}};
  EXPECT_EQ(non_dominated(points), (std::vector<size_t>{0, 1, 3, 4}));
}

TEST(ExploreFront, HypervolumeOfNormalisedPoints) {
  // Normalised: (0, 1) and (1, 0) up to (1.1, 1.1): two 1.1 x 0.1 strips.
  Normalisation n{{0, 0}, {2, 4}};
  EXPECT_NEAR(hypervolume({{0, 4}, {2, 0}}, n), 2 * 1.1 * 0.1 - 0.01, 1e-12);
  // Adding (0.5, 0.5) normalised adds its box beyond the strips.
  EXPECT_NEAR(hypervolume({{0, 4}, {2, 0}, {1, 2}}, n), 0.21 + 0.5 * 0.5, 1e-12);
}

}  // namespace
