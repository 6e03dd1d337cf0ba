// The stereo geometry of sparse-orb against closed-form and library references: the lens
// models' inverses (radial-tangential and equidistant, each also against OpenCV's projection),
// rectification (round trip, rows as epipolar lines, depth from disparity, no invalid border,
// the refusals of impossible calibrations) and the row matcher's sub-pixel disparity on
// synthetic images with a known shift.
#include "camera_model.h"
#include "orb_extractor.h"
#include "stereo_matcher.h"
#include "stereo_rectifier.h"
#include "tests/sparse-orb/textured_image.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <random>
#include <string>

namespace slamperf::sparse_orb {
namespace {

LensModel radtan_lens() {  // EuRoC V1_01 cam0
  LensModel m;
  m.model = SLAMPERF_DISTORTION_RADTAN;
  m.k = {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05, 0};
  return m;
}

LensModel equidistant_lens() {  // a wide-angle fisheye
  LensModel m;
  m.model = SLAMPERF_DISTORTION_EQUIDISTANT;
  m.k = {-0.0036, 0.037, -0.035, 0.006, 0};
  return m;
}

// Normalised pinhole points over +-1.1 (about 48 degrees off the axis at the corners).
std::vector<Eigen::Vector2d> pinhole_grid() {
  std::vector<Eigen::Vector2d> out;
  for (double x = -1.1; x <= 1.1001; x += 0.1)
    for (double y = -0.8; y <= 0.8001; y += 0.1) out.emplace_back(x, y);
  return out;
}

void expect_inverse(const LensModel& lens) {
  for (const Eigen::Vector2d& p : pinhole_grid()) {
    const Eigen::Vector2d d = lens.distort(p);
    Eigen::Vector2d back;
    ASSERT_TRUE(lens.undistort(d, back)) << p.transpose();
    EXPECT_LT((back - p).norm(), 1e-9) << p.transpose();
  }
}

TEST(LensModel, RadialTangentialUndistortionInvertsDistortion) { expect_inverse(radtan_lens()); }

TEST(LensModel, EquidistantUndistortionInvertsDistortion) { expect_inverse(equidistant_lens()); }

// The grid's points distorted by `lens` against the same through OpenCV's projection of the
// model (`project`: rays -> normalised image points).
template <class Project>
void expect_opencv_projection(const LensModel& lens, Project project) {
  std::vector<cv::Point3d> rays;
  for (const Eigen::Vector2d& p : pinhole_grid()) rays.emplace_back(p.x(), p.y(), 1);
  std::vector<cv::Point2d> projected;
  project(rays, projected);
  ASSERT_EQ(projected.size(), rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector2d d = lens.distort({rays[i].x, rays[i].y});
    EXPECT_NEAR(d.x(), projected[i].x, 1e-12);
    EXPECT_NEAR(d.y(), projected[i].y, 1e-12);
  }
}

TEST(LensModel, TumsStrongRadialTangentialLensIsUndistortedOverTheWholeImageAsOpenCvDoes) {
  // TUM RGB-D fr1 (k3 = 1.16): every pixel of the 640x480 image, against OpenCV's iterative
  // undistortion run to convergence.
  const Camera camera(640, 480, 517.306408, 516.469215, 318.643040, 255.313989, 0.08,
                      LensModel{SLAMPERF_DISTORTION_RADTAN, {0.262383, -0.953104, -0.005358, 0.002628, 1.163314}});
  std::vector<cv::KeyPoint> keys;
  for (float u = 0; u < 640; u += 8)
    for (float v = 0; v < 480; v += 8) keys.emplace_back(cv::Point2f(u, v), 31.f);
  keys.emplace_back(cv::Point2f(639, 479), 31.f);
  std::vector<cv::Point2f> ours, reference;
  camera.undistort(keys, ours);
  std::vector<cv::Point2f> distorted;
  for (const auto& k : keys) distorted.push_back(k.pt);
  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::undistortPoints(distorted, reference, K, std::vector<double>(camera.lens.k.begin(), camera.lens.k.end()),
                      cv::noArray(), K, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  for (size_t i = 0; i < keys.size(); ++i) {
    ASSERT_GE(ours[i].x, -1000) << keys[i].pt;  // inverted
    EXPECT_NEAR(ours[i].x, reference[i].x, 1e-3) << keys[i].pt;
    EXPECT_NEAR(ours[i].y, reference[i].y, 1e-3) << keys[i].pt;
  }
}

TEST(LensModel, RadialTangentialDistortionIsOpenCvsProjection) {
  const LensModel lens = radtan_lens();
  expect_opencv_projection(lens, [&](const std::vector<cv::Point3d>& rays, std::vector<cv::Point2d>& out) {
    cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Matx33d::eye(),
                      std::vector<double>(lens.k.begin(), lens.k.end()), out);
  });
}

TEST(LensModel, EquidistantDistortionIsOpenCvsFisheyeProjection) {
  const LensModel lens = equidistant_lens();
  expect_opencv_projection(lens, [&](const std::vector<cv::Point3d>& rays, std::vector<cv::Point2d>& out) {
    cv::fisheye::projectPoints(rays, out, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Matx33d::eye(),
                               cv::Vec4d(lens.k[0], lens.k[1], lens.k[2], lens.k[3]));
  });
}

TEST(LensModel, EquidistantWithoutCoefficientsImagesTheAngleOffTheAxis) {
  LensModel plain;
  plain.model = SLAMPERF_DISTORTION_EQUIDISTANT;
  for (const Eigen::Vector2d& p : pinhole_grid()) {
    const double r = p.norm();
    if (r > 0) {
      EXPECT_LT((plain.distort(p) - p * std::atan(r) / r).norm(), 1e-15);
    }
  }
}

TEST(LensModel, AnUnknownModelOrANonFiniteCoefficientIsRefusedNamingTheCamera) {
  slamperf_camera_info c{};
  c.distortion_model = 7;
  EXPECT_THROW(
      {
        try {
          lens_model(c, "camX");
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("camX"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  c.distortion_model = SLAMPERF_DISTORTION_RADTAN;
  c.distortion[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(lens_model(c, "camX"), std::invalid_argument);
}

Eigen::Matrix4d matrix(const double (&m)[16]) {
  Eigen::Matrix4d T;
  for (int i = 0; i < 16; ++i) T(i / 4, i % 4) = m[i];
  return T;
}

// EuRoC's VI-sensor pair: unrectified, both lenses radial-tangential.
CameraCalibration euroc_left() {
  CameraCalibration c;
  c.name = "cam0";
  c.width = 752;
  c.height = 480;
  c.fx = 458.654, c.fy = 457.296, c.cx = 367.215, c.cy = 248.375;
  c.lens = radtan_lens();
  const double T[16] = {0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,
                        0.999557249008,  0.0149672133247, 0.025715529948,  -0.064676986768,
                        -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,
                        0, 0, 0, 1};
  c.T_body_sensor = matrix(T);
  return c;
}

CameraCalibration euroc_right() {
  CameraCalibration c;
  c.name = "cam1";
  c.width = 752;
  c.height = 480;
  c.fx = 457.587, c.fy = 456.134, c.cx = 379.999, c.cy = 255.238;
  c.lens.model = SLAMPERF_DISTORTION_RADTAN;
  c.lens.k = {-0.28368365, 0.07451284, -0.00010473, -3.55590700e-05, 0};
  const double T[16] = {0.0125552670891, -0.999755099723, 0.0182237714554, -0.0198435579556,
                        0.999598781151,  0.0130119051815, 0.0251588363115, 0.0453689425024,
                        -0.0253898008918, 0.0179005838253, 0.999517347078, 0.00786212447038,
                        0, 0, 0, 1};
  c.T_body_sensor = matrix(T);
  return c;
}

TEST(StereoRectifier, RectifyingAndUnrectifyingAPixelReturnsIt) {
  const StereoRectifier r(euroc_left(), euroc_right());
  for (int side = 0; side < 2; ++side)
    for (double u = 0; u < 752; u += 37.5)
      for (double v = 0; v < 480; v += 31.5) {
        Eigen::Vector2d raw, back;
        ASSERT_TRUE(r.unrectify(side, {u, v}, raw));
        ASSERT_TRUE(r.rectify(side, raw, back));
        EXPECT_LT((back - Eigen::Vector2d(u, v)).norm(), 1e-7) << side << " " << u << " " << v;
      }
}

TEST(StereoRectifier, APointImagedByBothCamerasLiesOnOneRowAtTheDisparityOfItsDepth) {
  const CameraCalibration cams[2] = {euroc_left(), euroc_right()};
  const StereoRectifier r(cams[0], cams[1]);
  const Camera& rect = r.camera();
  EXPECT_NEAR(rect.baseline, 0.1101, 1e-3);  // EuRoC's published stereo baseline
  EXPECT_EQ(rect.fx, rect.fy);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(-1, 1), depth(0.5, 8);
  const Eigen::Isometry3d T_body_rect = r.T_body_rectified();
  int checked = 0;
  for (int n = 0; n < 500; ++n) {
    // A point in the rectified left camera's frame, in the left image.
    const double z = depth(rng);
    const Eigen::Vector3d p_rect(uniform(rng) * 0.7 * z, uniform(rng) * 0.5 * z, z);
    const Eigen::Vector3d p_body = T_body_rect * p_rect;
    Eigen::Vector2d rectified[2];
    bool seen = true;
    for (int side = 0; side < 2 && seen; ++side) {
      const Eigen::Matrix3d R = cams[side].T_body_sensor.topLeftCorner<3, 3>();
      const Eigen::Vector3d t = cams[side].T_body_sensor.topRightCorner<3, 1>();
      const Eigen::Vector3d p_cam = R.transpose() * (p_body - t);
      const Eigen::Vector2d d = cams[side].lens.distort(p_cam.head<2>() / p_cam.z());
      const Eigen::Vector2d px(cams[side].fx * d.x() + cams[side].cx, cams[side].fy * d.y() + cams[side].cy);
      seen = px.x() >= 0 && px.y() >= 0 && px.x() < 752 && px.y() < 480 && r.rectify(side, px, rectified[side]);
    }
    if (!seen) continue;
    ++checked;
    EXPECT_NEAR(rectified[0].y(), rectified[1].y(), 1e-6);
    EXPECT_NEAR(rectified[0].x() - rectified[1].x(), rect.bf / z, 1e-6 * rect.bf / z);
    const Eigen::Vector2d expected = rect.project(p_rect);
    EXPECT_LT((rectified[0] - expected).norm(), 1e-6);
  }
  EXPECT_GT(checked, 300);
}

TEST(StereoRectifier, EveryRectifiedPixelComesFromInsideBothImages) {
  const StereoRectifier r(euroc_left(), euroc_right());
  for (int side = 0; side < 2; ++side) {
    double inside_margin = std::numeric_limits<double>::infinity();
    for (int u = 0; u < 752; ++u)
      for (int v : {0, 479}) {
        for (const Eigen::Vector2d& q : {Eigen::Vector2d(u, v), Eigen::Vector2d(v * 751.0 / 479, u * 479.0 / 751)}) {
          Eigen::Vector2d px;
          ASSERT_TRUE(r.unrectify(side, q, px));
          inside_margin = std::min({inside_margin, px.x(), px.y(), 751 - px.x(), 479 - px.y()});
        }
      }
    EXPECT_GE(inside_margin, -0.5) << "side " << side;
    // ... and the common pinhole keeps all it can: the tightest side touches the image edge.
    EXPECT_LT(inside_margin, 2.0) << "side " << side;
  }
}

TEST(StereoRectifier, AnAlreadyRectifiedPinholePairIsLeftAsItIs) {
  CameraCalibration left;
  left.name = "cam0";
  left.width = 640, left.height = 480;
  left.fx = left.fy = 525, left.cx = 319.5, left.cy = 239.5;
  CameraCalibration right = left;
  right.name = "cam1";
  right.T_body_sensor(0, 3) = 0.11;
  const StereoRectifier r(left, right);
  EXPECT_TRUE(r.identity());
  EXPECT_NEAR(r.camera().fx, 525, 1e-9);
  EXPECT_NEAR(r.camera().cx, 319.5, 1e-9);
  EXPECT_NEAR(r.camera().cy, 239.5, 1e-9);
  EXPECT_NEAR(r.camera().baseline, 0.11, 1e-12);
  EXPECT_TRUE(r.T_body_rectified().isApprox(Eigen::Isometry3d::Identity()));
}

void expect_refused(CameraCalibration left, CameraCalibration right, const std::string& reason) {
  try {
    StereoRectifier r(left, right);
    ADD_FAILURE() << "accepted; expected a refusal with '" << reason << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(StereoRectifier, CalibrationsThatCannotBeRectifiedAreRefusedWithTheReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CameraCalibration coincident = euroc_right();
  coincident.T_body_sensor = euroc_left().T_body_sensor;  // parallel, same place: zero baseline
  expect_refused(euroc_left(), coincident, "'cam0' and 'cam1' are at the same position");
  CameraCalibration nan_extrinsic = euroc_right();
  nan_extrinsic.T_body_sensor(1, 3) = nan;
  expect_refused(euroc_left(), nan_extrinsic, "camera 'cam1': T_body_sensor is not finite");
  CameraCalibration inf_rotation = euroc_right();
  inf_rotation.T_body_sensor(0, 0) = std::numeric_limits<double>::infinity();
  expect_refused(euroc_left(), inf_rotation, "T_body_sensor is not finite");
  CameraCalibration scaled = euroc_right();
  scaled.T_body_sensor.topLeftCorner<3, 3>() *= 1.5;
  expect_refused(euroc_left(), scaled, "'cam1': T_body_sensor is not a rigid motion");
  CameraCalibration nan_focal = euroc_left();
  nan_focal.fx = nan;
  expect_refused(nan_focal, euroc_right(), "camera 'cam0' needs finite positive focal lengths");
  CameraCalibration nan_centre = euroc_left();
  nan_centre.cy = nan;
  expect_refused(nan_centre, euroc_right(), "camera 'cam0' has a non-finite principal point");
  CameraCalibration forward = euroc_left();  // the second camera 10 cm ahead of the first
  forward.name = "cam1";
  forward.T_body_sensor.topRightCorner<3, 1>() += forward.T_body_sensor.topLeftCorner<3, 3>() * Eigen::Vector3d(0, 0, 0.1);
  expect_refused(euroc_left(), forward, "within 30 degrees of the viewing direction");
  CameraCalibration apart = euroc_right();  // turned 90 degrees about its y axis
  apart.T_body_sensor.topLeftCorner<3, 3>() =
      apart.T_body_sensor.topLeftCorner<3, 3>() * Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  expect_refused(euroc_left(), apart, "degrees apart");
}

// ORB features (default extractor) of a rectified pair: the left ones in `frame`, indexed.
void extract_pair(const cv::Mat& left, const cv::Mat& right, const Camera& camera, Frame& frame, Features& right_features) {
  OrbExtractor orb_left({}, left.cols, left.rows), orb_right({}, right.cols, right.rows);
  orb_left.extract(left, frame.features);
  orb_right.extract(right, right_features);
  camera.undistort(frame.features.keys, frame.points);
  frame.index(camera);
}

// A textured scene seen by a rectified pair with a known disparity: both images are the same
// 4x-resolution picture averaged down, the right one from a window shifted by `shift4` fine
// pixels, so the disparity is shift4 / 4 px exactly and neither image is resampled more than
// the other. `brightness` is added to the right image (cameras of different gain).
void expect_sub_pixel_disparity(int brightness) {
  constexpr int kW = 640, kH = 480, kFine = 4, kShift4 = 49;  // 12.25 px
  cv::Mat fine = test::textured_image(kW * kFine + 64 * kFine, kH * kFine, 7);
  cv::GaussianBlur(fine, fine, {0, 0}, kFine * 0.7);  // a lens' blur, 0.7 px
  cv::Mat left, right;
  cv::resize(fine(cv::Rect(32 * kFine, 0, kW * kFine, kH * kFine)), left, {kW, kH}, 0, 0, cv::INTER_AREA);
  cv::resize(fine(cv::Rect(32 * kFine + kShift4, 0, kW * kFine, kH * kFine)), right, {kW, kH}, 0, 0, cv::INTER_AREA);
  right += cv::Scalar(brightness);
  // A point at left column u is at right column u - 12.25.
  const double disparity = static_cast<double>(kShift4) / kFine;
  const Camera camera(kW, kH, 500, 500, 319.5, 239.5, 0.1);
  const ScaleLevels levels(ExtractorConfig{}.levels, ExtractorConfig{}.scale_factor);
  Frame frame;
  Features right_features;
  extract_pair(left, right, camera, frame, right_features);
  StereoMatcher matcher({}, camera, levels);
  const int matched = matcher.match(right_features, left, right, frame);
  EXPECT_GT(matched, static_cast<int>(frame.size() * 2 / 5));
  std::vector<double> errors;
  for (size_t i = 0; i < frame.size(); ++i) {
    if (!frame.has_depth(i)) continue;
    const double d = frame.points[i].x - frame.u_right[i];
    EXPECT_NEAR(frame.depth[i], camera.bf / d, 1e-3);
    errors.push_back(std::abs(d - disparity));
  }
  ASSERT_FALSE(errors.empty());
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2], p90 = errors[errors.size() * 9 / 10];
  EXPECT_LT(median, 0.05);
  EXPECT_LT(p90, 0.15);
  std::printf("[ stereo ] brightness +%d: %d of %zu features matched, |disparity error| median %.3f px, "
              "90%% %.3f px\n", brightness, matched, frame.size(), median, p90);
}

TEST(StereoMatcher, RecoversASubPixelDisparityToAFewHundredthsOfAPixel) { expect_sub_pixel_disparity(0); }

TEST(StereoMatcher, ABrightnessOffsetBetweenTheCamerasDoesNotBiasTheDisparity) { expect_sub_pixel_disparity(20); }

TEST(StereoMatcher, NoMatchBeyondTheLargestDisparity) {
  constexpr int kW = 640, kH = 480;
  const cv::Mat base = test::textured_image(kW + 64, kH, 9);
  const cv::Mat left = base(cv::Rect(0, 0, kW, kH)).clone(), right = base(cv::Rect(40, 0, kW, kH)).clone();
  const Camera camera(kW, kH, 500, 500, 319.5, 239.5, 0.1);
  const ScaleLevels levels(ExtractorConfig{}.levels, ExtractorConfig{}.scale_factor);
  Frame frame;
  Features right_features;
  extract_pair(left, right, camera, frame, right_features);
  StereoMatchSettings narrow;
  narrow.max_disparity = 30;  // the true disparity is 40
  StereoMatcher limited(narrow, camera, levels);
  const int within = limited.match(right_features, left, right, frame);
  StereoMatcher wide({}, camera, levels);
  const int all = wide.match(right_features, left, right, frame);
  EXPECT_GT(all, static_cast<int>(frame.size() / 2));
  EXPECT_LT(within, all / 10);
}

}  // namespace
}  // namespace slamperf::sparse_orb
