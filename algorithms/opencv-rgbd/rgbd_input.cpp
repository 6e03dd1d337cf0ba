#include "rgbd_input.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace opencv_rgbd {

void RgbdInput::configure(uint32_t rgb_id, uint32_t depth_id, double depth_scale) {
  if (!(depth_scale > 0)) throw std::invalid_argument("depth sensor has no depth scale");
  rgb_id_ = rgb_id;
  depth_id_ = depth_id;
  metres_per_unit_ = 1.0 / depth_scale;
}

bool RgbdInput::add(const slamperf_frame& f) {
  const int w = static_cast<int>(f.width), h = static_cast<int>(f.height);
  if (f.sensor_id == rgb_id_ && f.pixel_format == SLAMPERF_PIXEL_RGB8) {
    cv::Mat(h, w, CV_8UC3, const_cast<void*>(f.data), f.stride_bytes).copyTo(rgb_);
    have_rgb_ = true;
  } else if (f.sensor_id == depth_id_ && f.pixel_format == SLAMPERF_PIXEL_DEPTH_U16) {
    cv::Mat(h, w, CV_16UC1, const_cast<void*>(f.data), f.stride_bytes).copyTo(depth_raw_);
    have_depth_ = true;
    timestamp_ns_ = f.timestamp_ns;  // the pose belongs to the depth frame's time
  } else {
    return false;
  }
  return have_rgb_ && have_depth_;
}

void RgbdInput::take(cv::Mat& grey, cv::Mat& depth_m) {
  cv::cvtColor(rgb_, grey, cv::COLOR_RGB2GRAY);
  depth_raw_.convertTo(depth_m, CV_32FC1, metres_per_unit_);
  depth_m.setTo(std::numeric_limits<float>::quiet_NaN(), depth_raw_ == 0);
  have_rgb_ = have_depth_ = false;
}

}  // namespace opencv_rgbd
