#include "odometry_factory.h"

#include <stdexcept>

namespace opencv_rgbd {

bool uses_image(const std::string& method) { return method == "rgbd" || method == "rgbd-icp"; }

cv::Ptr<cv::rgbd::Odometry> make_odometry(const OdometrySettings& s, const cv::Mat& K) {
  const auto min_d = static_cast<float>(s.min_depth);
  const auto max_d = static_cast<float>(s.max_depth);
  const auto diff = static_cast<float>(s.max_depth_diff);
  const auto part = static_cast<float>(s.max_points_part);
  const double max_rot_rad = s.max_rotation;  // OpenCV takes degrees for maxRotation
  if (s.method == "rgbd") {
    auto o = cv::rgbd::RgbdOdometry::create(K, min_d, max_d, diff, s.iterations, {}, part);
    o->setMaxTranslation(s.max_translation);
    o->setMaxRotation(max_rot_rad);
    return o;
  }
  if (s.method == "icp") {
    auto o = cv::rgbd::ICPOdometry::create(K, min_d, max_d, diff, part, s.iterations);
    o->setMaxTranslation(s.max_translation);
    o->setMaxRotation(max_rot_rad);
    return o;
  }
  if (s.method == "rgbd-icp") {
    auto o = cv::rgbd::RgbdICPOdometry::create(K, min_d, max_d, diff, part, s.iterations);
    o->setMaxTranslation(s.max_translation);
    o->setMaxRotation(max_rot_rad);
    return o;
  }
  if (s.method == "fast-icp") {
    // KinFu's projective point-to-plane ICP; it has no motion limits of its own.
    return cv::rgbd::FastICPOdometry::create(K, diff, static_cast<float>(30. * CV_PI / 180.),
                                             0.04f, 4.5f, 7, s.iterations);
  }
  throw std::invalid_argument("unknown odometry method '" + s.method + "'");
}

}  // namespace opencv_rgbd
