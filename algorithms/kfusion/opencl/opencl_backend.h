// The OpenCL back-end: the kernels of kfusion_kernels.cl on buffers, built and warmed up once
// at construction so compilation and first-launch costs stay out of the frame timing.
#pragma once

#include "backend.h"
#include "block_reach.h"
#include "algorithms/common/opencl/cl_runtime.h"

#include <functional>
#include <memory>
#include <vector>

namespace slamperf::kfusion {

namespace cl = ::slamperf::opencl;

struct OpenclStartup {
  double build_seconds = 0;         // clBuildProgram
  double first_launch_seconds = 0;  // warm-up of every kernel (PoCL compiles per local size)
};

// Which integration kernel: `integrate_rows` (a work-item per line of voxels along x, for CPU
// devices) or `integrate` (a work-item per z column, for GPUs); kAuto picks by device type.
enum class IntegrateVariant { kAuto, kRows, kColumns };

// Which code the kernels take where they have two: kNative uses the compiler's built-ins where
// it has them (Clang's, as in PoCL: vector reductions for any16/all16, prefetching in
// integrate_rows); kPortable plain OpenCL C only, the code compilers without them (Mali's,
// NVIDIA's) build. Both give the same results; kPortable lets a test check that here.
enum class KernelCode { kNative, kPortable };

// Which shapes the kernels and their launches take where CPU devices and GPUs differ (track_reduce's
// chunks, runs and work-item counts, the tsdf plane, the integration kernel, where the block reach
// is computed): kDevice those the device's type calls for; kGpu the GPUs' on any device, so a test
// on PoCL runs the code GPUs run. Both give the same maps and volumes, and ICP sums equal to rounding.
enum class KernelShapes { kDevice, kGpu };

class OpenclBackend final : public Backend {
 public:
  // `gpu_memory` receives +bytes for every device allocation and -bytes when released.
  OpenclBackend(const BackendSetup& setup, const cl::DeviceChoice& choice,
                std::function<void(int64_t)> gpu_memory, IntegrateVariant integrate = IntegrateVariant::kAuto,
                KernelCode code = KernelCode::kNative, KernelShapes shapes = KernelShapes::kDevice);
  ~OpenclBackend() override;
  std::string describe() const override { return "OpenCL " + device_.description; }
  bool integrates_rows() const { return integrate_rows_; }
  // A CPU device (PoCL): IEEE float operations throughout, so the kernels that keep
  // kfusion-cpp's order of operations give its results bit for bit (the raycast does).
  bool cpu_device() const { return cpu_device_; }
  const OpenclStartup& startup() const { return startup_; }
  // Where the raycast's block reach (core/block_reach.h) is computed: on the host from the
  // occupancy read back (the default on CPU devices, whose memory the host shares), or by the
  // block_reach kernel (the default on GPUs). The same bytes either way; a test hook.
  // CPU devices' work sharing (RUN_SPLIT in kfusion_kernels.cl) in `runs` runs instead of one
  // per compute unit (1 to kMaxSplitRuns): for tests, whose results must not change with it.
  void set_split_runs(int runs);
  static constexpr size_t kMaxSplitRuns = 64;
  void set_reach_on_host(bool on) {
    reach_on_host_ = on;
    reach_current_ = false;  // so the next raycast computes it the new way
  }
  // Whether track_loop() runs the ICP loop on the device (icp_update between the iterations, no
  // round trip to the host per iteration): on by default where the device has double precision
  // (cl_khr_fp64), which the solve needs; off, or without fp64, the pipeline runs the loop.
  void set_icp_on_device(bool on) { icp_on_device_ = on && k_icp_solve_ != nullptr; }
  bool icp_on_device() const { return icp_on_device_; }

  void preprocess(const uint16_t* raw, size_t stride, float metres_per_unit) override;
  void build_pyramid() override;
  void track(int level, const Mat4f& pose, const Mat4f& view, Reduction& out) override;
  bool track_loop(const IcpLoop& loop, const Mat4f& view, double (&pose)[16], Reduction& level0,
                  bool& have_level0) override;
  void integrate(const Mat4f& pose) override;
  void raycast(const Mat4f& pose) override;
  void render(uint8_t* rgb) override;
  void finish() override;

  void read_volume(Voxel* out) override;
  void write_volume(const Voxel* in) override;
  void read_map(MapKind kind, int level, float* out) override;
  void write_reference(const float* vertex, const float* normal) override;

 private:
  cl_mem buffer(size_t bytes);
  void run2d(cl_kernel k, size_t w, size_t h);
  // A w x h grid of work-items whose global ids start at (x0, y0) (padded to the group size).
  void run2d_at(cl_kernel k, size_t x0, size_t y0, size_t w, size_t h);
  void run1d(cl_kernel k, size_t n, size_t local);
  // CPU devices' work-sharing launch (RUN_SPLIT): split_items() one-item groups, which share the
  // kernel's units out among themselves.
  size_t split_items() const;
  void run_split(cl_kernel k);
  // track_reduce of `level` queued, reading the pose from icp_pose_ (and, with `solve` where
  // solve_in_track_, updating it, for up to `iterations` iterations: CPU devices run a level's
  // iterations in one launch); returns its items (partial sums).
  size_t enqueue_track(int level, const Mat4f& view, bool solve, int iterations);
  void init_volume();
  void fill_plane();  // the tsdf plane from the voxels (where there is one)
  void warm_up();

  BackendSetup setup_;
  ImageSize size_[kPyramidLevels];
  cl::SelectedDevice device_;
  std::unique_ptr<cl::Runtime> rt_;
  std::function<void(int64_t)> gpu_memory_;
  std::vector<std::pair<cl_mem, size_t>> buffers_;
  cl_mem raw_ = nullptr, metres_ = nullptr, gaussian_ = nullptr, volume_ = nullptr;
  cl_mem occupied_ = nullptr;  // block occupancy (core/tsdf_blocks.h)
  cl_mem reach_[3] = {};       // the blocks' reach (core/block_reach.h), and scratch
  bool reach_on_host_ = false;
  bool reach_current_ = false;  // reach_[0] is that of the volume's blocks as they are
  std::vector<uint8_t> occupied_host_;
  BlockReach block_reach_;
  // integrate_rows: per voxel slice z, the lines y0..y1 that can cross the frustum's pyramid
  // (FrustumPyramid::slice_lines; y0 > y1 for none), written before each integration.
  cl_mem slice_lines_ = nullptr;
  std::vector<cl_int2> slice_lines_host_;
  cl_mem depth_[kPyramidLevels] = {}, vertex_[kPyramidLevels] = {}, normal_[kPyramidLevels] = {};
  cl_mem ref_vertex_ = nullptr, ref_normal_ = nullptr, partial_ = nullptr, rgb_ = nullptr;
  cl_kernel k_init_volume_ = nullptr, k_depth_to_metres_ = nullptr, k_bilateral_ = nullptr,
            k_half_sample_ = nullptr, k_depth_to_vertex_ = nullptr, k_vertex_to_normal_ = nullptr,
            k_track_reduce_ = nullptr, k_integrate_ = nullptr, k_raycast_ = nullptr, k_block_reach_ = nullptr,
            k_render_ = nullptr, k_fill_plane_ = nullptr;
  // CPU devices: the pyramid and its maps in one launch (pyramid_bands), with its work-items'
  // scratch for the rows beside their bands.
  cl_kernel k_pyramid_bands_ = nullptr;
  cl_mem pyramid_scratch_ = nullptr;
  // CPU devices: the bilateral filter weighing each pixel pair once (bilateral_bands), with its
  // work-items' rings of range weights.
  cl_kernel k_bilateral_bands_ = nullptr;
  cl_mem bilateral_scratch_ = nullptr;
  size_t local2d_[2] = {16, 8};
  size_t reduce_items_ = 1024, reduce_local_ = 64, reduce_steps_per_item_ = 4;  // track_reduce's work-items
  std::vector<float> partial_host_;
  // The ICP loop's state on the device: the pose track_reduce reads (floats), a stop flag per
  // level (track_reduce and icp_solve skip a stopped level; 0 outside track_loop()), and
  // icp_update's double-precision pose, threshold and level-0 sums (IcpState in
  // kfusion_kernels.cl); with the host copies that the queue's non-blocking writes read.
  struct IcpDeviceState {
    double pose[16];
    double sums[Reduction::kSize];
    double threshold;
    cl_int have_level0;
    cl_int pad[3];
  };
  cl_mem icp_pose_ = nullptr, icp_stop_ = nullptr, icp_state_ = nullptr;
  cl_mem icp_done_ = nullptr;  // CPU devices: track_reduce's counts of units, iterations and work-items done
  cl_kernel k_icp_solve_ = nullptr;  // only where the device has fp64
  bool solve_in_track_ = false;      // CPU devices: track_reduce solves, a level's iterations per launch
  bool icp_on_device_ = false;
  Mat4f pose_host_{};
  IcpDeviceState state_host_{};
  float max_depth_ = 0;
  bool integrate_rows_ = false;  // integrate_rows kernel (CPU devices) instead of integrate
  bool cpu_device_ = false;
  bool cpu_shapes_ = false;  // the kernels take CPU devices' shapes (KernelShapes)
  // With CPU devices' shapes the tsdf plane (kernels' TSDF_PLANE: the raycast reads it,
  // integration keeps it), else a placeholder the kernels do not touch.
  cl_mem tsdf_plane_ = nullptr;
  size_t compute_units_ = 1;  // CL_DEVICE_MAX_COMPUTE_UNITS
  cl_mem split_words_ = nullptr;  // RUN_SPLIT's runs and count of work-items done (kfusion_kernels.cl)
  OpenclStartup startup_;
};

}  // namespace slamperf::kfusion
