// kfusion on a real TUM RGB-D depth image (../shared/data/tum_single_frame, 5000 units/m):
// the dataset's depth scale is honoured, a static camera stays put, and a 4-pixel image shift
// is recovered as the matching rotation.
#include "tests/kfusion/opencl_under_emulation.h"
#include "tests/kfusion/plugin_harness.h"
#include "tests/kfusion/synthetic_scene.h"

#include "tests/support/test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdlib>

namespace slamperf::test {
namespace {

constexpr const char* kDepth = "tum_single_frame/examples/test_data/RGBD/other_formats/TUM_depth.png";

class KFusionTum : public ::testing::TestWithParam<std::string> {};

TEST_P(KFusionTum, StaticCameraAndAShiftedImage) {
  SLAMPERF_REQUIRE_SHARED_DATA(kDepth);
  const char* dir = std::getenv("SLAMPERF_PLUGIN_PATH");
  if (!dir || !std::filesystem::exists(std::filesystem::path(dir) / ("lib" + GetParam() + ".so")))
    GTEST_SKIP() << GetParam() << " not built";
  SLAMPERF_SKIP_OPENCL_UNDER_EMULATION(GetParam());
  const cv::Mat depth = cv::imread((shared_data() / kDepth).string(), cv::IMREAD_ANYDEPTH);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(depth.cols, 640);
  // fr3's published intrinsics (TUM RGB-D's camera calibration), TUM's 5000 units per metre.
  SceneCamera cam;
  cam.width = 640;
  cam.height = 480;
  cam.fx = 535.4;
  cam.fy = 539.2;
  cam.cx = 320.1;
  cam.cy = 247.6;
  cam.depth_scale = 5000;
  const int shift = 4;
  cv::Mat shifted = cv::Mat::zeros(depth.size(), depth.type());
  depth.colRange(shift, depth.cols).copyTo(shifted.colRange(0, depth.cols - shift));

  PluginHarness h(GetParam());
  ASSERT_TRUE(h.configure({{"compute-size-ratio", "2"}, {"volume-resolution", "256,256,256"},
                           {"volume-size", "4.8,4.8,4.8"}, {"initial-position", "0.5,0.5,0.0833333333"}}));
  ASSERT_TRUE(h.init({depth_sensor_info(cam)}));
  auto feed = [&](const cv::Mat& img, int64_t t) {
    slamperf_frame f{};
    f.struct_size = sizeof(f);
    f.sensor_id = 1;
    f.timestamp_ns = t;
    f.data = img.data;
    f.width = 640;
    f.height = 480;
    f.stride_bytes = static_cast<uint32_t>(img.step[0]);
    f.size_bytes = img.total() * 2;
    f.pixel_format = SLAMPERF_PIXEL_DEPTH_U16;
    EXPECT_TRUE(h.feed(f));
    Eigen::Matrix4d T;
    for (int k = 0; k < 16; ++k) T(k / 4, k % 4) = h.outputs().T_world_body[k];
    return T;
  };
  for (int i = 0; i < 4; ++i) {
    const Eigen::Matrix4d T = feed(depth, i * 33333333);
    EXPECT_EQ(h.outputs().tracking_status, SLAMPERF_TRACKING_OK) << i;
    EXPECT_LE((T.topRightCorner<3, 1>().norm()), 2e-3) << i;  // real sensor noise: ~1 mm
  }
  // Content moving left by 4 px = the camera turning right (about +y) by ~atan(4 / fx).
  const Eigen::Matrix4d T = feed(shifted, 4 * 33333333);
  EXPECT_EQ(h.outputs().tracking_status, SLAMPERF_TRACKING_OK);
  // ICP may explain the shift as a turn or as a sideways move (x / depth): judge the apparent
  // angle of the two together.
  std::vector<uint16_t> valid;
  for (int y = 0; y < depth.rows; ++y)
    for (int x = 0; x < depth.cols; ++x)
      if (depth.at<uint16_t>(y, x) > 0) valid.push_back(depth.at<uint16_t>(y, x));
  std::nth_element(valid.begin(), valid.begin() + static_cast<long>(valid.size() / 2), valid.end());
  const double median_depth_m = valid[valid.size() / 2] / cam.depth_scale;
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(T.topLeftCorner<3, 3>()));
  const double yaw = aa.angle() * aa.axis().y();
  const double apparent_deg = (yaw + T(0, 3) / median_depth_m) * 180 / 3.14159265358979323846;
  const double expected_deg = std::atan(shift / cam.fx) * 180 / 3.14159265358979323846;
  EXPECT_NEAR(apparent_deg, expected_deg, 0.5 * expected_deg)
      << "yaw " << yaw * 180 / 3.14159265358979323846 << " deg, x " << T(0, 3) << " m at median depth "
      << median_depth_m << " m";
}

INSTANTIATE_TEST_SUITE_P(Backends, KFusionTum, ::testing::Values("kfusion-cpp", "kfusion-opencl"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace slamperf::test
