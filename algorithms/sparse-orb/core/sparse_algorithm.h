// The slamperf plugin side of the sparse feature SLAM, shared by every extraction back-end:
// sensor checks, stereo (rectified, matched along rows) or RGB-D frame pairs or one camera
// (monocular), phases, outputs
// (pose, status, the sparse map as cloud).
#pragma once

#include "camera.h"
#include "feature_set.h"
#include "frame.h"
#include "sparse_config.h"
#include "stereo_matcher.h"
#include "stereo_rectifier.h"
#include "tracker.h"

#include <slamperf/plugin.hpp>

#include <opencv2/core.hpp>

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace slamperf::sparse_orb {

class SparseAlgorithm : public Algorithm {
 public:
  explicit SparseAlgorithm(Host host);
  ~SparseAlgorithm() override;  // writes the map's PLY

  bool init(std::span<const slamperf_sensor_info> sensors) override;
  bool update_frame(const slamperf_frame& frame) override;
  bool process_once() override;
  bool update_outputs(slamperf_outputs& outputs) override;

 protected:
  // Creates the extraction back-end once parameters are final (called from init).
  virtual std::unique_ptr<FeatureExtractor> make_extractor(const ExtractorConfig& config, int width, int height) = 0;

 private:
  enum Phase { kExtraction, kStereoMatching, kTracking, kLocalMapping, kPhaseCount };

  void init_rgbd(const slamperf_sensor_info& rgb, const slamperf_sensor_info& depth);
  void init_stereo(const slamperf_sensor_info& left, const slamperf_sensor_info& right);
  void init_mono(const slamperf_sensor_info& camera);
  // The map's good points in the world (body) frame, into cloud_.
  void world_cloud();

  Config config_;
  bool stereo_ = false, mono_ = false, mono_grey_ = false;
  Camera camera_;
  std::unique_ptr<FeatureExtractor> extractor_, right_extractor_;
  std::unique_ptr<StereoRectifier> rectifier_;
  std::unique_ptr<StereoMatcher> stereo_matcher_;
  std::unique_ptr<Tracker> tracker_;
  // RGB-D: colour and depth; stereo: left and right grey.
  uint32_t rgb_id_ = 0, depth_id_ = 0;
  double metres_per_unit_ = 0;
  Eigen::Isometry3d T_body_camera_ = Eigen::Isometry3d::Identity();
  cv::Mat rgb_, depth_, grey_, grey_raw_, raw_right_, right_grey_;
  cv::Size raw_size_[2];
  Features right_features_;
  bool have_rgb_ = false, have_depth_ = false;
  int64_t timestamp_ns_ = 0, right_timestamp_ns_ = 0;
  Frame frame_;
  Eigen::Isometry3d T_cw_ = Eigen::Isometry3d::Identity();
  slamperf_tracking_status status_ = SLAMPERF_TRACKING_INITIALISING;
  int32_t phase_ids_[kPhaseCount] = {};
  std::vector<float> cloud_;
};

}  // namespace slamperf::sparse_orb
