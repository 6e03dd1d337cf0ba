// ORB extraction as OpenCL 1.2 kernels (orb_kernels.cl): the pyramid, FAST scores and peaks,
// the Gaussian blur, orientation and descriptors run on the device; the cells' corners and the
// quadtree (branchy, a few thousand candidates) on the host, from the scores read back. The
// kernels are built and every one launched once at construction, so neither cost lands in a
// frame.
#pragma once

#include "algorithms/common/opencl/cl_runtime.h"
#include "feature_set.h"
#include "orb_levels.h"
#include "sparse_config.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace slamperf::sparse_orb {

class OpenclExtractor final : public FeatureExtractor {
 public:
  // `gpu_memory` receives +bytes for the device buffers (and -bytes when they are released).
  OpenclExtractor(const ExtractorConfig& config, int width, int height, const ::slamperf::opencl::DeviceChoice& choice,
                  std::function<void(int64_t)> gpu_memory = {});
  ~OpenclExtractor() override;
  OpenclExtractor(const OpenclExtractor&) = delete;
  OpenclExtractor& operator=(const OpenclExtractor&) = delete;

  std::string describe() const override;
  void extract(const cv::Mat& grey, Features& out) override;

  double build_seconds() const { return rt_->build_seconds(); }
  double warm_up_seconds() const { return warm_up_seconds_; }
  // The levels as the device made them (read back; for tests).
  cv::Mat level_image(int level);

 private:
  cl_mem buffer(size_t bytes);
  void run2d(cl_kernel k, size_t w, size_t h);
  void run1d(cl_kernel k, size_t n);
  // The pyramid, FAST scores and peaks; then the blurred levels.
  void enqueue_levels(const cv::Mat& grey);
  void enqueue_blur();

  ExtractorConfig config_;
  OrbLevels levels_;
  ::slamperf::opencl::SelectedDevice device_;
  std::unique_ptr<::slamperf::opencl::Runtime> rt_;
  std::function<void(int64_t)> gpu_memory_;
  std::vector<std::pair<cl_mem, size_t>> buffers_;
  std::vector<size_t> offset_;  // each level's first byte in the level buffers
  size_t total_ = 0;            // bytes of all levels
  size_t total_rows_ = 0;       // rows of all levels
  cl_mem row_table_ = nullptr;  // per row of all levels: (level offset, cols, rows, y)
  cl_mem pyramid_ = nullptr, smoothed_ = nullptr, scores_ = nullptr, peaks_ = nullptr, blur_tmp_ = nullptr;
  std::vector<cl_mem> x_taps_, y_taps_;  // resize_level's tables, per level from 1
  cl_mem level_info_ = nullptr, blur_weights_ = nullptr, extent_ = nullptr, pattern_ = nullptr;
  cl_mem keys_ = nullptr, angles_ = nullptr, descriptors_ = nullptr;
  size_t key_capacity_ = 0;
  cl_kernel k_resize_ = nullptr, k_scores_ = nullptr, k_peaks_ = nullptr, k_blur_rows_ = nullptr,
            k_blur_columns_ = nullptr, k_describe_ = nullptr;
  size_t local2d_[2] = {8, 16};
  size_t local1d_ = 64;
  cv::Mat grey_copy_;  // a continuous copy where the input is a view
  std::vector<uint8_t> scores_host_, peaks_host_;
  std::vector<cv::KeyPoint> corners_, kept_;
  std::vector<int> kept_level_;
  std::vector<cl_int4> keys_host_;
  std::vector<float> angles_host_;
  std::vector<Descriptor> descriptors_host_;
  double warm_up_seconds_ = 0;
};

}  // namespace slamperf::sparse_orb
