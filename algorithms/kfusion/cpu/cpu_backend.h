// The OpenMP C++ back-end: every kernel loops over rows (images) or slices (volume) in
// parallel, with contiguous, vectorisable inner loops.
#pragma once

#include "backend.h"
#include "block_reach.h"
#include "depth_filter.h"
#include "raycast_packets.h"
#include "tsdf_integration.h"
#include "vec3.h"

#include <vector>

namespace slamperf::kfusion {

class CpuBackend final : public Backend {
 public:
  explicit CpuBackend(const BackendSetup& setup);
  std::string describe() const override;

  void preprocess(const uint16_t* raw, size_t stride, float metres_per_unit) override;
  void build_pyramid() override;
  void track(int level, const Mat4f& pose, const Mat4f& view, Reduction& out) override;
  void integrate(const Mat4f& pose) override;
  void raycast(const Mat4f& pose) override;
  void render(uint8_t* rgb) override;
  uint64_t last_integrated_voxels() const override { return integrated_voxels_; }
  // Voxels the last integrate() read and wrote back (the frustum-clipped line ranges; those not
  // updated are written back unchanged).
  uint64_t last_visited_voxels() const { return visited_voxels_; }
  // The integration kernel (default: the fastest this CPU runs; the benchmark compares them).
  // False, and nothing changed, where this build or CPU cannot run `isa`.
  bool set_integration_isa(IntegrationIsa isa);
  IntegrationIsa integration_isa() const { return integration_isa_; }
  // The raycast's march 16 rays at a time in AVX-512 lanes (default where the CPU has them) or
  // one ray at a time; both give the same maps. False, and nothing changed, where `on` cannot be.
  bool set_raycast_packets(bool on);

  void read_volume(Voxel* out) override;
  void write_volume(const Voxel* in) override;
  void read_map(MapKind kind, int level, float* out) override;
  void write_reference(const float* vertex, const float* normal) override;

 private:
  // depth_copy_ for a team of omp_get_max_threads(): one copy a thread, none for one thread.
  void size_depth_copies();

  BackendSetup setup_;
  ImageSize size_[kPyramidLevels];
  DepthFilter depth_filter_;  // depth to metres and the bilateral filter
  std::vector<float> depth_[kPyramidLevels];  // level 0 = filtered depth
  // Per thread of the integration's team (where it has more than one): its copy of depth_[0].
  std::vector<std::vector<float>> depth_copy_;
  std::vector<Float3> vertex_[kPyramidLevels];
  std::vector<Float3> normal_[kPyramidLevels];
  std::vector<Float3> ref_vertex_, ref_normal_;
  std::vector<Voxel> volume_;
  std::vector<int16_t> tsdf_plane_;      // tsdf_plane.h; empty where the 16-ray raycast cannot run
  std::vector<uint8_t> block_occupied_;  // tsdf_blocks.h
  BlockReach block_reach_;               // of block_occupied_, per raycast (16-ray march)
  std::vector<double> track_partial_;    // ICP sums per chunk of rows
  float max_depth_ = 0;
  uint64_t integrated_voxels_ = 0;
  uint64_t visited_voxels_ = 0;
  IntegrationIsa integration_isa_ = IntegrationIsa::portable;
  RowKernel row_kernel_ = nullptr;
  PacketRow packet_row_ = nullptr;
};

}  // namespace slamperf::kfusion
