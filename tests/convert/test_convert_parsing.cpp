// Unit tests of the converters' building blocks: exact time parsing, the TUM association rule,
// Freiburg camera selection, natural file order, PLY vertices, ordered parallel decoding.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "runner/cloud/ply_reader.h"
#include "runner/common/error.h"
#include "runner/convert/freiburg_camera.h"
#include "runner/convert/image_pipeline.h"
#include "runner/convert/rgbd_folder_converter.h"
#include "runner/convert/text_table.h"
#include "runner/convert/tum_association.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;
using namespace slamperf::convert;
using slamperf::cloud::read_ply_vertices;
using slamperf::UserError;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

TEST(ConvertTime, SecondsToNanosecondsIsExact) {
  const fs::path f = "x.txt";
  EXPECT_EQ(parse_seconds_to_ns("1305031102.175304", f, 1), 1305031102175304000);
  EXPECT_EQ(parse_seconds_to_ns("1305031098.6659", f, 1), 1305031098665900000);
  EXPECT_EQ(parse_seconds_to_ns("12", f, 1), 12000000000);
  EXPECT_EQ(parse_seconds_to_ns(".5", f, 1), 500000000);
  EXPECT_EQ(parse_seconds_to_ns("-0.25", f, 1), -250000000);
  EXPECT_EQ(parse_seconds_to_ns("0.0000000015", f, 1), 2);  // 10th digit rounds half up
  EXPECT_EQ(parse_seconds_to_ns("0.0000000014", f, 1), 1);
  EXPECT_EQ(parse_ns("1403715273262142976", f, 1), 1403715273262142976);
}

TEST(ConvertTime, BadNumbersNameFileAndLine) {
  EXPECT_EQ(error_of([] { parse_seconds_to_ns("12a.3", "rgb.txt", 7); }), "rgb.txt:7: '12a.3' is not a time in seconds");
  EXPECT_NE(error_of([] { parse_seconds_to_ns("", "rgb.txt", 7); }).find("rgb.txt:7"), std::string::npos);
  EXPECT_NE(error_of([] { parse_ns("14037.5", "data.csv", 3); }).find("data.csv:3"), std::string::npos);
  EXPECT_NE(error_of([] { parse_double("nan", "imu.csv", 9); }).find("imu.csv:9"), std::string::npos);
  EXPECT_NE(error_of([] { parse_double("1.0x", "imu.csv", 9); }).find("not a finite number"), std::string::npos);
}

TEST(ConvertTextTable, SkipsCommentsHandlesCrlfAndCommas) {
  slamperf::test::TempDir tmp;
  write_text(tmp / "a.csv", "#timestamp [ns],filename\r\n1, a.png\r\n\r\n2,b.png\r\n");
  auto rows = read_text_table(tmp / "a.csv", FieldSeparator::Comma);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 2u);
  EXPECT_EQ(rows[0].fields, (std::vector<std::string>{"1", "a.png"}));
  EXPECT_EQ(rows[1].line, 4u);
  EXPECT_EQ(rows[1].fields[1], "b.png");
  write_text(tmp / "b.txt", "# c\n1.0   rgb/1.png\n\t2.0 rgb/2.png extra\n");
  rows = read_text_table(tmp / "b.txt", FieldSeparator::Whitespace);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].fields.size(), 3u);
  EXPECT_NE(error_of([&] { read_text_table(tmp / "missing.txt", FieldSeparator::Comma); }).find("missing.txt: cannot open"),
            std::string::npos);
}

// Reference: TUM associate.py on the same lists, worked by hand.
TEST(ConvertAssociation, GreedyNearestOneToOneStrictlyBelowMaxDiff) {
  const int64_t ms = 1'000'000;
  // b[0] is 5 ms from a[0] and 3 ms from a[1]: a[1] wins it (smaller diff), a[0] then takes
  // nothing else within 20 ms; a[2] has b[1] at exactly 20 ms (not strictly below: no match);
  // a[3] has b[2] at 19.999999 ms.
  std::vector<int64_t> a = {100 * ms, 108 * ms, 200 * ms, 300 * ms};
  std::vector<int64_t> b = {105 * ms, 220 * ms, 300 * ms + 19'999'999};
  auto m = associate_tum(a, b, 20 * ms);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], (std::pair<size_t, size_t>{1, 0}));
  EXPECT_EQ(m[1], (std::pair<size_t, size_t>{3, 2}));
  // With a wider limit a[0] gets nothing still (b[0] used), a[2] takes b[1].
  m = associate_tum(a, b, 21 * ms);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[1], (std::pair<size_t, size_t>{2, 1}));
  EXPECT_TRUE(associate_tum({}, b, 20 * ms).empty());
}

TEST(ConvertAssociation, TiesBrokenByEarlierTimestamp) {
  // b[0] is exactly between a[0] and a[1]: associate.py's sort on (diff, a, b) gives it a[0].
  std::vector<int64_t> a = {0, 10}, b = {5};
  auto m = associate_tum(a, b, 20);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], (std::pair<size_t, size_t>{0, 0}));
}

TEST(ConvertFreiburg, CameraFromDirectoryNameOnly) {
  EXPECT_EQ(freiburg_camera_from_path("/data/rgbd_dataset_freiburg1_xyz"), "fr1");
  EXPECT_EQ(freiburg_camera_from_path("/data/rgbd_dataset_freiburg3_long_office_household/"), "fr3");
  EXPECT_EQ(freiburg_camera_from_path("/x/fr2_desk"), "fr2");
  EXPECT_EQ(freiburg_camera_from_path("/fr1/sequence"), "");  // a parent does not decide
  EXPECT_EQ(freiburg_camera_from_path("/data/frame12"), "");
  auto fr1 = freiburg_camera("fr1");
  EXPECT_DOUBLE_EQ(fr1.fx, 517.306408);
  EXPECT_DOUBLE_EQ(fr1.coeffs[4], 1.163314);
  EXPECT_EQ(fr1.distortion, slamperf::dataset::Distortion::RadTan);
  EXPECT_DOUBLE_EQ(freiburg_camera("freiburg3").fy, 539.2);
  EXPECT_EQ(freiburg_camera("fr3").distortion, slamperf::dataset::Distortion::None);
  EXPECT_DOUBLE_EQ(freiburg_camera("ros").cx, 319.5);
  EXPECT_THROW(freiburg_camera("fr4"), slamperf::UsageError);
}

TEST(ConvertRgbdFolder, NaturalOrder) {
  std::vector<std::string> names = {"10.png", "2.png", "1.png", "frame-002.png", "frame-0010.png", "a.png"};
  std::sort(names.begin(), names.end(), natural_less);
  EXPECT_EQ(names, (std::vector<std::string>{"1.png", "2.png", "10.png", "a.png", "frame-002.png", "frame-0010.png"}));
}

TEST(ConvertPly, AsciiAndBinaryLittleEndianVertices) {
  slamperf::test::TempDir tmp;
  write_text(tmp / "a.ply",
             "ply\nformat ascii 1.0\ncomment test\nelement vertex 2\nproperty float x\nproperty float y\n"
             "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int vertex_indices\n"
             "end_header\n1 2 3 255\n-4.5 5 6e-1 0\n3 0 1 1\n");
  EXPECT_EQ(read_ply_vertices(tmp / "a.ply"), (std::vector<float>{1, 2, 3, -4.5f, 5, 0.6f}));

  std::string bin = "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 2\r\nproperty uchar flag\r\n"
                    "property double x\r\nproperty float y\r\nproperty float z\r\nend_header\r\n";
  std::string body;
  auto put = [&](const void* p, size_t n) { body.append(static_cast<const char*>(p), n); };
  for (int v = 0; v < 2; ++v) {
    unsigned char flag = 7;
    double x = 1.25 + v;
    float y = -2.5f * static_cast<float>(v + 1), z = 100.0f;
    put(&flag, 1), put(&x, 8), put(&y, 4), put(&z, 4);
  }
  write_text(tmp / "b.ply", bin + body);
  EXPECT_EQ(read_ply_vertices(tmp / "b.ply"), (std::vector<float>{1.25f, -2.5f, 100, 2.25f, -5.0f, 100}));

  write_text(tmp / "t.ply", bin + body.substr(0, body.size() - 3));
  EXPECT_NE(error_of([&] { read_ply_vertices(tmp / "t.ply"); }).find("truncated binary body"), std::string::npos);
  write_text(tmp / "be.ply", "ply\nformat binary_big_endian 1.0\nelement vertex 0\nend_header\n");
  EXPECT_NE(error_of([&] { read_ply_vertices(tmp / "be.ply"); }).find("be.ply:2: PLY format 'binary_big_endian'"),
            std::string::npos);
  write_text(tmp / "short.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n1 2 3\n");
  EXPECT_NE(error_of([&] { read_ply_vertices(tmp / "short.ply"); }).find("short.ply:9: truncated"), std::string::npos);
  write_text(tmp / "no.ply", "solid x\n");
  EXPECT_NE(error_of([&] { read_ply_vertices(tmp / "no.ply"); }).find("not a PLY file"), std::string::npos);
}

// Many tiny images of distinct sizes decoded by 4 threads must come back in list order, and an
// error must surface as the first failing job's, on the calling thread.
TEST(ConvertImagePipeline, DeliversInListOrderAndRethrowsFirstError) {
  slamperf::test::TempDir tmp;
  std::vector<ImageJob> jobs;
  for (int i = 0; i < 40; ++i) {
    cv::Mat m(1 + i, 2, CV_8UC1, cv::Scalar(i));
    fs::path p = tmp / ("g" + std::to_string(i) + ".png");
    ASSERT_TRUE(cv::imwrite(p.string(), m));
    jobs.push_back({0, i, p, slamperf::dataset::PixelFormat::Grey8, {}, "list:" + std::to_string(i + 1)});
  }
  std::vector<int64_t> seen;
  decode_in_order(jobs, 4, [&](const ImageJob& job, std::span<const uint8_t> pixels) {
    ASSERT_EQ(pixels.size(), static_cast<size_t>(2 * (1 + job.timestamp_ns)));
    EXPECT_EQ(pixels[0], job.timestamp_ns);
    seen.push_back(job.timestamp_ns);
  });
  ASSERT_EQ(seen.size(), 40u);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(seen[static_cast<size_t>(i)], i);

  write_text(jobs[25].file, "not a png");
  jobs[30].file = tmp / "missing.png";
  size_t delivered = 0;
  std::string message = error_of([&] {
    decode_in_order(jobs, 4, [&](const ImageJob&, std::span<const uint8_t>) { ++delivered; });
  });
  EXPECT_EQ(delivered, 25u);
  EXPECT_EQ(message, (tmp / "g25.png").string() + ": unreadable or corrupt image (listed at list:26)");
}
