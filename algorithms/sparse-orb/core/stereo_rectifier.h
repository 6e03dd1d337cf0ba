// Rectification of a calibrated stereo pair: both cameras rotated about their centres so that
// their image rows are epipolar lines, imaged through one common pinhole (fx = fy, same cx, cy),
// the right camera at +baseline along the rectified x axis. The common pinhole keeps only what
// both lenses see (OpenCV's stereoRectify with alpha 0): no invalid border in the images.
#pragma once

#include "camera.h"
#include "camera_model.h"

#include <opencv2/core.hpp>

#include <Eigen/Geometry>

#include <string>

namespace slamperf::sparse_orb {

struct CameraCalibration {
  std::string name;
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  LensModel lens;
  Eigen::Matrix4d T_body_sensor = Eigen::Matrix4d::Identity();
};

class StereoRectifier {
 public:
  // Throws std::invalid_argument naming the camera and what makes rectification impossible:
  // non-finite or non-positive intrinsics, an extrinsic that is not a finite rigid motion, a
  // baseline of (almost) zero or along the viewing direction, cameras looking too far apart,
  // images without a common part.
  StereoRectifier(const CameraCalibration& left, const CameraCalibration& right);

  // The rectified left camera (no lens, the stereo baseline), images of the left one's size.
  const Camera& camera() const { return camera_; }
  // Rotation from camera `side` (0 left, 1 right) to the rectified frame.
  const Eigen::Matrix3d& rotation(int side) const { return R_[side]; }
  // The rectified left camera in the body frame.
  Eigen::Isometry3d T_body_rectified() const { return T_body_rectified_; }
  // True when rectification changes nothing (pinhole cameras already rectified to this pinhole).
  bool identity() const { return identity_; }

  // A pixel of camera `side` to the rectified image, and back; false where the lens model has
  // no inverse or the ray points behind the other frame.
  bool rectify(int side, const Eigen::Vector2d& pixel, Eigen::Vector2d& rectified) const;
  bool unrectify(int side, const Eigen::Vector2d& rectified, Eigen::Vector2d& pixel) const;

  // Resamples an image of camera `side` (bilinear) into the rectified image.
  void rectify_image(int side, const cv::Mat& image, cv::Mat& out) const;

 private:
  CameraCalibration calib_[2];
  Eigen::Matrix3d R_[2];
  Camera camera_;
  Eigen::Isometry3d T_body_rectified_ = Eigen::Isometry3d::Identity();
  bool identity_ = false;
  cv::Mat map_xy_[2], map_interp_[2];  // fixed-point maps for cv::remap
};

}  // namespace slamperf::sparse_orb
