// What a KinectFusion back-end (OpenMP C++ or OpenCL) computes. The per-frame logic — which
// stage runs when, the ICP solve, the pose check — lives once in pipeline.cpp; a back-end
// only runs the image and volume kernels on its own memory.
#pragma once

#include "kfusion_types.h"

#include <cstdint>
#include <string>

namespace slamperf::kfusion {

inline constexpr int kPyramidLevels = 3;

// Everything a back-end needs to allocate its buffers.
struct BackendSetup {
  ImageSize input;               // raw depth image size
  int ratio = 1;                 // compute-size-ratio
  ImageSize compute;             // input / ratio (pyramid level 0)
  Intrinsics k[kPyramidLevels];  // per pyramid level
  VolumeShape volume;
  float mu = 0.1f;
};

// Inspectable images (tests compare them across back-ends). Vertex and normal maps have three
// floats per pixel; depth maps one.
enum class MapKind { kFilteredDepth, kDepth, kVertex, kNormal, kRaycastVertex, kRaycastNormal };

// What the ICP loop iterates: per pyramid level (index 0 = finest) at most `iterations[l]` steps,
// a level ending early when a step's |xi| < threshold or its solve fails.
struct IcpLoop {
  int iterations[kPyramidLevels];
  double threshold;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string describe() const = 0;

  // Depth to metres (every ratio-th pixel of `raw`, `stride` pixels per row) and bilateral
  // filter; also records the largest depth for integration's frustum bounds.
  virtual void preprocess(const uint16_t* raw, size_t stride, float metres_per_unit) = 0;
  // Half-sample pyramid plus vertex and normal maps of every level.
  virtual void build_pyramid() = 0;
  // One ICP iteration at `level`: associates the level's vertices, moved by `pose`
  // (camera to volume), with the raycast reference seen through `view` (K * reference pose^-1),
  // and returns the 32 reduction sums.
  virtual void track(int level, const Mat4f& pose, const Mat4f& view, Reduction& out) = 0;
  // Pipeline::track's whole ICP loop (track(), solve, pose update and early exit per iteration,
  // coarse to fine) run without the host between iterations, where the back-end can: `pose`
  // (camera to volume, row-major) in and out, and the last level-0 iteration's sums in `level0`
  // (`have_level0` false when none ran). False: it cannot, and the pipeline runs the loop.
  virtual bool track_loop(const IcpLoop& loop, const Mat4f& view, double (&pose)[16], Reduction& level0,
                          bool& have_level0) {
    (void)loop, (void)view, (void)pose, (void)level0, (void)have_level0;
    return false;
  }
  // Fuses the filtered depth (level 0) into the TSDF from `pose` (camera to volume).
  virtual void integrate(const Mat4f& pose) = 0;
  // Raycasts the TSDF from `pose` into the reference vertex/normal maps (volume frame).
  virtual void raycast(const Mat4f& pose) = 0;
  // Phong-shades the current raycast into RGB8 pixels (compute size).
  virtual void render(uint8_t* rgb) = 0;
  // Waits until queued work is done (phase boundaries are timed on the host).
  virtual void finish() {}

  // Voxels updated by the last integrate() (bandwidth figures); 0 when not counted.
  virtual uint64_t last_integrated_voxels() const { return 0; }

  virtual void read_volume(Voxel* out) = 0;
  virtual void write_volume(const Voxel* in) = 0;
  virtual void read_map(MapKind kind, int level, float* out) = 0;
  // Replaces the raycast reference (tests feed both back-ends the same reference).
  virtual void write_reference(const float* vertex, const float* normal) = 0;
};

}  // namespace slamperf::kfusion
