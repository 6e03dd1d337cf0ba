// The tracked camera as the sparse SLAM sees it: a pinhole (keypoints are undistorted before
// use) plus the stereo baseline, real or the virtual one RGB-D depth is expressed with.
#pragma once

#include "camera_model.h"

#include <opencv2/core.hpp>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace slamperf::sparse_orb {

struct Camera {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double baseline = 0;  // metres
  double bf = 0;        // fx * baseline: disparity (px) times depth (m)
  LensModel lens;  // of the images keypoints are detected in; none once rectified

  Camera() = default;
  Camera(int w, int h, double fx_, double fy_, double cx_, double cy_, double baseline_m,
         const LensModel& lens_model = {});

  Eigen::Vector2d project(const Eigen::Vector3d& p_c) const {
    return {fx * p_c.x() / p_c.z() + cx, fy * p_c.y() / p_c.z() + cy};
  }
  Eigen::Vector3d back_project(double u, double v, double depth) const {
    return {(u - cx) * depth / fx, (v - cy) * depth / fy, depth};
  }
  bool in_image(double u, double v) const { return u >= 0 && v >= 0 && u < width && v < height; }

  // Pinhole coordinates of distorted pixel positions (a copy when there is no distortion); a
  // position the lens model cannot invert becomes (-1, -1), outside every image.
  void undistort(const std::vector<cv::KeyPoint>& keys, std::vector<cv::Point2f>& out) const;
};

}  // namespace slamperf::sparse_orb
