// The sparse-orb plugin through its C ABI (the kfusion tests' dlopen host): the sensor sets it
// declares and their order, which input each set runs on (one camera: monocular), stereo
// images paired by time only, and the init errors naming what is missing or wrong.
#include "tests/kfusion/plugin_harness.h"
#include "tests/sparse-orb/textured_image.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace slamperf::sparse_orb {
namespace {

constexpr int kW = 320, kH = 240;

slamperf_sensor_info grey_camera(uint32_t id, const char* name, double x) {
  slamperf_sensor_info s{};
  s.struct_size = sizeof(s);
  s.id = id;
  s.type = SLAMPERF_SENSOR_GREY;
  s.name = name;
  s.rate_hz = 30;
  for (int i = 0; i < 16; ++i) s.T_body_sensor[i] = (i % 5 == 0) ? 1 : 0;
  s.T_body_sensor[3] = x;
  s.camera.width = kW;
  s.camera.height = kH;
  s.camera.pixel_format = SLAMPERF_PIXEL_GREY8;
  s.camera.fx = s.camera.fy = 262.5;
  s.camera.cx = (kW - 1) / 2.0;
  s.camera.cy = (kH - 1) / 2.0;
  return s;
}

slamperf_frame image_frame(uint32_t sensor, int64_t t, const cv::Mat& image) {
  slamperf_frame f{};
  f.struct_size = sizeof(f);
  f.sensor_id = sensor;
  f.timestamp_ns = t;
  f.data = image.data;
  f.width = static_cast<uint32_t>(image.cols);
  f.height = static_cast<uint32_t>(image.rows);
  f.stride_bytes = static_cast<uint32_t>(image.step[0]);
  f.size_bytes = image.step[0] * static_cast<size_t>(image.rows);
  f.pixel_format = SLAMPERF_PIXEL_GREY8;
  return f;
}

bool logged(const slamperf::test::PluginHarness& h, const std::string& text) {
  return std::any_of(h.logs().begin(), h.logs().end(),
                     [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

TEST(SparseOrbPlugin, PrefersStereoOverRgbdOverOneCamera) {
  slamperf::test::PluginHarness h("sparse-orb");
  const auto& d = h.descriptor();
  ASSERT_EQ(d.sensor_set_count, 4u);
  EXPECT_EQ(d.sensor_sets[0], SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY) | SLAMPERF_SENSOR_BIT_STEREO);
  EXPECT_EQ(d.sensor_sets[1], SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH));
  EXPECT_EQ(d.sensor_sets[2], SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_GREY));
  EXPECT_EQ(d.sensor_sets[3], SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB));
}

TEST(SparseOrbPlugin, ProcessesAStereoPairOnlyWhenBothImagesAreOfOneTime) {
  slamperf::test::PluginHarness h("sparse-orb");
  ASSERT_TRUE(h.configure({}));
  ASSERT_TRUE(h.init({grey_camera(0, "cam0", 0), grey_camera(1, "cam1", 0.11)})) << h.logs().back();
  EXPECT_TRUE(logged(h, "stereo 'cam0' + 'cam1'"));
  const cv::Mat base = test::textured_image(kW + 32, kH, 5);
  const cv::Mat left = base(cv::Rect(0, 0, kW, kH)).clone(), right = base(cv::Rect(16, 0, kW, kH)).clone();
  constexpr int64_t kPeriod = 33'333'333;
  EXPECT_FALSE(h.feed(image_frame(0, 0, left)));
  EXPECT_TRUE(h.feed(image_frame(1, 0, right)));
  EXPECT_EQ(h.outputs().timestamp_ns, 0);
  // The right image of the next time step is missing: the left one must not pair with the
  // right image of the step after.
  EXPECT_FALSE(h.feed(image_frame(0, kPeriod, left)));
  EXPECT_FALSE(h.feed(image_frame(1, 2 * kPeriod, right)));
  EXPECT_TRUE(h.feed(image_frame(0, 2 * kPeriod, left)));
  EXPECT_EQ(h.outputs().timestamp_ns, 2 * kPeriod);
}

TEST(SparseOrbPlugin, OneGreyCameraRunsMonocularAndInitialisesFromTwoViews) {
  slamperf::test::PluginHarness h("sparse-orb");
  ASSERT_TRUE(h.configure({}));
  ASSERT_TRUE(h.init({grey_camera(0, "cam0", 0)})) << h.logs().back();
  EXPECT_TRUE(logged(h, "monocular 'cam0'"));
  // Every image is a frame; the first one becomes the reference, so it cannot be tracked yet.
  const cv::Mat base = test::textured_image(kW + 32, kH, 5);
  EXPECT_TRUE(h.feed(image_frame(0, 0, base(cv::Rect(0, 0, kW, kH)).clone())));
  EXPECT_EQ(h.outputs().tracking_status, SLAMPERF_TRACKING_INITIALISING);
  EXPECT_TRUE(h.feed(image_frame(0, 33'333'333, base(cv::Rect(2, 0, kW, kH)).clone())));
  EXPECT_EQ(h.outputs().timestamp_ns, 33'333'333);
}

TEST(SparseOrbPlugin, ADepthCameraAloneIsRefusedAtInitSayingWhatIsNeeded) {
  slamperf::test::PluginHarness h("sparse-orb");
  ASSERT_TRUE(h.configure({}));
  slamperf_sensor_info depth = grey_camera(0, "depth", 0);
  depth.type = SLAMPERF_SENSOR_DEPTH;
  depth.camera.pixel_format = SLAMPERF_PIXEL_DEPTH_U16;
  depth.camera.depth_scale = 5000;
  EXPECT_FALSE(h.init({depth}));
  EXPECT_TRUE(logged(h, "or one grey or RGB camera (monocular); the sensors given have no camera")) << h.logs().back();
}

TEST(SparseOrbPlugin, ANonFiniteExtrinsicIsRefusedAtInitNamingTheCamera) {
  slamperf::test::PluginHarness h("sparse-orb");
  ASSERT_TRUE(h.configure({}));
  slamperf_sensor_info right = grey_camera(1, "cam1", 0.11);
  right.T_body_sensor[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(h.init({grey_camera(0, "cam0", 0), right}));
  EXPECT_TRUE(logged(h, "camera 'cam1': T_body_sensor is not finite")) << h.logs().back();
}

}  // namespace
}  // namespace slamperf::sparse_orb
