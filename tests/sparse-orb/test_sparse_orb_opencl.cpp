// sparse-orb-opencl's extractor against the CPU one on the same images: the pyramid byte for
// byte, the same keypoints (position within 0.5 px, same octave) and descriptors with at most
// 5 % of their bits differing. Skips, saying why, where there is no usable OpenCL device.
#include "opencl_extractor.h"
#include "orb_extractor.h"
#include "tests/sparse-orb/textured_image.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace slamperf::sparse_orb {
namespace {

std::unique_ptr<OpenclExtractor> make_opencl(const ExtractorConfig& c, int w, int h, std::string& why) {
  try {
    return std::make_unique<OpenclExtractor>(c, w, h, ::slamperf::opencl::DeviceChoice{});
  } catch (const std::runtime_error& e) {
    why = e.what();
    return nullptr;
  }
}

struct Agreement {
  size_t cpu = 0, matched = 0, bits = 0, worst_bits = 0;
  double angle_error = 0;
};

Agreement compare(const Features& cpu, const Features& gpu) {
  Agreement a;
  a.cpu = cpu.keys.size();
  for (size_t i = 0; i < cpu.keys.size(); ++i) {
    for (size_t j = 0; j < gpu.keys.size(); ++j) {
      if (gpu.keys[j].octave != cpu.keys[i].octave || cv::norm(gpu.keys[j].pt - cpu.keys[i].pt) > 0.5) continue;
      ++a.matched;
      const size_t d = static_cast<size_t>(hamming(cpu.descriptors[i], gpu.descriptors[j]));
      a.bits += d;
      a.worst_bits = std::max(a.worst_bits, d);
      const double da = std::abs(std::remainder(gpu.keys[j].angle - cpu.keys[i].angle, 360.0));
      a.angle_error = std::max(a.angle_error, da);
      break;
    }
  }
  return a;
}

struct ImageCase {
  int width, height;
  uint64_t seed;
  double contrast;
  int features;
  int levels = 8;
};

class OpenclAgainstCpu : public ::testing::TestWithParam<ImageCase> {};

TEST_P(OpenclAgainstCpu, SamePyramidKeypointsAndDescriptors) {
  const ImageCase& p = GetParam();
  ExtractorConfig c;
  c.features = p.features;
  c.levels = p.levels;
  std::string why;
  auto gpu = make_opencl(c, p.width, p.height, why);
  if (!gpu) GTEST_SKIP() << "no usable OpenCL device: " << why;
  OrbExtractor cpu(c, p.width, p.height);
  const cv::Mat img = test::textured_image(p.width, p.height, p.seed, p.contrast);
  Features fc, fg;
  cpu.extract(img, fc);
  gpu->extract(img, fg);
  // The pyramid is integer arithmetic on both sides (OpenCV's fixed point): equal bytes.
  for (int l = 0; l < c.levels; ++l) {
    const cv::Mat mine = gpu->level_image(l);
    ASSERT_EQ(mine.size(), cpu.level_image(l).size());
    EXPECT_EQ(cv::countNonZero(mine != cpu.level_image(l)), 0) << "level " << l;
  }
  ASSERT_EQ(fg.keys.size(), fg.descriptors.size());
  const Agreement a = compare(fc, fg);
  ASSERT_GT(a.cpu, static_cast<size_t>(p.features) / 8);
  EXPECT_EQ(fg.keys.size(), fc.keys.size());
  EXPECT_EQ(a.matched, a.cpu) << "CPU keypoints without an OpenCL one within 0.5 px at the same octave";
  EXPECT_LE(static_cast<double>(a.bits), 0.05 * 256 * static_cast<double>(a.matched)) << "descriptor bits differing";
  EXPECT_LE(a.worst_bits, 256u * 5 / 100) << "the most bits differing in one descriptor";
  EXPECT_LT(a.angle_error, 0.01) << "degrees";
  std::printf("%zu keypoints, %zu matched, %.4f %% of descriptor bits differ (worst %zu bits), angles within %.2e deg\n",
              a.cpu, a.matched, 100.0 * static_cast<double>(a.bits) / (256.0 * static_cast<double>(a.matched)),
              a.worst_bits, a.angle_error);
}

INSTANTIATE_TEST_SUITE_P(Images, OpenclAgainstCpu,
                         ::testing::Values(ImageCase{640, 480, 31, 1.0, 1000}, ImageCase{640, 480, 32, 0.15, 1000},
                                           ImageCase{333, 217, 33, 1.0, 500}, ImageCase{752, 480, 34, 0.5, 1200},
                                           // An area 15 pixels wide: the kernels' one-pixel paths.
                                           ImageCase{53, 200, 35, 1.0, 40, 1}),
                         [](const ::testing::TestParamInfo<ImageCase>& i) {
                           return std::to_string(i.param.width) + "x" + std::to_string(i.param.height) + "_contrast" +
                                  std::to_string(static_cast<int>(i.param.contrast * 100)) + "_levels" +
                                  std::to_string(i.param.levels);
                         });

TEST(OpenclExtractor, RefusesAnImageOfAnotherSize) {
  std::string why;
  auto gpu = make_opencl(ExtractorConfig{}, 320, 240, why);
  if (!gpu) GTEST_SKIP() << "no usable OpenCL device: " << why;
  Features f;
  EXPECT_THROW(gpu->extract(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), f), std::invalid_argument);
}

TEST(OpenclExtractor, ADeviceChoiceMatchingNothingListsTheDevices) {
  try {
    OpenclExtractor e(ExtractorConfig{}, 320, 240, ::slamperf::opencl::DeviceChoice{"", "no-such-device"});
    FAIL() << "a device named no-such-device was found";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.find("no OpenCL platform") != std::string::npos) GTEST_SKIP() << what;
    EXPECT_NE(what.find("opencl-device='no-such-device'"), std::string::npos) << what;
    EXPECT_NE(what.find("available:"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace slamperf::sparse_orb
