#include "opencl_extractor.h"

#include "fast_grid.h"
#include "gaussian_blur.h"
#include "orb_kernels_source.h"
#include "rotated_brief.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace slamperf::sparse_orb {
namespace cl = ::slamperf::opencl;
namespace {

// resize_level's taps for one axis: per destination index (o0, o1, c0, c1), as OpenCV's
// INTER_LINEAR computes them for 8-bit images (float position, 11-bit weights, clamped edges).
std::vector<cl_int4> resize_taps(int src, int dst) {
  const double scale = 1.0 / (static_cast<double>(dst) / src);
  std::vector<cl_int4> taps;
  for (int i = 0; i < dst; ++i) {
    float f = static_cast<float>((i + 0.5) * scale - 0.5);
    int o = cvFloor(f);
    f -= static_cast<float>(o);
    if (o < 0) f = 0, o = 0;
    if (o >= src - 1) f = 0, o = src - 1;
    taps.push_back({{o, std::min(o + 1, src - 1), cvRound((1.f - f) * 2048), cvRound(f * 2048)}});
  }
  return taps;
}

}  // namespace

OpenclExtractor::OpenclExtractor(const ExtractorConfig& config, int width, int height,
                                 const cl::DeviceChoice& choice, std::function<void(int64_t)> gpu_memory)
    : config_(config), levels_(config, width, height), device_(cl::select_device(choice)),
      gpu_memory_(std::move(gpu_memory)) {
  rt_ = std::make_unique<cl::Runtime>(device_, kOrbKernelsSource);
  k_resize_ = rt_->create_kernel("resize_level");
  k_scores_ = rt_->create_kernel("fast_scores");
  k_peaks_ = rt_->create_kernel("fast_peaks");
  k_blur_rows_ = rt_->create_kernel("blur_rows");
  k_blur_columns_ = rt_->create_kernel("blur_columns");
  k_describe_ = rt_->create_kernel("orient_describe");
  // Work-group sizes within what every kernel and the device allow (Mali: 256 or less).
  size_t limit = 256;
  for (cl_kernel k : {k_resize_, k_scores_, k_peaks_, k_blur_rows_, k_blur_columns_, k_describe_}) {
    size_t wg = 0;
    cl::check(clGetKernelWorkGroupInfo(k, rt_->device(), CL_KERNEL_WORK_GROUP_SIZE, sizeof wg, &wg, nullptr),
              "clGetKernelWorkGroupInfo");
    limit = std::min(limit, wg);
  }
  while (local2d_[0] * local2d_[1] > limit && local2d_[1] > 1) local2d_[1] /= 2;
  while (local2d_[0] * local2d_[1] > limit) local2d_[0] /= 2;
  local1d_ = std::min(local1d_, limit);

  std::vector<cl_int2> info;
  std::vector<cl_int4> rows;
  for (int l = 0; l < levels_.count(); ++l) {
    const cv::Size s = levels_.size(l);
    offset_.push_back(total_);
    info.push_back({{static_cast<cl_int>(total_), s.width}});
    for (int y = 0; y < s.height; ++y) rows.push_back({{static_cast<cl_int>(total_), s.width, s.height, y}});
    total_ += static_cast<size_t>(s.area());
  }
  // Padding rows (no columns) up to the launches' padded height: they do nothing.
  total_rows_ = cl::padded(rows.size(), local2d_[1]);
  rows.resize(total_rows_, cl_int4{{0, 0, 0, 0}});
  pyramid_ = buffer(total_);
  smoothed_ = buffer(total_);
  scores_ = buffer(total_);
  peaks_ = buffer(total_);
  blur_tmp_ = buffer(total_ * sizeof(cl_ushort));
  const cl_uchar zero = 0;
  cl_command_queue q = rt_->queue();
  // The kernels write the scores and peaks inside each level's area only; outside they stay 0.
  cl::check(clEnqueueFillBuffer(q, scores_, &zero, 1, 0, total_, 0, nullptr, nullptr), "clEnqueueFillBuffer");
  cl::check(clEnqueueFillBuffer(q, peaks_, &zero, 1, 0, total_, 0, nullptr, nullptr), "clEnqueueFillBuffer");
  const auto upload = [&](const void* data, size_t bytes) {
    cl_mem m = buffer(bytes);
    cl::check(clEnqueueWriteBuffer(q, m, CL_TRUE, 0, bytes, data, 0, nullptr, nullptr), "clEnqueueWriteBuffer");
    return m;
  };
  for (int l = 1; l < levels_.count(); ++l) {
    const std::vector<cl_int4> xt = resize_taps(levels_.size(l - 1).width, levels_.size(l).width);
    const std::vector<cl_int4> yt = resize_taps(levels_.size(l - 1).height, levels_.size(l).height);
    x_taps_.push_back(upload(xt.data(), xt.size() * sizeof xt[0]));
    y_taps_.push_back(upload(yt.data(), yt.size() * sizeof yt[0]));
  }
  level_info_ = upload(info.data(), info.size() * sizeof info[0]);
  row_table_ = upload(rows.data(), rows.size() * sizeof rows[0]);
  const std::vector<cl_int> w(gaussian7_weights().begin(), gaussian7_weights().end());
  blur_weights_ = upload(w.data(), w.size() * sizeof w[0]);
  std::vector<cl_int> extent;
  for (int v = 0; v <= kPatchRadius; ++v)
    extent.push_back(static_cast<cl_int>(std::floor(std::sqrt(double(kPatchRadius * kPatchRadius - v * v)))));
  extent_ = upload(extent.data(), extent.size() * sizeof extent[0]);
  std::vector<cl_char2> pattern;
  for (const cv::Point& p : brief_pattern()) pattern.push_back({{static_cast<cl_char>(p.x), static_cast<cl_char>(p.y)}});
  pattern_ = upload(pattern.data(), pattern.size() * sizeof pattern[0]);
  scores_host_.resize(total_);
  peaks_host_.resize(total_);

  // Warm-up: PoCL compiles a work-group function per kernel and local size at first launch.
  const auto t0 = std::chrono::steady_clock::now();
  Features warm;
  cv::Mat blank(height, width, CV_8UC1);
  cv::randu(blank, 0, 256);
  extract(blank, warm);
  warm_up_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

OpenclExtractor::~OpenclExtractor() {
  if (rt_) clFinish(rt_->queue());
  for (cl_kernel k : {k_resize_, k_scores_, k_peaks_, k_blur_rows_, k_blur_columns_, k_describe_})
    if (k) clReleaseKernel(k);
  for (const auto& [m, bytes] : buffers_) {
    clReleaseMemObject(m);
    if (gpu_memory_) gpu_memory_(-static_cast<int64_t>(bytes));
  }
}

std::string OpenclExtractor::describe() const {
  return "ORB as OpenCL kernels on " + device_.description + ": " + std::to_string(config_.features) +
         " features, " + std::to_string(levels_.count()) + " levels x " +
         std::to_string(config_.scale_factor).substr(0, 4) + ", FAST " + std::to_string(config_.fast_threshold) + "/" +
         std::to_string(config_.fast_min_threshold);
}

cl_mem OpenclExtractor::buffer(size_t bytes) {
  cl_mem m = rt_->create_buffer(bytes);
  buffers_.emplace_back(m, bytes);
  if (gpu_memory_) gpu_memory_(static_cast<int64_t>(bytes));
  return m;
}

void OpenclExtractor::run2d(cl_kernel k, size_t w, size_t h) {
  const size_t global[2] = {cl::padded(w, local2d_[0]), cl::padded(h, local2d_[1])};
  cl::check(clEnqueueNDRangeKernel(rt_->queue(), k, 2, nullptr, global, local2d_, 0, nullptr, nullptr),
            "clEnqueueNDRangeKernel");
}

void OpenclExtractor::run1d(cl_kernel k, size_t n) {
  const size_t global = cl::padded(n, local1d_);
  cl::check(clEnqueueNDRangeKernel(rt_->queue(), k, 1, nullptr, &global, &local1d_, 0, nullptr, nullptr),
            "clEnqueueNDRangeKernel");
}

namespace {

// Sets the kernel's arguments in order.
template <class... Args>
void set_args(cl_kernel k, const Args&... args) {
  cl_uint i = 0;
  (cl::check(clSetKernelArg(k, i++, sizeof(Args), &args), "clSetKernelArg"), ...);
}

}  // namespace

void OpenclExtractor::enqueue_levels(const cv::Mat& grey) {
  cl_command_queue q = rt_->queue();
  const cv::Mat* src = &grey;
  if (!grey.isContinuous()) {
    grey.copyTo(grey_copy_);
    src = &grey_copy_;
  }
  cl::check(clEnqueueWriteBuffer(q, pyramid_, CL_FALSE, 0, static_cast<size_t>(src->total()), src->data, 0, nullptr,
                                 nullptr),
            "clEnqueueWriteBuffer");
  for (int l = 1; l < levels_.count(); ++l) {
    const size_t li = static_cast<size_t>(l);
    const cv::Size s = levels_.size(l);
    set_args(k_resize_, pyramid_, static_cast<cl_int>(offset_[li - 1]), static_cast<cl_int>(levels_.size(l - 1).width),
             pyramid_, static_cast<cl_int>(offset_[li]), static_cast<cl_int>(s.width), static_cast<cl_int>(s.height),
             x_taps_[li - 1], y_taps_[li - 1]);
    run2d(k_resize_, static_cast<size_t>(s.width + 15) / 16, static_cast<size_t>(s.height));
  }
  // Every level's rows at once (a work-item per 16 pixels of a row of the widest level).
  const size_t blocks = static_cast<size_t>(levels_.size(0).width + 15) / 16;
  const cl_int border = kEdgeThreshold;
  set_args(k_scores_, pyramid_, row_table_, border, static_cast<cl_int>(config_.fast_min_threshold), scores_);
  run2d(k_scores_, blocks, total_rows_);
  set_args(k_peaks_, scores_, row_table_, border, peaks_);
  run2d(k_peaks_, blocks, total_rows_);
}

void OpenclExtractor::enqueue_blur() {
  const size_t blocks = static_cast<size_t>(levels_.size(0).width + 15) / 16;
  set_args(k_blur_rows_, pyramid_, row_table_, blur_weights_, blur_tmp_);
  run2d(k_blur_rows_, blocks, total_rows_);
  set_args(k_blur_columns_, blur_tmp_, row_table_, blur_weights_, smoothed_);
  run2d(k_blur_columns_, blocks, total_rows_);
}

void OpenclExtractor::extract(const cv::Mat& grey, Features& out) {
  const cv::Size s0 = levels_.size(0);
  if (grey.type() != CV_8UC1 || grey.size() != s0)
    throw std::invalid_argument("ORB extractor: image is not " + std::to_string(s0.width) + "x" +
                                std::to_string(s0.height) + " grey");
  cl_command_queue q = rt_->queue();
  enqueue_levels(grey);
  cl_event peaks_read = nullptr;
  cl::check(clEnqueueReadBuffer(q, scores_, CL_FALSE, 0, total_, scores_host_.data(), 0, nullptr, nullptr),
            "clEnqueueReadBuffer");
  cl::check(clEnqueueReadBuffer(q, peaks_, CL_FALSE, 0, total_, peaks_host_.data(), 0, nullptr, &peaks_read),
            "clEnqueueReadBuffer");
  // The blur (only the descriptors need it) runs on the device while the host collects the
  // cells' corners from the scores and peaks read back.
  enqueue_blur();
  cl::check(clFlush(q), "clFlush");
  const cl_int waited = clWaitForEvents(1, &peaks_read);
  clReleaseEvent(peaks_read);
  cl::check(waited, "clWaitForEvents");
  kept_.clear();
  kept_level_.clear();
  keys_host_.clear();
  for (int l = 0; l < levels_.count(); ++l) {
    const size_t off = offset_[static_cast<size_t>(l)];
    const cv::Size s = levels_.size(l);
    const cv::Mat scores(s, CV_8UC1, scores_host_.data() + off), peaks(s, CV_8UC1, peaks_host_.data() + off);
    corners_.clear();
    collect_cell_corners(scores, peaks, kEdgeThreshold, config_.fast_threshold, config_.fast_min_threshold, corners_);
    const size_t before = kept_.size();
    levels_.distribute(l, corners_, kept_);
    for (size_t i = before; i < kept_.size(); ++i) {
      kept_level_.push_back(l);
      keys_host_.push_back({{static_cast<cl_int>(std::lround(kept_[i].pt.x)),
                             static_cast<cl_int>(std::lround(kept_[i].pt.y)), l, 0}});
    }
  }
  const size_t count = keys_host_.size();
  out.keys.clear();
  out.descriptors.clear();
  if (count == 0) return;
  if (count > key_capacity_) {  // grows to the feature count once, then stays
    key_capacity_ = std::max(count, static_cast<size_t>(config_.features));
    keys_ = buffer(key_capacity_ * sizeof(cl_int4));
    angles_ = buffer(key_capacity_ * sizeof(float));
    descriptors_ = buffer(key_capacity_ * sizeof(Descriptor));
  }
  cl::check(clEnqueueWriteBuffer(q, keys_, CL_FALSE, 0, count * sizeof(cl_int4), keys_host_.data(), 0, nullptr,
                                 nullptr),
            "clEnqueueWriteBuffer");
  set_args(k_describe_, pyramid_, smoothed_, level_info_, keys_, static_cast<cl_int>(count), extent_, pattern_, angles_,
           descriptors_);
  run1d(k_describe_, count);
  angles_host_.resize(count);
  descriptors_host_.resize(count);
  cl::check(clEnqueueReadBuffer(q, angles_, CL_FALSE, 0, count * sizeof(float), angles_host_.data(), 0, nullptr,
                                nullptr),
            "clEnqueueReadBuffer");
  cl::check(clEnqueueReadBuffer(q, descriptors_, CL_TRUE, 0, count * sizeof(Descriptor), descriptors_host_.data(), 0,
                                nullptr, nullptr),
            "clEnqueueReadBuffer");
  for (size_t i = 0; i < count; ++i) {
    out.keys.push_back(levels_.to_image(kept_[i], kept_level_[i], angles_host_[i]));
    out.descriptors.push_back(descriptors_host_[i]);
  }
}

cv::Mat OpenclExtractor::level_image(int level) {
  cv::Mat m(levels_.size(level), CV_8UC1);
  cl::check(clEnqueueReadBuffer(rt_->queue(), pyramid_, CL_TRUE, offset_[static_cast<size_t>(level)], m.total(),
                                m.data, 0, nullptr, nullptr),
            "clEnqueueReadBuffer");
  return m;
}

}  // namespace slamperf::sparse_orb
