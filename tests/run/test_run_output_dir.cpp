// `slamperf run -o DIR` over an existing folder: refused unless --overwrite, which replaces an
// earlier run's folder whole but never a folder slamperf did not write.
#include <algorithm>
#include <fstream>

#include "tests/run/run_test_data.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::test;

namespace {

std::string run_into(const fs::path& out, const std::string& extra) {
  return "run -i '" + rgbd_sequence().string() + "' -o '" + out.string() + "' " + extra;
}

void expect_refusal(const CommandResult& r, const fs::path& dir, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(dir.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace

TEST(RunOutputDir, AnEarlierRunIsRefusedThenReplacedWholeWithOverwrite) {
  TempDir out;
  auto first = run_slamperf(run_into(out.path(), "-a test-noop --frames 3"));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string manifest = read_file(out / "manifest.json");

  auto again = run_slamperf(run_into(out.path(), "-a test-noop=other --frames 2"));
  expect_refusal(again, out.path(), "pass --overwrite");
  EXPECT_EQ(read_file(out / "manifest.json"), manifest) << "a refused run touched the earlier one";

  auto replaced = run_slamperf(run_into(out.path(), "-a test-noop=other --frames 2 --overwrite"));
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_FALSE(fs::exists(out / "test-noop.tum")) << "the earlier run's trajectory was left behind";
  EXPECT_TRUE(fs::exists(out / "other.tum"));
  EXPECT_EQ(read_frames(out / "frames.csv").rows.size(), 2u);
  EXPECT_EQ(read_json(out / "summary.json")["algorithms"].size(), 1u);
}

TEST(RunOutputDir, AStartUpFailureLeavesTheEarlierRunAsItWas) {
  TempDir out;
  ASSERT_EQ(run_slamperf(run_into(out.path(), "-a test-noop --frames 2")).exit_code, 0);
  const std::string manifest = read_file(out / "manifest.json");
  const std::string summary = read_file(out / "summary.json");
  auto r = run_slamperf(run_into(out.path(), "-a no-such-plugin --overwrite"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(read_file(out / "manifest.json"), manifest);
  EXPECT_EQ(read_file(out / "summary.json"), summary);
  EXPECT_TRUE(fs::exists(out / "test-noop.tum"));
}

TEST(RunOutputDir, AFolderSlamperfDidNotWriteIsNeverReplaced) {
  TempDir out;
  { std::ofstream(out / "thesis.tex") << "\\section{}"; }
  expect_refusal(run_slamperf(run_into(out.path(), "-a test-noop")), out.path(), "pass --overwrite");
  expect_refusal(run_slamperf(run_into(out.path(), "-a test-noop --overwrite")), out.path(),
                 "not replacing it, even with --overwrite");
  EXPECT_TRUE(fs::exists(out / "thesis.tex"));
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
}

TEST(RunOutputDir, AnInputInsideTheFolderIsNotDeleted) {
  TempDir out;
  ASSERT_EQ(run_slamperf(run_into(out.path(), "-a test-noop --frames 1")).exit_code, 0);
  fs::copy_file(rgbd_sequence(), out / "seq.spseq");
  auto r = run_slamperf("run -i '" + (out / "seq.spseq").string() + "' -o '" + out.path().string() +
                        "' -a test-noop --overwrite");
  expect_refusal(r, out.path(), "which --overwrite would delete");
  EXPECT_TRUE(fs::exists(out / "seq.spseq"));
}

TEST(RunOutputDir, AnEmptyFolderOrAMissingOneIsUsedAndAnEmptyNameRefused) {
  TempDir out;
  auto r = run_slamperf(run_into(out.path(), "-a test-noop --frames 1"));  // exists, empty
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_slamperf(run_into(out / "new/deeper", "-a test-noop --frames 1"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_slamperf("run -i '" + rgbd_sequence().string() + "' -a test-noop -o ''");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("-o ''"), std::string::npos) << r.err;
  { std::ofstream(out / "file") << "x"; }
  expect_refusal(run_slamperf(run_into(out / "file", "-a test-noop")), out / "file", "is not a directory");
}
