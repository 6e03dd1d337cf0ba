// Plain data shared by both KinectFusion back-ends. Every struct here has the same layout as
// its OpenCL C counterpart in opencl/kfusion_kernels.cl, so buffers are copied byte for byte.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace slamperf::kfusion {

// Row-major 4x4 float matrix; 16-byte aligned like OpenCL's struct of four float4 rows.
struct alignas(16) Mat4f {
  float m[16];
};

// One TSDF voxel: truncated signed distance scaled by kTsdfScale, and the integration weight.
struct Voxel {
  int16_t tsdf;
  int16_t weight;
};

// Per-pixel ICP result; `result` is 1 for an inlier or a negative rejection code.
struct TrackData {
  int32_t result;
  float error;
  float J[6];
};
static_assert(sizeof(TrackData) == 32);

// Rejection codes of the ICP data association (SLAMBench's trackKernel codes).
enum TrackResult : int32_t {
  kTrackInlier = 1,
  kTrackNoInputNormal = -1,
  kTrackOutsideImage = -2,
  kTrackNoReferenceNormal = -3,
  kTrackTooFar = -4,
  kTrackNormalMismatch = -5,
};

// Layout of the 32 reduction sums of one ICP iteration.
struct Reduction {
  static constexpr int kSize = 32;
  static constexpr int kErrorSquared = 0;  // sum e^2
  static constexpr int kJte = 1;           // 6 values: J^T e
  static constexpr int kJtJ = 7;           // 21 values: upper triangle of J^T J, row by row
  static constexpr int kInliers = 28;
  static constexpr int kTooFar = 29;
  static constexpr int kNormalMismatch = 30;
  static constexpr int kOtherRejects = 31;
  double sums[kSize];  // summed in double on the host
};

// Fixed constants of the method (SLAMBench's constant_parameters.h values).
inline constexpr float kTsdfScale = 32766.0f;
inline constexpr float kBilateralDelta = 0.1f;  // e_delta, metres
inline constexpr int kBilateralRadius = 2;
// The range weight of a pixel pair is the same from either side, so both back-ends compute each
// once: for the window's taps after its centre (its forward offsets), mirrored for those before
// it; and a row's taps read the weights of that row and of the kBilateralRadius rows above it.
inline constexpr int kBilateralForwardTaps = ((2 * kBilateralRadius + 1) * (2 * kBilateralRadius + 1) - 1) / 2;
inline constexpr int kBilateralWeightRows = kBilateralRadius + 1;
// The bilateral filter's spatial weights over the offsets -kBilateralRadius..kBilateralRadius
// (SLAMBench's gaussian_delta = 4 pixels); both back-ends filter with these same floats.
inline std::array<float, 2 * kBilateralRadius + 1> bilateral_spatial_weights() {
  std::array<float, 2 * kBilateralRadius + 1> g{};
  for (int i = 0; i <= 2 * kBilateralRadius; ++i) {
    const float x = static_cast<float>(i - kBilateralRadius);
    g[static_cast<size_t>(i)] = std::exp(-(x * x) / (2 * 4.0f * 4.0f));
  }
  return g;
}
inline constexpr float kDistThreshold = 0.1f;     // ICP association, metres
inline constexpr float kNormalThreshold = 0.8f;   // ICP association, cosine
inline constexpr float kTrackThreshold = 0.15f;   // minimum inlier fraction
inline constexpr float kMaxResidual = 2e-2f;      // RMS point-to-plane error, metres
inline constexpr int16_t kMaxWeight = 100;
inline constexpr float kNearPlane = 0.4f;
inline constexpr float kFarPlane = 4.0f;
inline constexpr float kInvalidNormal = -2.0f;    // x of a normal that does not exist
// The largest volume-resolution per axis kfusion_config.cpp accepts (SLAMBench's 64...512);
// kfusion-cpp's integration sizes its per-slice line tables and per-line block masks by it.
inline constexpr int kMaxVolumeResolution = 512;

// Pinhole intrinsics at one image size.
struct Intrinsics {
  float fx, fy, cx, cy;
  Intrinsics half() const { return {fx / 2, fy / 2, (cx + 0.5f) / 2 - 0.5f, (cy + 0.5f) / 2 - 0.5f}; }
};

struct ImageSize {
  int width = 0;
  int height = 0;
  size_t pixels() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  ImageSize half() const { return {width / 2, height / 2}; }
  // The image with a border of `b` pixels on every side.
  ImageSize padded(int b) const { return {width + 2 * b, height + 2 * b}; }
};

// The TSDF volume's shape: resolution in voxels, extent in metres.
struct VolumeShape {
  int res[3];
  float dim[3];
  size_t voxels() const {
    return static_cast<size_t>(res[0]) * static_cast<size_t>(res[1]) * static_cast<size_t>(res[2]);
  }
  float voxel_size(int axis) const { return dim[axis] / static_cast<float>(res[axis]); }
};

}  // namespace slamperf::kfusion
