// Hostile dataset directories and command lines: an output naming one of the inputs, index
// entries leading out of the dataset, numbers out of range, and the escaping of dataset strings.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "runner/common/error.h"
#include "runner/common/output_guard.h"
#include "runner/common/printable.h"
#include "runner/convert/euroc_converter.h"
#include "runner/convert/iclnuim_converter.h"
#include "runner/convert/rgbd_folder_converter.h"
#include "runner/convert/text_table.h"
#include "runner/convert/tum_converter.h"
#include "tests/convert/convert_test_helpers.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::convert::test;
using slamperf::test::run_slamperf;
using ::testing::HasSubstr;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A two-pair TUM sequence (the fr1 camera is given on the command line).
void make_sequence(const fs::path& dir) {
  fs::create_directories(dir / "rgb");
  fs::create_directories(dir / "depth");
  fs::copy_file(tum_color_png(), dir / "rgb/1.0.png");
  fs::copy_file(tum_color_png(), dir / "rgb/1.1.png");
  fs::copy_file(tum_depth_png(), dir / "depth/1.0.png");
  fs::copy_file(tum_depth_png(), dir / "depth/1.1.png");
  write_text(dir / "rgb.txt", "1.0 rgb/1.0.png\n1.1 rgb/1.1.png\n");
  write_text(dir / "depth.txt", "1.0 depth/1.0.png\n1.1 depth/1.1.png\n");
}

slamperf::test::CommandResult convert_to(const fs::path& dir, const fs::path& out) {
  return run_slamperf("convert tum " + q(dir) + " --camera fr1 -o " + q(out));
}

}  // namespace

TEST(OutputOverInput, ConvertRefusesAnInputImageIndexFileSymlinkOrHardLink) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  const fs::path seq = tmp / "seq";
  make_sequence(seq);
  const std::string image = slamperf::test::read_file(seq / "rgb/1.1.png");
  const std::string list = slamperf::test::read_file(seq / "rgb.txt");
  fs::create_symlink(seq / "rgb.txt", tmp / "link.spseq");
  fs::create_hard_link(seq / "depth.txt", tmp / "hard.spseq");
  for (const fs::path& out : {seq / "rgb/1.1.png", seq / "rgb.txt", seq / "./rgb/../rgb.txt", tmp / "link.spseq",
                              tmp / "hard.spseq"}) {
    SCOPED_TRACE(out.string());
    const auto r = convert_to(seq, out);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(": is the input "));
    EXPECT_THAT(r.err, HasSubstr("refusing to overwrite an input"));
  }
  EXPECT_EQ(slamperf::test::read_file(seq / "rgb/1.1.png"), image);
  EXPECT_EQ(slamperf::test::read_file(seq / "rgb.txt"), list);
  EXPECT_EQ(slamperf::test::read_file(seq / "depth.txt"), "1.0 depth/1.0.png\n1.1 depth/1.1.png\n");
  EXPECT_FALSE(fs::exists(seq / "rgb.txt.partial"));
  // A new file, or an existing unrelated one, is written as before.
  EXPECT_EQ(convert_to(seq, tmp / "out.spseq").exit_code, 0);
  EXPECT_EQ(convert_to(seq, tmp / "out.spseq").exit_code, 0);
}

TEST(OutputOverInput, IclNuimRefusesTheAssociationsFile) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  fs::create_directories(tmp / "icl/rgb");
  fs::create_directories(tmp / "icl/depth");
  fs::copy_file(tum_color_png(), tmp / "icl/rgb/0.png");
  fs::copy_file(tum_depth_png(), tmp / "icl/depth/0.png");
  write_text(tmp / "icl/associations.txt", "0 depth/0.png 0 rgb/0.png\n");
  std::vector<std::string> warnings;
  EXPECT_THAT(error_of([&] {
                slamperf::convert::convert_iclnuim(tmp / "icl", tmp / "icl/associations.txt",
                                                   collecting_options(warnings));
              }),
              HasSubstr("associations.txt: is the input"));
  EXPECT_EQ(slamperf::test::read_file(tmp / "icl/associations.txt"), "0 depth/0.png 0 rgb/0.png\n");
}

TEST(OutputOverInput, EurocAndRgbdFolderRefuseTheirInputs) {
  SLAMPERF_REQUIRE_SHARED_DATA("euroc_micro_v101");
  slamperf::test::TempDir tmp;
  std::vector<std::string> warnings;
  // A link to the sample's ground truth (which must stay untouched): refused before any write.
  const fs::path mav0 = slamperf::test::shared_data() / "euroc_micro_v101/mav0";
  fs::create_symlink(mav0 / "state_groundtruth_estimate0/data.csv", tmp / "gt-link.spseq");
  EXPECT_THAT(error_of([&] { slamperf::convert::convert_euroc(mav0, tmp / "gt-link.spseq", collecting_options(warnings)); }),
              HasSubstr("state_groundtruth_estimate0/data.csv (same file); refusing to overwrite an input"));
  fs::create_directories(tmp / "c");
  fs::create_directories(tmp / "d");
  fs::copy_file(tum_color_png(), tmp / "c/0.png");
  fs::copy_file(tum_depth_png(), tmp / "d/0.png");
  slamperf::convert::RgbdFolderInput in;
  in.color_dir = tmp / "c";
  in.depth_dir = tmp / "d";
  in.fx = in.fy = 525, in.cx = 320, in.cy = 240, in.depth_scale = 5000;
  const std::string before = slamperf::test::read_file(tmp / "d/0.png");
  EXPECT_THAT(error_of([&] { slamperf::convert::convert_rgbd_folder(in, tmp / "d/0.png", collecting_options(warnings)); }),
              HasSubstr("d/0.png: is the input"));
  EXPECT_EQ(slamperf::test::read_file(tmp / "d/0.png"), before);
}

TEST(OutputOverInput, ExportGtRefusesItsOwnContainer) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  make_sequence(tmp / "seq");
  ASSERT_EQ(convert_to(tmp / "seq", tmp / "c.spseq").exit_code, 0);
  const std::string before = slamperf::test::read_file(tmp / "c.spseq");
  fs::create_symlink(tmp / "c.spseq", tmp / "c.tum");
  for (const fs::path& out : {tmp / "c.spseq", tmp / "c.tum"}) {
    const auto r = run_slamperf("export-gt " + q(tmp / "c.spseq") + " -o " + q(out));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("refusing to overwrite an input"));
  }
  EXPECT_EQ(slamperf::test::read_file(tmp / "c.spseq"), before);
}

TEST(OutputOverInput, GuardIgnoresMissingFiles) {
  slamperf::test::TempDir tmp;
  write_text(tmp / "a", "a");
  const std::vector<fs::path> inputs = {tmp / "missing", tmp / "a"};
  EXPECT_NO_THROW(slamperf::refuse_output_over_inputs(tmp / "new", inputs));
  EXPECT_THROW(slamperf::refuse_output_over_inputs(tmp / "a", inputs), slamperf::UsageError);
}

TEST(DatasetEntries, TumListsCannotLeaveTheDataset) {
  SLAMPERF_REQUIRE_SHARED_DATA("tum_single_frame");
  slamperf::test::TempDir tmp;
  make_sequence(tmp / "seq");
  fs::copy_file(tum_color_png(), tmp / "outside.png");
  write_text(tmp / "seq/rgb.txt", "# list\n1.0 rgb/1.0.png\n1.1 ../outside.png\n");
  auto r = convert_to(tmp / "seq", tmp / "o.spseq");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr((tmp / "seq/rgb.txt").string() +
                               ":3: '../outside.png' leads out of the dataset directory"));
  write_text(tmp / "seq/rgb.txt", "1.0 rgb/1.0.png\n");
  write_text(tmp / "seq/depth.txt", "1.0 " + (tmp / "outside.png").string() + "\n");
  r = convert_to(tmp / "seq", tmp / "o.spseq");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr((tmp / "seq/depth.txt").string() + ":1: '" + (tmp / "outside.png").string() +
                               "' is an absolute path"));
  EXPECT_FALSE(fs::exists(tmp / "o.spseq"));
}

TEST(DatasetEntries, IclNuimAndEurocIndexFilesCannotLeaveTheDataset) {
  SLAMPERF_REQUIRE_SHARED_DATA("euroc_micro_v101");
  slamperf::test::TempDir tmp;
  std::vector<std::string> warnings;
  fs::create_directories(tmp / "icl");
  write_text(tmp / "icl/associations.txt", "0 depth/../../x.png 0 rgb/0.png\n");
  EXPECT_THAT(error_of([&] {
                slamperf::convert::convert_iclnuim(tmp / "icl", tmp / "o.spseq", collecting_options(warnings));
              }),
              HasSubstr("associations.txt:1: 'depth/../../x.png' leads out of the dataset directory"));
  fs::create_directories(tmp / "mav0/cam0/data");
  fs::copy_file(slamperf::test::shared_data() / "euroc_micro_v101/mav0/cam0/sensor.yaml", tmp / "mav0/cam0/sensor.yaml");
  write_text(tmp / "mav0/cam0/data.csv", "#timestamp [ns],filename\n1403715273262142976,../../../etc/passwd\n");
  EXPECT_THAT(error_of([&] {
                slamperf::convert::convert_euroc(tmp / "mav0", tmp / "o.spseq", collecting_options(warnings));
              }),
              HasSubstr("data.csv:2: '../../../etc/passwd' leads out of the dataset directory"));
}

TEST(IndexNumbers, TwentyThreeDigitTimestampIsOutOfRangeNotMalformed) {
  EXPECT_THAT(error_of([] { slamperf::convert::parse_ns("12345678901234567890123", "data.csv", 4); }),
              HasSubstr("data.csv:4: timestamp '12345678901234567890123' is out of range"));
  EXPECT_THAT(error_of([] { slamperf::convert::parse_ns("12x", "data.csv", 4); }), HasSubstr("is not an integer"));
}

TEST(IndexNumbers, DirectoryGivenAsIndexFileIsNamedAsSuch) {
  slamperf::test::TempDir tmp;
  EXPECT_THAT(error_of([&] { slamperf::convert::read_text_table(tmp.path(), slamperf::convert::FieldSeparator::Comma); }),
              HasSubstr(": is a directory"));
}

TEST(Printable, EscapesControlBytesC1AndInvalidUtf8Only) {
  EXPECT_EQ(slamperf::printable("plain/path ok.png"), "plain/path ok.png");
  EXPECT_EQ(slamperf::printable("caf\xc3\xa9 \xe2\x82\xac"), "caf\xc3\xa9 \xe2\x82\xac");  // é €
  EXPECT_EQ(slamperf::printable("a\nb\x1b[2Jc\x7f"), "a\\x0ab\\x1b[2Jc\\x7f");
  EXPECT_EQ(slamperf::printable("\xc2\x9b" "1m"), "\\xc2\\x9b1m");  // C1 CSI
  EXPECT_EQ(slamperf::printable("bad\xff\xc3"), "bad\\xff\\xc3");
  EXPECT_EQ(slamperf::printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_TRUE(slamperf::is_valid_utf8("caf\xc3\xa9"));
  EXPECT_FALSE(slamperf::is_valid_utf8("\xc0\xaf"));  // overlong '/'
}

TEST(Printable, ByteStringsForJsonKeepValidUtf8AndEscapeTheRestReversibly) {
  EXPECT_EQ(slamperf::utf8_with_escaped_bytes("a\\b caf\xc3\xa9\n"), "a\\b caf\xc3\xa9\n");  // valid: as is
  EXPECT_EQ(slamperf::utf8_with_escaped_bytes("a\\b\xff"), "a\\\\b\\xff");  // backslash doubled
  nlohmann::json j = {{"path", "seq\xfe"}, {"list", {"ok", "x\xc3"}}};
  j["k\xff"] = 1;
  slamperf::escape_invalid_utf8(j);
  EXPECT_EQ(j["path"], "seq\\xfe");
  EXPECT_EQ(j["list"][1], "x\\xc3");
  EXPECT_EQ(j["k\\xff"], 1);
  EXPECT_NO_THROW((void)j.dump());
}

TEST(Printable, ErrorMessagesNeverCarryRawControlBytes) {
  slamperf::test::TempDir tmp;
  const auto r = run_slamperf("info " + q(tmp / "evil\x1b[31m\x07name"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("evil\\x1b[31m\\x07name"));
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos);
}
