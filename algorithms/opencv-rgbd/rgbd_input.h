// Collects an RGB + depth pair from the frame stream and converts it to what cv::rgbd wants:
// CV_8UC1 grey and CV_32FC1 depth in metres (NaN where there is no measurement).
#pragma once

#include <slamperf/plugin.h>

#include <opencv2/core.hpp>

#include <cstdint>

namespace opencv_rgbd {

class RgbdInput {
 public:
  void configure(uint32_t rgb_id, uint32_t depth_id, double depth_scale);
  // Copies the frame; true once both an RGB and a depth frame arrived since the last take().
  bool add(const slamperf_frame& frame);
  // Converts the stored pair (grey, depth metres) and resets the pair.
  void take(cv::Mat& grey, cv::Mat& depth_m);
  int64_t timestamp_ns() const { return timestamp_ns_; }

 private:
  uint32_t rgb_id_ = 0, depth_id_ = 0;
  double metres_per_unit_ = 0;
  cv::Mat rgb_, depth_raw_;
  bool have_rgb_ = false, have_depth_ = false;
  int64_t timestamp_ns_ = 0;
};

}  // namespace opencv_rgbd
