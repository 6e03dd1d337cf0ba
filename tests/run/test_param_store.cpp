// The typed parameter store: declarations, parsing, validation errors.
#include <gtest/gtest.h>

#include "runner/common/error.h"
#include "runner/run/param_store.h"

using slamperf::UsageError;
using slamperf::run::ParamStore;

namespace {

slamperf_param_decl decl(slamperf_param_type type, const char* name, const char* def,
                         const char* choices = nullptr) {
  slamperf_param_decl d{};
  d.struct_size = sizeof d;
  d.type = type;
  d.name = name;
  d.description = "test";
  d.default_value = def;
  d.choices = choices;
  return d;
}

ParamStore store_with_all() {
  ParamStore s;
  std::string err;
  EXPECT_TRUE(s.declare(decl(SLAMPERF_PARAM_BOOL, "flag", "false"), err)) << err;
  auto count = decl(SLAMPERF_PARAM_INT, "count", "5");
  count.has_range = 1;
  count.min = 1;
  count.max = 10;
  EXPECT_TRUE(s.declare(count, err)) << err;
  EXPECT_TRUE(s.declare(decl(SLAMPERF_PARAM_INT, "level", "2", "1|2|4|8"), err)) << err;
  auto ratio = decl(SLAMPERF_PARAM_FLOAT, "ratio", "0.5");
  ratio.has_range = 1;
  ratio.max = 1;
  EXPECT_TRUE(s.declare(ratio, err)) << err;
  EXPECT_TRUE(s.declare(decl(SLAMPERF_PARAM_STRING, "method", "fast", "fast|accurate"), err)) << err;
  auto pyramid = decl(SLAMPERF_PARAM_INT_VECTOR, "pyramid", "10,5,4");
  pyramid.vector_length = 3;
  EXPECT_TRUE(s.declare(pyramid, err)) << err;
  auto volume = decl(SLAMPERF_PARAM_DOUBLE_VECTOR, "volume", "8");
  volume.vector_length = 3;
  EXPECT_TRUE(s.declare(volume, err)) << err;
  EXPECT_TRUE(s.declare(decl(SLAMPERF_PARAM_STRING_VECTOR, "tags", "a,b"), err)) << err;
  return s;
}

std::string set_error(ParamStore& s, const std::string& name, const std::string& value) {
  try {
    s.set(name, value, "-p x." + name + "=" + value);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParamStore, DefaultsAreParsedAndBroadcast) {
  ParamStore s = store_with_all();
  EXPECT_EQ(s.find("count")->value.i, 5);
  EXPECT_DOUBLE_EQ(s.find("ratio")->value.d, 0.5);
  EXPECT_EQ(s.find("pyramid")->value.iv, (std::vector<int64_t>{10, 5, 4}));
  EXPECT_EQ(s.find("volume")->value.dv, (std::vector<double>{8, 8, 8}));
  EXPECT_EQ(s.find("tags")->value.sv, (std::vector<std::string>{"a", "b"}));
  auto j = s.values_json();
  EXPECT_EQ(j["flag"], false);
  EXPECT_EQ(j["method"], "fast");
  EXPECT_EQ(j["volume"], (std::vector<double>{8, 8, 8}));
}

TEST(ParamStore, UserValuesOfEveryType) {
  ParamStore s = store_with_all();
  s.set("flag", "true", "ctx");
  s.set("count", "10", "ctx");
  s.set("level", "8", "ctx");
  s.set("ratio", "1e-3", "ctx");
  s.set("method", "accurate", "ctx");
  s.set("pyramid", "1,2,3", "ctx");
  s.set("volume", "1.5,2,3", "ctx");
  s.set("tags", "x", "ctx");
  EXPECT_TRUE(s.find("flag")->value.b);
  EXPECT_EQ(s.find("count")->value.i, 10);
  EXPECT_EQ(s.find("level")->value.i, 8);
  EXPECT_DOUBLE_EQ(s.find("ratio")->value.d, 1e-3);
  EXPECT_EQ(s.find("method")->value.s, "accurate");
  EXPECT_EQ(s.find("pyramid")->value.iv, (std::vector<int64_t>{1, 2, 3}));
  EXPECT_EQ(s.find("volume")->value.dv, (std::vector<double>{1.5, 2, 3}));
  EXPECT_EQ(s.find("tags")->value.sv, (std::vector<std::string>{"x"}));
  EXPECT_TRUE(s.find("count")->user_given);
}

TEST(ParamStore, BadValuesAreRejectedWithTheReason) {
  ParamStore s = store_with_all();
  {
    EXPECT_NE(set_error(s, "flag", "yes").find("not a boolean"), std::string::npos);
    EXPECT_NE(set_error(s, "count", "3.5").find("not an integer"), std::string::npos);
    EXPECT_NE(set_error(s, "count", "12345678901234567890123").find("out of range for a 64-bit integer"),
              std::string::npos);
    EXPECT_NE(set_error(s, "count", "11").find("outside the range [1, 10]"), std::string::npos);
    EXPECT_NE(set_error(s, "level", "3").find("not one of 1|2|4|8"), std::string::npos);
    EXPECT_NE(set_error(s, "ratio", "1.5").find("outside the range"), std::string::npos);
    EXPECT_NE(set_error(s, "ratio", "nan").find("not a finite number"), std::string::npos);
    EXPECT_NE(set_error(s, "method", "slow").find("not one of fast|accurate"), std::string::npos);
    EXPECT_NE(set_error(s, "pyramid", "1,2").find("2 element(s), 3 expected"), std::string::npos);
    EXPECT_NE(set_error(s, "pyramid", "1,x,3").find("not an integer"), std::string::npos);
    EXPECT_NE(set_error(s, "nope", "1").find("unknown parameter 'nope'"), std::string::npos);
  }
  // The context names the option as given.
  EXPECT_NE(set_error(s, "count", "0").find("-p x.count=0"), std::string::npos);
  // Values stay at their defaults after rejected attempts.
  EXPECT_EQ(s.find("count")->value.i, 5);
}

TEST(ParamStore, SameParameterTwiceIsAnError) {
  ParamStore s = store_with_all();
  s.set("count", "3", "ctx");
  EXPECT_NE(set_error(s, "count", "4").find("given twice"), std::string::npos);
}

TEST(ParamStore, BadDeclarationsAreRefused) {
  ParamStore s;
  std::string err;
  EXPECT_TRUE(s.declare(decl(SLAMPERF_PARAM_INT, "n", "1"), err));
  EXPECT_FALSE(s.declare(decl(SLAMPERF_PARAM_INT, "n", "2"), err));
  EXPECT_NE(err.find("declared twice"), std::string::npos);
  EXPECT_FALSE(s.declare(decl(SLAMPERF_PARAM_INT, "Bad_Name", "2"), err));
  EXPECT_NE(err.find("[a-z0-9-]+"), std::string::npos);
  EXPECT_FALSE(s.declare(decl(SLAMPERF_PARAM_INT, "m", "x"), err));
  EXPECT_NE(err.find("default"), std::string::npos);
  auto bad_type = decl(SLAMPERF_PARAM_INT, "t", "1");
  bad_type.type = 42;
  EXPECT_FALSE(s.declare(bad_type, err));
  EXPECT_EQ(s.params().size(), 1u);
}
