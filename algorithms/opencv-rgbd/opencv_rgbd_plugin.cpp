// The opencv-rgbd plugin: frame-to-keyframe RGB-D odometry with OpenCV 4.6 contrib cv::rgbd.
//
// Each frame is registered against the current keyframe (not the previous frame), which keeps
// drift low while the camera stays near it; a new keyframe is taken when the motion from the
// keyframe exceeds keyframe-translation / keyframe-rotation, or when registration fails (the
// frame is then reported LOST and becomes the new anchor at the last known pose).
#include <slamperf/plugin.hpp>

#include <opencv2/core.hpp>


#include <cmath>
#include <cstring>
#include <optional>

#include "odometry_factory.h"
#include "rgbd_input.h"

namespace opencv_rgbd {
namespace {

cv::Matx44d to_matx(const double* row_major) {
  cv::Matx44d m;
  std::memcpy(m.val, row_major, sizeof(m.val));
  return m;
}

double rotation_angle_deg(const cv::Matx44d& T) {
  double c = (T(0, 0) + T(1, 1) + T(2, 2) - 1.0) / 2.0;
  c = std::max(-1.0, std::min(1.0, c));
  return std::acos(c) * 180.0 / CV_PI;
}

double translation_norm(const cv::Matx44d& T) {
  return std::sqrt(T(0, 3) * T(0, 3) + T(1, 3) * T(1, 3) + T(2, 3) * T(2, 3));
}

class OpenCvRgbd final : public slamperf::Algorithm {
 public:
  explicit OpenCvRgbd(slamperf::Host h) : Algorithm(h) {
    h.declare_string("method", "cv::rgbd odometry: photometric (rgbd), geometric (icp), both "
                     "(rgbd-icp) or KinFu's projective ICP (fast-icp)",
                     "rgbd-icp", "rgbd|icp|rgbd-icp|fast-icp");
    h.declare_double("min-depth", "ignore depth below this [m]", "0", 0, 10);
    h.declare_double("max-depth", "ignore depth beyond this [m]", "4", 0.1, 20);
    h.declare_double("max-depth-diff", "max depth difference of correspondences [m]", "0.07",
                     0.001, 1);
    h.declare_double("max-points-part", "fraction of valid pixels used per level", "0.07", 0.001,
                     1);
    h.declare_double("max-translation", "larger solved motions are failures [m]", "0.15", 0.001,
                     10);
    h.declare_double("max-rotation", "larger solved rotations are failures [deg]", "15", 0.1,
                     180);
    h.declare_vector(SLAMPERF_PARAM_INT_VECTOR, "iterations",
                     "iterations per pyramid level, finest first", "7,7,7,10", 0, nullptr, true, 1,
                     100);
    h.declare_double("keyframe-translation", "take a new keyframe beyond this motion [m]", "0.1",
                     0, 10);
    h.declare_double("keyframe-rotation", "take a new keyframe beyond this rotation [deg]", "10",
                     0, 180);
  }

  bool init(std::span<const slamperf_sensor_info> sensors) override {
    const slamperf_sensor_info* rgb = nullptr;
    const slamperf_sensor_info* depth = nullptr;
    for (const auto& s : sensors) {
      if (s.type == SLAMPERF_SENSOR_RGB && !rgb) rgb = &s;
      if (s.type == SLAMPERF_SENSOR_DEPTH && !depth) depth = &s;
    }
    if (!rgb || !depth) {
      host().log(SLAMPERF_LOG_ERROR, "opencv-rgbd needs an RGB and a depth camera");
      return false;
    }
    if (rgb->camera.width != depth->camera.width || rgb->camera.height != depth->camera.height) {
      host().log(SLAMPERF_LOG_ERROR, "opencv-rgbd needs depth registered to the RGB image "
                                     "(same size)");
      return false;
    }
    input_.configure(rgb->id, depth->id, depth->camera.depth_scale);

    OdometrySettings s;
    s.method = host().get_string("method");
    s.min_depth = host().get_double("min-depth");
    s.max_depth = host().get_double("max-depth");
    s.max_depth_diff = host().get_double("max-depth-diff");
    s.max_points_part = host().get_double("max-points-part");
    s.max_translation = host().get_double("max-translation");
    s.max_rotation = host().get_double("max-rotation");
    for (long long it : host().get_int_vector("iterations")) s.iterations.push_back(int(it));
    keyframe_translation_ = host().get_double("keyframe-translation");
    keyframe_rotation_ = host().get_double("keyframe-rotation");
    use_image_ = uses_image(s.method);

    // Depth is registered to the RGB camera, so the RGB intrinsics apply to both.
    cv::Mat K = (cv::Mat_<float>(3, 3) << float(rgb->camera.fx), 0.f, float(rgb->camera.cx), 0.f,
                 float(rgb->camera.fy), float(rgb->camera.cy), 0.f, 0.f, 1.f);
    odometry_ = make_odometry(s, K);
    T_body_cam_ = to_matx(rgb->T_body_sensor);
    T_cam_body_ = T_body_cam_.inv();
    T_world_cam_ = T_body_cam_;  // the body starts at the world origin
    T_world_keyframe_ = T_world_cam_;
    phase_prepare_ = host().add_phase("preprocessing");
    phase_track_ = host().add_phase("tracking");
    return true;
  }

  bool update_frame(const slamperf_frame& frame) override { return input_.add(frame); }

  bool process_once() override {
    cv::Ptr<cv::rgbd::OdometryFrame> current;
    {
      slamperf::ScopedPhase phase(host(), phase_prepare_);
      cv::Mat grey, depth;
      input_.take(grey, depth);
      current = cv::rgbd::OdometryFrame::create(use_image_ ? grey : cv::Mat(), depth);
      if (!use_image_) current->image = grey;  // some variants still check the image size
    }
    slamperf::ScopedPhase phase(host(), phase_track_);
    timestamp_ns_ = input_.timestamp_ns();
    if (!keyframe_) {
      keyframe_ = current;
      status_ = SLAMPERF_TRACKING_OK;
      return true;
    }
    cv::Mat Rt;  // T_keyframe_current: maps current-frame points into the keyframe
    bool ok = false;
    try {
      ok = odometry_->compute(current, keyframe_, Rt, last_relative_ ? cv::Mat(*last_relative_) : cv::Mat());
    } catch (const cv::Exception& e) {
      host().log(SLAMPERF_LOG_WARNING, std::string("odometry failed: ") + e.what());
      ok = false;
    }
    if (ok) {
      cv::Matx44d T_kf_cur(reinterpret_cast<const double*>(Rt.ptr<double>()));
      T_world_cam_ = T_world_keyframe_ * T_kf_cur;
      status_ = SLAMPERF_TRACKING_OK;
      last_relative_ = T_kf_cur;
      if (translation_norm(T_kf_cur) > keyframe_translation_ ||
          rotation_angle_deg(T_kf_cur) > keyframe_rotation_)
        switch_keyframe(current);
    } else {
      // Keep the last pose and re-anchor on this frame.
      status_ = SLAMPERF_TRACKING_LOST;
      switch_keyframe(current);
    }
    return true;
  }

  bool update_outputs(slamperf_outputs& out) override {
    const cv::Matx44d T_world_body = T_world_cam_ * T_cam_body_;
    std::memcpy(out.T_world_body, T_world_body.val, sizeof(out.T_world_body));
    out.timestamp_ns = timestamp_ns_;
    out.tracking_status = status_;
    return true;
  }

 private:
  void switch_keyframe(const cv::Ptr<cv::rgbd::OdometryFrame>& frame) {
    keyframe_ = frame;
    T_world_keyframe_ = T_world_cam_;
    last_relative_.reset();
  }

  RgbdInput input_;
  cv::Ptr<cv::rgbd::Odometry> odometry_;
  cv::Ptr<cv::rgbd::OdometryFrame> keyframe_;
  std::optional<cv::Matx44d> last_relative_;
  cv::Matx44d T_body_cam_, T_cam_body_, T_world_cam_, T_world_keyframe_;
  double keyframe_translation_ = 0.1, keyframe_rotation_ = 10;
  bool use_image_ = true;
  uint32_t status_ = SLAMPERF_TRACKING_INITIALISING;
  int64_t timestamp_ns_ = 0;
  int32_t phase_prepare_ = -1, phase_track_ = -1;
};

}  // namespace
}  // namespace opencv_rgbd

SLAMPERF_PLUGIN(opencv_rgbd::OpenCvRgbd, "opencv-rgbd", "1.0",
                "OpenCV 4.6 contrib cv::rgbd odometry (RgbdOdometry, ICPOdometry, "
                "RgbdICPOdometry, FastICPOdometry), frame-to-keyframe",
                SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
