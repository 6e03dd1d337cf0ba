// Builds the cv::rgbd odometry selected by the plugin's parameters.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/rgbd.hpp>

#include <string>
#include <vector>

namespace opencv_rgbd {

struct OdometrySettings {
  std::string method;          // rgbd | icp | rgbd-icp | fast-icp
  double min_depth = 0;        // m
  double max_depth = 4;        // m
  double max_depth_diff = 0.07;  // m
  double max_points_part = 0.07; // fraction of valid pixels used (speed knob)
  double max_translation = 0.15; // m per frame-to-keyframe solve, else failure
  double max_rotation = 15;      // degrees
  std::vector<int> iterations;   // per pyramid level, finest first; empty = OpenCV default
};

// Throws std::invalid_argument for an unknown method.
cv::Ptr<cv::rgbd::Odometry> make_odometry(const OdometrySettings& s, const cv::Mat& camera_matrix);

// True when the method needs the grey image (photometric term).
bool uses_image(const std::string& method);

}  // namespace opencv_rgbd
