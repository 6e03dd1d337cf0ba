#include "camera.h"

#include <opencv2/calib3d.hpp>

namespace slamperf::sparse_orb {

Camera::Camera(int w, int h, double fx_, double fy_, double cx_, double cy_, double baseline_m,
               const std::array<double, 5>& radtan)
    : width(w), height(h), fx(fx_), fy(fy_), cx(cx_), cy(cy_), baseline(baseline_m), bf(fx_ * baseline_m),
      distortion(radtan) {
  for (double d : distortion) distorted = distorted || d != 0;
}

void Camera::undistort(const std::vector<cv::KeyPoint>& keys, std::vector<cv::Point2f>& out) const {
  out.resize(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) out[i] = keys[i].pt;
  if (!distorted || out.empty()) return;
  const cv::Matx33d K(fx, 0, cx, 0, fy, cy, 0, 0, 1);
  const cv::Mat D(1, 5, CV_64F, const_cast<double*>(distortion.data()));
  const cv::Mat distorted_points(static_cast<int>(out.size()), 1, CV_32FC2, out.data());
  cv::Mat pinhole;
  cv::undistortPoints(distorted_points, pinhole, K, D, cv::noArray(), K);
  for (size_t i = 0; i < out.size(); ++i) out[i] = pinhole.at<cv::Point2f>(static_cast<int>(i));
}

}  // namespace slamperf::sparse_orb
