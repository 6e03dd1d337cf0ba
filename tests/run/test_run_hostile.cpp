// `slamperf run` with bytes that are not UTF-8 in the dataset path and in a -p value: the run
// goes on and every result file is valid JSON with U+FFFD for each invalid byte.
#include <gtest/gtest.h>

#include "run_test_data.h"
#include "support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

TEST(RunHostile, PathAndParameterBytesThatAreNotUtf8AreRecordedNotFatal) {
  TempDir tmp;
  const fs::path input = tmp / "seq\xff.spseq";
  fs::copy_file(rgbd_sequence(), input);
  const auto r = run_slamperf("run -i '" + input.string() + "' -o '" + (tmp / "out").string() +
                              "' -a test-params=p -p 'p.tags=x\xfe,y'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "out/manifest.json.tmp"));
  const auto manifest = read_json(tmp / "out/manifest.json");
  EXPECT_NE(manifest["dataset"]["path"].get<std::string>().find("seq\xef\xbf\xbd.spseq"), std::string::npos);
  EXPECT_EQ(manifest["algorithms"][0]["parameters"]["tags"][0], "x\xef\xbf\xbd");
  const auto summary = read_json(tmp / "out/summary.json");
  EXPECT_EQ(summary["status"], "ok");
}
