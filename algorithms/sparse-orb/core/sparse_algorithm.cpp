#include "sparse_algorithm.h"

#include "algorithms/common/ply/point_cloud_ply.h"

#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace slamperf::sparse_orb {
namespace {

// Left and right images further apart in time than this are not one stereo pair.
constexpr int64_t kMaxStereoSkewNs = 5'000'000;

std::string sensor_name(const slamperf_sensor_info& s, const char* fallback) { return s.name ? s.name : fallback; }

Eigen::Isometry3d to_isometry(const double* row_major) {
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = row_major[i];
  Eigen::Isometry3d T;
  T.matrix() = m;
  return T;
}

// Copies an image frame after checking it against its sensor's size and format.
void copy_image(const slamperf_frame& f, int width, int height, int type, uint32_t format, const char* what,
                cv::Mat& out) {
  const size_t row = static_cast<size_t>(width) * CV_ELEM_SIZE(type);
  if (f.width != static_cast<uint32_t>(width) || f.height != static_cast<uint32_t>(height) ||
      f.pixel_format != format || f.stride_bytes < row ||
      f.size_bytes < static_cast<uint64_t>(f.stride_bytes) * (f.height - 1) + row)
    throw std::invalid_argument(std::string(what) + " frame at t=" + std::to_string(f.timestamp_ns) +
                                " ns does not match the sensor's size/format");
  cv::Mat(height, width, type, const_cast<void*>(f.data), f.stride_bytes).copyTo(out);
}

CameraCalibration calibration(const slamperf_sensor_info& s) {
  CameraCalibration c;
  c.name = sensor_name(s, "camera");
  c.width = static_cast<int>(s.camera.width);
  c.height = static_cast<int>(s.camera.height);
  c.fx = s.camera.fx;
  c.fy = s.camera.fy;
  c.cx = s.camera.cx;
  c.cy = s.camera.cy;
  c.lens = lens_model(s.camera, c.name);
  for (int i = 0; i < 16; ++i) c.T_body_sensor(i / 4, i % 4) = s.T_body_sensor[i];
  return c;
}

}  // namespace

SparseAlgorithm::SparseAlgorithm(Host host) : Algorithm(host) { declare_parameters(host); }

SparseAlgorithm::~SparseAlgorithm() {
  // The end of the run (clean): untimed, and the map is final.
  const std::string dir = host().output_dir();
  if (!tracker_ || config_.cloud_file.empty() || dir.empty()) return;
  try {
    world_cloud();
    ply::write_points(std::filesystem::path(dir) / config_.cloud_file, cloud_, "slamperf sparse-orb map points");
  } catch (const std::exception& e) {
    host().log(SLAMPERF_LOG_WARNING, std::string("sparse map not written: ") + e.what());
  }
}

void SparseAlgorithm::world_cloud() {
  tracker_->wait_mapping();
  cloud_ = tracker_->cloud();
  // Map points are in the first camera's frame; the cloud is in the world (body) frame.
  for (size_t i = 0; i + 2 < cloud_.size(); i += 3) {
    const Eigen::Vector3d p = T_body_camera_ * Eigen::Vector3d(cloud_[i], cloud_[i + 1], cloud_[i + 2]);
    for (int a = 0; a < 3; ++a) cloud_[i + static_cast<size_t>(a)] = static_cast<float>(p[a]);
  }
}

bool SparseAlgorithm::init(std::span<const slamperf_sensor_info> sensors) {
  config_ = read_config(host());
  const slamperf_sensor_info* rgb = nullptr;
  const slamperf_sensor_info* depth = nullptr;
  std::vector<const slamperf_sensor_info*> grey;
  for (const auto& s : sensors) {
    if (s.type == SLAMPERF_SENSOR_RGB && !rgb) rgb = &s;
    if (s.type == SLAMPERF_SENSOR_DEPTH && !depth) depth = &s;
    if (s.type == SLAMPERF_SENSOR_GREY) grey.push_back(&s);
  }
  if (grey.size() >= 2) {
    init_stereo(*grey[0], *grey[1]);
  } else if (rgb && depth) {
    init_rgbd(*rgb, *depth);
  } else if (grey.size() == 1 || rgb) {
    init_mono(grey.size() == 1 ? *grey[0] : *rgb);
  } else {
    throw std::invalid_argument("sparse feature SLAM needs two grey cameras (stereo), an RGB and a depth camera, "
                                "or one grey or RGB camera (monocular); the sensors given have no camera");
  }
  tracker_ = std::make_unique<Tracker>(config_.tracking, camera_,
                                       ScaleLevels(config_.extractor.levels, config_.extractor.scale_factor));
  const char* names[kPhaseCount] = {"extraction", "stereo-matching", "tracking", "local-mapping"};
  for (int p = 0; p < kPhaseCount; ++p) {
    phase_ids_[p] = host().add_phase(names[p]);
    if (phase_ids_[p] < 0) throw std::runtime_error(std::string("cannot declare phase ") + names[p]);
  }
  host().log(SLAMPERF_LOG_INFO, tracker_->mapping_concurrent()
                                    ? "local BA in a mapping thread beside tracking (threads=2)"
                                    : "local BA inline in each keyframe's frame (threads=1)");
  return true;
}

void SparseAlgorithm::init_rgbd(const slamperf_sensor_info& rgb, const slamperf_sensor_info& depth) {
  const slamperf_camera_info& c = rgb.camera;
  if (c.pixel_format != SLAMPERF_PIXEL_RGB8)
    throw std::invalid_argument("camera '" + sensor_name(rgb, "rgb") + "' is not RGB8");
  if (depth.camera.pixel_format != SLAMPERF_PIXEL_DEPTH_U16 || !(depth.camera.depth_scale > 0))
    throw std::invalid_argument("depth sensor '" + sensor_name(depth, "depth") +
                                "' is not DEPTH_U16 with a positive depth_scale");
  if (depth.camera.width != c.width || depth.camera.height != c.height)
    throw std::invalid_argument("depth must be registered to the RGB image (same size)");
  if (!(c.fx > 0 && c.fy > 0)) throw std::invalid_argument("camera '" + sensor_name(rgb, "rgb") + "' needs positive focal lengths");
  const int w = static_cast<int>(c.width), h = static_cast<int>(c.height);
  camera_ = Camera(w, h, c.fx, c.fy, c.cx, c.cy, config_.tracking.virtual_baseline,
                   lens_model(c, sensor_name(rgb, "rgb")));
  rgb_id_ = rgb.id;
  depth_id_ = depth.id;
  metres_per_unit_ = 1.0 / depth.camera.depth_scale;
  T_body_camera_ = to_isometry(rgb.T_body_sensor);
  extractor_ = make_extractor(config_.extractor, w, h);
  host().log(SLAMPERF_LOG_INFO, "sparse SLAM, RGB-D as virtual stereo; " + extractor_->describe());
}

void SparseAlgorithm::init_stereo(const slamperf_sensor_info& left, const slamperf_sensor_info& right) {
  for (const slamperf_sensor_info* s : {&left, &right})
    if (s->camera.pixel_format != SLAMPERF_PIXEL_GREY8)
      throw std::invalid_argument("camera '" + sensor_name(*s, "grey") + "' is not GREY8");
  stereo_ = true;
  rectifier_ = std::make_unique<StereoRectifier>(calibration(left), calibration(right));
  camera_ = rectifier_->camera();
  stereo_matcher_ = std::make_unique<StereoMatcher>(
      config_.stereo, camera_, ScaleLevels(config_.extractor.levels, config_.extractor.scale_factor));
  rgb_id_ = left.id;
  depth_id_ = right.id;
  raw_size_[0] = {static_cast<int>(left.camera.width), static_cast<int>(left.camera.height)};
  raw_size_[1] = {static_cast<int>(right.camera.width), static_cast<int>(right.camera.height)};
  T_body_camera_ = rectifier_->T_body_rectified();
  extractor_ = make_extractor(config_.extractor, camera_.width, camera_.height);
  right_extractor_ = make_extractor(config_.extractor, camera_.width, camera_.height);
  char line[256];
  std::snprintf(line, sizeof line, "sparse SLAM, stereo '%s' + '%s' rectified to f %.2f px, c (%.2f, %.2f), "
                "baseline %.4f m; ", sensor_name(left, "left").c_str(), sensor_name(right, "right").c_str(),
                camera_.fx, camera_.cx, camera_.cy, camera_.baseline);
  host().log(SLAMPERF_LOG_INFO, line + extractor_->describe());
}

void SparseAlgorithm::init_mono(const slamperf_sensor_info& camera) {
  const slamperf_camera_info& c = camera.camera;
  const std::string name = sensor_name(camera, "camera");
  mono_ = true;
  mono_grey_ = camera.type == SLAMPERF_SENSOR_GREY;
  if (c.pixel_format != (mono_grey_ ? SLAMPERF_PIXEL_GREY8 : SLAMPERF_PIXEL_RGB8))
    throw std::invalid_argument("camera '" + name + "' is not " + (mono_grey_ ? "GREY8" : "RGB8"));
  if (!(c.fx > 0 && c.fy > 0)) throw std::invalid_argument("camera '" + name + "' needs positive focal lengths");
  const int w = static_cast<int>(c.width), h = static_cast<int>(c.height);
  camera_ = Camera(w, h, c.fx, c.fy, c.cx, c.cy, 0, lens_model(c, name));  // no baseline: monocular
  rgb_id_ = camera.id;
  T_body_camera_ = to_isometry(camera.T_body_sensor);
  extractor_ = make_extractor(config_.extractor, w, h);
  host().log(SLAMPERF_LOG_INFO, "sparse SLAM, monocular '" + name + "' (two-view initialisation, scale " +
                                    "arbitrary); " + extractor_->describe());
}

bool SparseAlgorithm::update_frame(const slamperf_frame& f) {
  if (mono_) {
    if (f.sensor_id != rgb_id_) return false;
    if (mono_grey_)
      copy_image(f, camera_.width, camera_.height, CV_8UC1, SLAMPERF_PIXEL_GREY8, "grey", grey_);
    else
      copy_image(f, camera_.width, camera_.height, CV_8UC3, SLAMPERF_PIXEL_RGB8, "RGB", rgb_);
    timestamp_ns_ = f.timestamp_ns;
    return true;
  }
  if (stereo_) {
    // Left and right images of one time step; the pose belongs to the left one's time. An
    // image whose partner is missing waits until one of its own time replaces it.
    if (f.sensor_id == rgb_id_) {
      copy_image(f, raw_size_[0].width, raw_size_[0].height, CV_8UC1, SLAMPERF_PIXEL_GREY8, "left", grey_raw_);
      have_rgb_ = true;
      timestamp_ns_ = f.timestamp_ns;
    } else if (f.sensor_id == depth_id_) {
      copy_image(f, raw_size_[1].width, raw_size_[1].height, CV_8UC1, SLAMPERF_PIXEL_GREY8, "right", raw_right_);
      have_depth_ = true;
      right_timestamp_ns_ = f.timestamp_ns;
    } else {
      return false;
    }
    return have_rgb_ && have_depth_ && std::abs(timestamp_ns_ - right_timestamp_ns_) <= kMaxStereoSkewNs;
  }
  if (f.sensor_id == rgb_id_) {
    copy_image(f, camera_.width, camera_.height, CV_8UC3, SLAMPERF_PIXEL_RGB8, "RGB", rgb_);
    have_rgb_ = true;
  } else if (f.sensor_id == depth_id_) {
    copy_image(f, camera_.width, camera_.height, CV_16UC1, SLAMPERF_PIXEL_DEPTH_U16, "depth", depth_);
    have_depth_ = true;
    timestamp_ns_ = f.timestamp_ns;  // the pose belongs to the depth frame's time
  } else {
    return false;
  }
  return have_rgb_ && have_depth_;
}

bool SparseAlgorithm::process_once() {
  have_rgb_ = have_depth_ = false;
  frame_.timestamp_ns = timestamp_ns_;
  {
    ScopedPhase phase(host(), phase_ids_[kExtraction]);
    if (stereo_) {
      rectifier_->rectify_image(0, grey_raw_, grey_);
      rectifier_->rectify_image(1, raw_right_, right_grey_);
      extractor_->extract(grey_, frame_.features);
      right_extractor_->extract(right_grey_, right_features_);
    } else {
      if (!mono_grey_) cv::cvtColor(rgb_, grey_, cv::COLOR_RGB2GRAY);
      extractor_->extract(grey_, frame_.features);
    }
  }
  {
    ScopedPhase phase(host(), phase_ids_[kStereoMatching]);
    camera_.undistort(frame_.features.keys, frame_.points);  // a copy once rectified
    frame_.index(camera_);
    if (stereo_) {
      stereo_matcher_->match(right_features_, grey_, right_grey_, frame_);
    } else if (mono_) {
      frame_.depth.assign(frame_.size(), -1.f);
      frame_.u_right.assign(frame_.size(), -1.f);
    } else {
      attach_depth(frame_, camera_, depth_, metres_per_unit_);
    }
  }
  {
    ScopedPhase phase(host(), phase_ids_[kTracking]);
    status_ = tracker_->track(frame_).status;
  }
  {
    ScopedPhase phase(host(), phase_ids_[kLocalMapping]);
    if (tracker_->wants_keyframe(frame_))
      tracker_->insert_keyframe(frame_, tracker_->mapping_concurrent() ? ConcurrentPhase(host(), phase_ids_[kLocalMapping])
                                                                       : ConcurrentPhase());
  }
  T_cw_ = frame_.T_cw;
  tracker_->finish(frame_);
  return true;
}

bool SparseAlgorithm::update_outputs(slamperf_outputs& outputs) {
  // World = body at the first frame: T_world_body = T_bc * T_c0_c * T_bc^-1.
  const Eigen::Matrix4d T_world_body = (T_body_camera_ * T_cw_.inverse() * T_body_camera_.inverse()).matrix();
  for (int i = 0; i < 16; ++i) outputs.T_world_body[i] = T_world_body(i / 4, i % 4);
  outputs.timestamp_ns = timestamp_ns_;
  outputs.tracking_status = status_;
  if (outputs.want_point_cloud) {
    world_cloud();
    outputs.points_xyz = cloud_.data();
    outputs.point_count = cloud_.size() / 3;
  }
  return true;
}

}  // namespace slamperf::sparse_orb
