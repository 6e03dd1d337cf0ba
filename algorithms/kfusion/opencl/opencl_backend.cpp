#include "opencl_backend.h"

#include "kfusion_kernels_source.h"  // generated: kKfusionKernelsSource
#include "frustum_pyramid.h"
#include "raw_depth_max.h"
#include "tsdf_blocks.h"
#include "vec3.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slamperf::kfusion {

namespace {

template <class T>
void set_arg(cl_kernel k, cl_uint i, const T& v) {
  cl::check(clSetKernelArg(k, i, sizeof(T), &v), "clSetKernelArg");
}
template <class... T>
void set_args(cl_kernel k, const T&... v) {
  cl_uint i = 0;
  (set_arg(k, i++, v), ...);
}
cl_uint2 u2(ImageSize s) { return {{static_cast<cl_uint>(s.width), static_cast<cl_uint>(s.height)}}; }
cl_float4 f4(const Intrinsics& k) { return {{k.fx, k.fy, k.cx, k.cy}}; }
// Blocks per axis, and in .w where the superblocks' bytes start; superblocks per axis.
cl_uint4 block_counts(const VolumeShape& v) {
  const BlockGrid g(v);
  return {{static_cast<cl_uint>(g.n[0]), static_cast<cl_uint>(g.n[1]), static_cast<cl_uint>(g.n[2]),
           static_cast<cl_uint>(g.blocks())}};
}
cl_uint4 super_counts(const VolumeShape& v) {
  const BlockGrid g(v);
  return {{static_cast<cl_uint>(g.super_n[0]), static_cast<cl_uint>(g.super_n[1]), static_cast<cl_uint>(g.super_n[2]), 0}};
}

// The ICP loop's stop flags cleared (one per level; the source of non-blocking writes, so static).
constexpr cl_int kNoStop[kPyramidLevels + 1] = {};

// Rows per unit of the raycast's work sharing on CPU devices (RAYCAST_BAND in kfusion_kernels.cl).
constexpr int kRaycastBandRows = 2;
// 16-ray packets a raycast work-item marches together on CPU devices (RAYCAST_PACKETS; GPUs 1).
constexpr int kCpuRaycastPackets = 4;
// Work-items per compute unit where kernels share their work out (RUN_SPLIT): PoCL gave two
// one-item groups to one thread (both on one core).
constexpr size_t kSplitItemsPerUnit = 4;
// RUN_SPLIT's units, counted in 16 bits: raycast bands, integration slices, ICP items.
constexpr int kMaxSplitUnits = 65535;

}  // namespace

OpenclBackend::OpenclBackend(const BackendSetup& setup, const cl::DeviceChoice& choice,
                             std::function<void(int64_t)> gpu_memory, IntegrateVariant integrate,
                             KernelCode code, KernelShapes shapes)
    : setup_(setup), device_(cl::select_device(choice)), gpu_memory_(std::move(gpu_memory)) {
  // The kernels' build options: the block reach's cap, shared with the host's computation;
  // and where CPU devices (PoCL) and GPUs differ in a kernel's shape, track_reduce's
  // TRACK_CHUNK and TRACK_CONTIGUOUS, the tsdf plane and the raycast's packets per work-item
  // (kfusion_kernels.cl; integration's kernel is picked below).
  cl_device_type type = 0;
  cl::check(clGetDeviceInfo(device_.device, CL_DEVICE_TYPE, sizeof(type), &type, nullptr), "CL_DEVICE_TYPE");
  cpu_device_ = (type & CL_DEVICE_TYPE_CPU) != 0;
  cpu_shapes_ = cpu_device_ && shapes == KernelShapes::kDevice;
  cl_uint units = 1;
  cl::check(clGetDeviceInfo(device_.device, CL_DEVICE_MAX_COMPUTE_UNITS, sizeof(units), &units, nullptr),
            "CL_DEVICE_MAX_COMPUTE_UNITS");
  compute_units_ = std::max<size_t>(units, 1);
  std::string options = "-DMAX_BLOCK_REACH=" + std::to_string(kMaxBlockReach);
  if (cpu_shapes_)
    options += " -DTRACK_CHUNK=16 -DTRACK_CONTIGUOUS -DTSDF_PLANE -DRUN_SPLIT -DRAYCAST_BAND=" +
               std::to_string(kRaycastBandRows) + " -DRAYCAST_PACKETS=" + std::to_string(kCpuRaycastPackets);
  if (code == KernelCode::kPortable) options += " -DKFUSION_PORTABLE_KERNELS";
  // The ICP loop's solve needs doubles (OpenCL 1.2: a zero fp config means no fp64).
  cl_device_fp_config fp64 = 0;
  cl::check(clGetDeviceInfo(device_.device, CL_DEVICE_DOUBLE_FP_CONFIG, sizeof(fp64), &fp64, nullptr),
            "CL_DEVICE_DOUBLE_FP_CONFIG");
  if (fp64 != 0) options += " -DICP_ON_DEVICE";
  solve_in_track_ = fp64 != 0 && cpu_shapes_;
  if (solve_in_track_) options += " -DICP_SOLVE_IN_TRACK";
  rt_ = std::make_unique<cl::Runtime>(device_, kKfusionKernelsSource, options);
  startup_.build_seconds = rt_->build_seconds();
  size_[0] = setup.compute;
  for (int l = 1; l < kPyramidLevels; ++l) size_[l] = size_[l - 1].half();
  const size_t n0 = size_[0].pixels();
  raw_ = buffer(setup.input.pixels() * sizeof(uint16_t));
  // Metres with a replicated border for the bilateral filter (depth_to_metres), and 16 floats
  // of slack for the filter's 16-pixel reads.
  metres_ = buffer((size_[0].padded(kBilateralRadius).pixels() + 16) * sizeof(float));
  gaussian_ = buffer((2 * kBilateralRadius + 1) * sizeof(float));
  for (int l = 0; l < kPyramidLevels; ++l) {
    depth_[l] = buffer(size_[l].pixels() * sizeof(float));
    vertex_[l] = buffer(size_[l].pixels() * 3 * sizeof(float));
    normal_[l] = buffer(size_[l].pixels() * 3 * sizeof(float));
  }
  ref_vertex_ = buffer(n0 * 3 * sizeof(float));
  ref_normal_ = buffer(n0 * 3 * sizeof(float));
  volume_ = buffer(setup.volume.voxels() * sizeof(Voxel));
  // Entries for the voxels and one more, so a pair read at the last voxel stays inside.
  tsdf_plane_ = buffer(cpu_shapes_ ? (setup.volume.voxels() + 1) * sizeof(int16_t) : sizeof(int16_t) * 2);
  occupied_ = buffer(BlockGrid(setup.volume).bytes());
  // The blocks' reach for the raycast (kernel block_reach), and its first two axes' results;
  // 3 bytes more, so a 32-bit gather at the last block stays inside.
  for (cl_mem& m : reach_) m = buffer(BlockGrid(setup.volume).blocks() + 3);
  partial_ = buffer(reduce_items_ * Reduction::kSize * sizeof(float));
  rgb_ = buffer(n0 * 3);
  partial_host_.resize(reduce_items_ * Reduction::kSize);
  icp_pose_ = buffer(sizeof(cl_float4) * 4);
  icp_stop_ = buffer(sizeof(kNoStop));
  icp_state_ = buffer(sizeof(IcpDeviceState));
  icp_done_ = buffer(3 * sizeof(cl_int));
  split_words_ = buffer((kMaxSplitRuns + 2) * sizeof(cl_int));
  static_assert(sizeof(IcpDeviceState) == 8 * (16 + Reduction::kSize + 1) + 16, "IcpState's layout");

  k_init_volume_ = rt_->create_kernel("init_volume");
  k_fill_plane_ = rt_->create_kernel("fill_plane");
  k_depth_to_metres_ = rt_->create_kernel("depth_to_metres");
  k_bilateral_ = rt_->create_kernel("bilateral_filter");
  k_half_sample_ = rt_->create_kernel("half_sample");
  k_depth_to_vertex_ = rt_->create_kernel("depth_to_vertex");
  k_vertex_to_normal_ = rt_->create_kernel("vertex_to_normal");
  if (cpu_shapes_) {
    static_assert(kPyramidLevels == 3, "pyramid_bands builds three levels");
    k_pyramid_bands_ = rt_->create_kernel("pyramid_bands");
    // Per work-item (pyramid_bands' `mine`): 4 depth rows of level 1, 2 of level 2, and 2
    // packed float3 vertex rows of each level.
    const size_t floats = 4 * static_cast<size_t>(size_[1].width) + 2 * static_cast<size_t>(size_[2].width) +
                          6 * static_cast<size_t>(size_[0].width + size_[1].width + size_[2].width);
    pyramid_scratch_ = buffer(split_items() * floats * sizeof(float));
    k_bilateral_bands_ = rt_->create_kernel("bilateral_bands");
    // Per work-item (bilateral_bands' `ring`): kBilateralWeightRows rows of an array of range
    // weights per forward offset (a tap after the window's centre), each padded width + 16
    // floats, and 16 floats of slack.
    const size_t ring = size_t{kBilateralWeightRows} * kBilateralForwardTaps *
                            (static_cast<size_t>(size_[0].padded(kBilateralRadius).width) + 16) + 16;
    bilateral_scratch_ = buffer(split_items() * ring * sizeof(float));
  }
  k_track_reduce_ = rt_->create_kernel("track_reduce");
  if (fp64 != 0) k_icp_solve_ = rt_->create_kernel("icp_solve");
  icp_on_device_ = k_icp_solve_ != nullptr;
  // CPU devices (PoCL) walk lines of voxels along x; GPUs keep one work-item per z column.
  integrate_rows_ = integrate == IntegrateVariant::kAuto ? cpu_shapes_ : integrate == IntegrateVariant::kRows;
  k_integrate_ = rt_->create_kernel(integrate_rows_ ? "integrate_rows" : "integrate");
  if (integrate_rows_) {
    slice_lines_host_.resize(static_cast<size_t>(setup.volume.res[2]));
    slice_lines_ = buffer(slice_lines_host_.size() * sizeof(cl_int2));
    // Set once: integrate()'s set_args sets arguments 0-11 only, and a kernel keeps an
    // argument until it is set again.
    cl::check(clSetKernelArg(k_integrate_, 12, sizeof(cl_mem), &slice_lines_), "clSetKernelArg(slice lines)");
  }
  // The tsdf plane, the kernel's last argument (also set once).
  cl::check(clSetKernelArg(k_integrate_, integrate_rows_ ? 13 : 12, sizeof(cl_mem), &tsdf_plane_),
            "clSetKernelArg(tsdf plane)");
  if (integrate_rows_)
    cl::check(clSetKernelArg(k_integrate_, 14, sizeof(cl_mem), &split_words_), "clSetKernelArg(work sharing)");
  k_raycast_ = rt_->create_kernel("raycast");
  k_block_reach_ = rt_->create_kernel("block_reach");
  reach_on_host_ = cpu_shapes_;
  occupied_host_.resize(BlockGrid(setup.volume).blocks());
  k_render_ = rt_->create_kernel("render_shaded");

  // Work-group sizes within what the device (and each kernel) allows, e.g. 256 on Mali.
  size_t max_wg = 0;
  cl::check(clGetDeviceInfo(rt_->device(), CL_DEVICE_MAX_WORK_GROUP_SIZE, sizeof(max_wg), &max_wg, nullptr),
            "CL_DEVICE_MAX_WORK_GROUP_SIZE");
  for (cl_kernel k : {k_bilateral_, k_integrate_, k_raycast_, k_track_reduce_}) {
    size_t wg = 0;
    cl::check(clGetKernelWorkGroupInfo(k, rt_->device(), CL_KERNEL_WORK_GROUP_SIZE, sizeof(wg), &wg, nullptr),
              "CL_KERNEL_WORK_GROUP_SIZE");
    max_wg = std::min(max_wg, wg);
  }
  while (local2d_[0] * local2d_[1] > max_wg && local2d_[1] > 1) local2d_[1] /= 2;
  while (local2d_[0] * local2d_[1] > max_wg && local2d_[0] > 1) local2d_[0] /= 2;
  reduce_local_ = std::min(reduce_local_, max_wg);
  if (cpu_shapes_) {
    // A CPU device has a few threads, not thousands of lanes: a few dozen work-items, each
    // summing long runs (with a thousand, each item's 32 horizontal sums and the host's
    // additions of its partial sums were a large part of a level-0 iteration). Sixteen at least
    // (two groups' worth), so the work sharing (RUN_SPLIT) has units to give every thread on
    // the coarse levels.
    reduce_steps_per_item_ = 128;
    reduce_local_ = std::min<size_t>(8, max_wg);
  }

  const auto g = bilateral_spatial_weights();
  cl::check(clEnqueueWriteBuffer(rt_->queue(), icp_stop_, CL_TRUE, 0, sizeof(kNoStop), kNoStop, 0, nullptr, nullptr),
            "clear ICP stop flags");
  static_assert(sizeof(kNoStop) >= 3 * sizeof(cl_int));
  cl::check(clEnqueueWriteBuffer(rt_->queue(), icp_done_, CL_TRUE, 0, 3 * sizeof(cl_int), kNoStop, 0, nullptr, nullptr),
            "clear ICP counts");
  if (cpu_shapes_ && ((size_[0].height + kRaycastBandRows - 1) / kRaycastBandRows > kMaxSplitUnits ||
                      setup.volume.res[2] > kMaxSplitUnits || reduce_items_ > static_cast<size_t>(kMaxSplitUnits)))
    throw std::invalid_argument("kfusion-opencl: image or volume too large for the CPU device's work sharing");
  set_split_runs(static_cast<int>(std::min<size_t>(compute_units_, kMaxSplitRuns)));
  cl::check(clEnqueueWriteBuffer(rt_->queue(), gaussian_, CL_TRUE, 0, sizeof(float) * g.size(), g.data(), 0, nullptr,
                                 nullptr),
            "write gaussian");
  warm_up();
  init_volume();
  finish();
}

OpenclBackend::~OpenclBackend() {
  clFinish(rt_->queue());  // nothing queued may still read the host's copies (track_loop's writes)
  for (cl_kernel k : {k_init_volume_, k_depth_to_metres_, k_bilateral_, k_half_sample_, k_depth_to_vertex_,
                      k_vertex_to_normal_, k_track_reduce_, k_integrate_, k_raycast_, k_block_reach_, k_render_,
                      k_fill_plane_, k_icp_solve_, k_pyramid_bands_, k_bilateral_bands_})
    if (k) clReleaseKernel(k);
  for (auto& [m, bytes] : buffers_) {
    clReleaseMemObject(m);
    gpu_memory_(-static_cast<int64_t>(bytes));
  }
}

void OpenclBackend::set_split_runs(int runs) {
  if (runs < 1 || runs > static_cast<int>(kMaxSplitRuns))
    throw std::invalid_argument("kfusion-opencl: work-sharing runs must be 1 to " + std::to_string(kMaxSplitRuns));
  // The runs not yet set (-1) and no work-item done; blocking, so `words` may go.
  std::vector<cl_int> words(static_cast<size_t>(runs) + 2, -1);
  words[0] = runs;
  words.back() = 0;
  cl::check(clEnqueueWriteBuffer(rt_->queue(), split_words_, CL_TRUE, 0, words.size() * sizeof(cl_int), words.data(), 0,
                                 nullptr, nullptr),
            "write work-sharing runs");
}

cl_mem OpenclBackend::buffer(size_t bytes) {
  cl_mem m = rt_->create_buffer(bytes);
  buffers_.emplace_back(m, bytes);
  gpu_memory_(static_cast<int64_t>(bytes));
  return m;
}

void OpenclBackend::run2d(cl_kernel k, size_t w, size_t h) { run2d_at(k, 0, 0, w, h); }

void OpenclBackend::run2d_at(cl_kernel k, size_t x0, size_t y0, size_t w, size_t h) {
  const size_t offset[2] = {x0, y0};
  const size_t global[2] = {cl::padded(w, local2d_[0]), cl::padded(h, local2d_[1])};
  cl::check(clEnqueueNDRangeKernel(rt_->queue(), k, 2, offset, global, local2d_, 0, nullptr, nullptr),
            "clEnqueueNDRangeKernel");
}

void OpenclBackend::run1d(cl_kernel k, size_t n, size_t local) {
  const size_t global = cl::padded(n, local);
  cl::check(clEnqueueNDRangeKernel(rt_->queue(), k, 1, nullptr, &global, &local, 0, nullptr, nullptr),
            "clEnqueueNDRangeKernel");
}

size_t OpenclBackend::split_items() const { return kSplitItemsPerUnit * compute_units_; }

void OpenclBackend::run_split(cl_kernel k) { run1d(k, split_items(), 1); }

void OpenclBackend::finish() { cl::check(clFinish(rt_->queue()), "clFinish"); }

void OpenclBackend::init_volume() {
  const cl_uint count = static_cast<cl_uint>(setup_.volume.voxels());
  const cl_uint blocks = static_cast<cl_uint>(BlockGrid(setup_.volume).bytes());
  set_args(k_init_volume_, volume_, count, occupied_, blocks);
  run1d(k_init_volume_, std::max(count, blocks), 64);
  fill_plane();
  reach_current_ = false;
}

void OpenclBackend::fill_plane() {
  if (!cpu_shapes_) return;
  const cl_uint count = static_cast<cl_uint>(setup_.volume.voxels());
  set_args(k_fill_plane_, tsdf_plane_, volume_, count);
  run1d(k_fill_plane_, count, 64);
}

void OpenclBackend::warm_up() {
  // One pass of every kernel on an empty frame, so that PoCL's per-local-size compilation
  // (or a GPU driver's lazy JIT) happens here and not in the first timed frame.
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<uint16_t> zero(setup_.input.pixels(), 0);
  init_volume();
  preprocess(zero.data(), static_cast<size_t>(setup_.input.width), 0.001f);
  build_pyramid();
  Mat4f id{};
  id.m[0] = id.m[5] = id.m[10] = id.m[15] = 1;
  Reduction red{};
  for (int l = 0; l < kPyramidLevels; ++l) track(l, id, id, red);
  if (icp_on_device_) {  // icp_solve too (the empty frame's solves fail: nothing moves)
    double pose[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    bool level0 = false;
    track_loop(IcpLoop{{1, 1, 1}, 0}, id, pose, red, level0);
  }
  integrate(id);
  raycast(id);
  std::vector<uint8_t> rgb(size_[0].pixels() * 3);
  render(rgb.data());
  finish();
  startup_.first_launch_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void OpenclBackend::preprocess(const uint16_t* raw, size_t stride, float metres_per_unit) {
  const int r = setup_.ratio;
  const size_t bytes = (static_cast<size_t>(setup_.input.height - 1) * stride +
                        static_cast<size_t>(setup_.input.width)) * sizeof(uint16_t);
  // Not blocking, and the kernels queued behind it at once: the device goes from the copy to
  // the kernels without waiting for this thread (a blocking write and the enqueues after it
  // were a round trip through PoCL's threads' wake-ups); the wait at the end keeps `raw` the
  // caller's once this returns.
  cl_event written = nullptr;
  cl::check(clEnqueueWriteBuffer(rt_->queue(), raw_, CL_FALSE, 0, bytes, raw, 0, nullptr, &written), "write depth");
  set_args(k_depth_to_metres_, metres_, u2(size_[0]), raw_, static_cast<cl_uint>(stride), static_cast<cl_int>(r),
           metres_per_unit);
  const ImageSize padded = size_[0].padded(kBilateralRadius);
  run2d(k_depth_to_metres_, static_cast<size_t>(padded.width), static_cast<size_t>(padded.height));
  if (k_bilateral_bands_) {  // CPU devices: bands shared out (RUN_SPLIT)
    set_args(k_bilateral_bands_, depth_[0], metres_, u2(size_[0]), gaussian_, bilateral_scratch_, split_words_);
    run_split(k_bilateral_bands_);
  } else {
    set_args(k_bilateral_, depth_[0], metres_, u2(size_[0]), gaussian_);
    run2d(k_bilateral_, static_cast<size_t>((size_[0].width + 15) / 16), static_cast<size_t>(size_[0].height));
  }
  max_depth_ = static_cast<float>(raw_depth_max(raw, stride, r, size_[0].width, size_[0].height)) * metres_per_unit;
  cl::wait_and_release(written, "write depth (wait)");
}

void OpenclBackend::build_pyramid() {
  if (k_pyramid_bands_) {  // CPU devices: one launch, the bands shared out (RUN_SPLIT)
    set_args(k_pyramid_bands_, depth_[0], depth_[1], depth_[2], vertex_[0], vertex_[1], vertex_[2], normal_[0],
             normal_[1], normal_[2], u2(size_[0]), u2(size_[1]), u2(size_[2]), f4(setup_.k[0]), f4(setup_.k[1]),
             f4(setup_.k[2]), pyramid_scratch_, split_words_);
    run_split(k_pyramid_bands_);
    return;
  }
  for (int l = 1; l < kPyramidLevels; ++l) {
    set_args(k_half_sample_, depth_[l], u2(size_[l]), depth_[l - 1]);
    run2d(k_half_sample_, static_cast<size_t>((size_[l].width + 15) / 16), static_cast<size_t>(size_[l].height));
  }
  for (int l = 0; l < kPyramidLevels; ++l) {
    const size_t w = static_cast<size_t>(size_[l].width), h = static_cast<size_t>(size_[l].height);
    set_args(k_depth_to_vertex_, vertex_[l], u2(size_[l]), depth_[l], f4(setup_.k[l]));
    run2d(k_depth_to_vertex_, (w + 15) / 16, h);  // 16 pixels per work-item
    set_args(k_vertex_to_normal_, normal_[l], u2(size_[l]), vertex_[l]);
    run2d(k_vertex_to_normal_, (w + 15) / 16, h);
  }
}

size_t OpenclBackend::enqueue_track(int level, const Mat4f& view, bool solve, int iterations) {
  // Work-items for about reduce_steps_per_item_ steps of 16 pixels each (at most
  // reduce_items_): the coarse levels then launch, write back and sum fewer partial sums.
  const size_t steps = (size_[level].pixels() + 15) / 16;
  const size_t items = std::min(
      reduce_items_, cl::padded(std::max<size_t>(steps / reduce_steps_per_item_, 2 * reduce_local_), reduce_local_));
  set_args(k_track_reduce_, partial_, u2(size_[level]), vertex_[level], normal_[level], u2(size_[0]),
           ref_vertex_, ref_normal_, icp_pose_, view, icp_stop_, static_cast<cl_int>(level),
           static_cast<cl_int>(solve && solve_in_track_), icp_done_, icp_state_, split_words_,
           static_cast<cl_int>(items), static_cast<cl_int>(iterations));
  if (cpu_shapes_)
    run_split(k_track_reduce_);  // the items' runs shared out
  else
    run1d(k_track_reduce_, items, reduce_local_);
  return items;
}

void OpenclBackend::track(int level, const Mat4f& pose, const Mat4f& view, Reduction& out) {
  // (The stop flags stay 0 outside track_loop(); the blocking read below ends the write's use
  // of pose_host_ before the next call changes it.)
  pose_host_ = pose;
  cl::check(clEnqueueWriteBuffer(rt_->queue(), icp_pose_, CL_FALSE, 0, sizeof(pose_host_), &pose_host_, 0, nullptr,
                                 nullptr),
            "write pose");
  const size_t items = enqueue_track(level, view, false, 1);
  cl::check(clEnqueueReadBuffer(rt_->queue(), partial_, CL_TRUE, 0, items * Reduction::kSize * sizeof(float),
                                partial_host_.data(), 0, nullptr, nullptr),
            "read reduction");
  for (double& s : out.sums) s = 0;
  for (size_t i = 0; i < items; ++i)
    for (int j = 0; j < Reduction::kSize; ++j)
      out.sums[j] += partial_host_[i * Reduction::kSize + static_cast<size_t>(j)];
}

bool OpenclBackend::track_loop(const IcpLoop& loop, const Mat4f& view, double (&pose)[16], Reduction& level0,
                               bool& have_level0) {
  if (!icp_on_device_) return false;
  for (int k = 0; k < 16; ++k) {
    state_host_.pose[k] = pose[k];
    pose_host_.m[k] = static_cast<float>(pose[k]);
  }
  state_host_.threshold = loop.threshold;
  state_host_.have_level0 = 0;
  cl::check(clEnqueueWriteBuffer(rt_->queue(), icp_pose_, CL_FALSE, 0, sizeof(pose_host_), &pose_host_, 0, nullptr,
                                 nullptr),
            "write pose");
  cl::check(clEnqueueWriteBuffer(rt_->queue(), icp_state_, CL_FALSE, 0, sizeof(state_host_), &state_host_, 0, nullptr,
                                 nullptr),
            "write ICP state");
  // Every iteration queued up front, coarse to fine, each track_reduce followed by icp_solve
  // (or solving itself); a level's iterations after its stop flag is set are no-ops. Reading the
  // flags back after the iterations a level usually takes, to queue the rest only where needed,
  // was no faster on PoCL: a round trip costs about what the no-op launches it saves do.
  for (int level = kPyramidLevels - 1; level >= 0; --level) {
    if (solve_in_track_) {  // CPU devices: the level's iterations in one launch
      enqueue_track(level, view, true, loop.iterations[level]);
      continue;
    }
    for (int it = 0; it < loop.iterations[level]; ++it) {
      const size_t items = enqueue_track(level, view, true, 1);
      set_args(k_icp_solve_, partial_, static_cast<cl_int>(items), icp_state_, icp_pose_, icp_stop_,
               static_cast<cl_int>(level));
      run1d(k_icp_solve_, 1, 1);
    }
  }
  // The flags back to 0 (as they were at the start, and as track() needs them).
  cl::check(clEnqueueWriteBuffer(rt_->queue(), icp_stop_, CL_FALSE, 0, sizeof(kNoStop), kNoStop, 0, nullptr, nullptr),
            "clear ICP stop flags");
  cl::check(clEnqueueReadBuffer(rt_->queue(), icp_state_, CL_TRUE, 0, sizeof(state_host_), &state_host_, 0, nullptr,
                                nullptr),
            "read ICP state");
  for (int k = 0; k < 16; ++k) pose[k] = state_host_.pose[k];
  for (int j = 0; j < Reduction::kSize; ++j) level0.sums[j] = state_host_.sums[j];
  have_level0 = state_host_.have_level0 != 0;
  return true;
}

void OpenclBackend::integrate(const Mat4f& pose) {
  const Mat4f inv = rigid_inverse(pose);
  const VolumeShape& v = setup_.volume;
  const cl_uint4 res = {{static_cast<cl_uint>(v.res[0]), static_cast<cl_uint>(v.res[1]),
                         static_cast<cl_uint>(v.res[2]), 0}};
  const cl_float4 dim = {{v.dim[0], v.dim[1], v.dim[2], 0}};
  const float zfar = max_depth_ + setup_.mu;
  // Work-items only for the lines that cross the frustum's bounding box: at 256^3 typically
  // under half of the volume's 65536 lines, each of which would otherwise clip itself away.
  int lo[3], hi[3];
  const FrustumPyramid frustum(pose, setup_.k[0], size_[0], zfar);
  if (!frustum.voxel_bounds(v, lo, hi)) return;
  cl_event lines_written = nullptr;
  set_args(k_integrate_, volume_, res, dim, depth_[0], u2(size_[0]), inv, f4(setup_.k[0]), setup_.mu, zfar,
           occupied_, block_counts(v), super_counts(v));
  if (integrate_rows_) {
    // Within the box, a slice's lines that miss the pyramid (three quarters of them, typically)
    // leave at once instead of each clipping itself away, as kfusion-cpp's slices do.
    for (int z = lo[2]; z <= hi[2]; ++z) {
      cl_int2& lines = slice_lines_host_[static_cast<size_t>(z)];
      if (!frustum.slice_lines(v, z, lines.s[0], lines.s[1])) lines = {{1, 0}};
    }
    const size_t first = static_cast<size_t>(lo[2]) * sizeof(cl_int2);
    // Not blocking, the kernel queued behind it at once (as preprocess()'s upload); the wait
    // at the end keeps the host's copy free for the next integration.
    cl::check(clEnqueueWriteBuffer(rt_->queue(), slice_lines_, CL_FALSE, first,
                                   static_cast<size_t>(hi[2] - lo[2] + 1) * sizeof(cl_int2),
                                   slice_lines_host_.data() + lo[2], 0, nullptr, &lines_written),
              "clEnqueueWriteBuffer(slice lines)");
  }
  if (integrate_rows_) {
    const cl_int4 box = {{lo[1], hi[1], lo[2], hi[2]}};
    cl::check(clSetKernelArg(k_integrate_, 15, sizeof(box), &box), "clSetKernelArg(box)");
  }
  if (integrate_rows_ && cpu_shapes_) {
    run_split(k_integrate_);  // the box's slices shared out
  } else {
    // Rows kernel: a work-item per (y, z) line along x; columns kernel: per (x, y) column along z.
    const int a0 = integrate_rows_ ? 1 : 0, a1 = integrate_rows_ ? 2 : 1;
    run2d_at(k_integrate_, static_cast<size_t>(lo[a0]), static_cast<size_t>(lo[a1]),
             static_cast<size_t>(hi[a0] - lo[a0] + 1), static_cast<size_t>(hi[a1] - lo[a1] + 1));
  }
  reach_current_ = false;
  if (lines_written) cl::wait_and_release(lines_written, "clEnqueueWriteBuffer(slice lines) (wait)");
}

void OpenclBackend::raycast(const Mat4f& pose) {
  const VolumeShape& v = setup_.volume;
  const cl_uint4 res = {{static_cast<cl_uint>(v.res[0]), static_cast<cl_uint>(v.res[1]),
                         static_cast<cl_uint>(v.res[2]), 0}};
  const cl_float4 dim = {{v.dim[0], v.dim[1], v.dim[2], 0}};
  const float step = std::min({v.dim[0], v.dim[1], v.dim[2]}) / static_cast<float>(std::max({v.res[0], v.res[1], v.res[2]}));
  const float largestep = 0.75f * setup_.mu;
  const cl_uint4 blocks = block_counts(v);
  cl_event reach_written = nullptr;
  if (reach_current_) {
    // No integration since the last raycast (integration-rate > 1): the same blocks, the same reach.
  } else if (reach_on_host_) {
    // The occupancy read back, the reach computed here (core/block_reach.h) and written to the
    // device: on a CPU device the same memory, and two 32 KiB copies at 256^3 cost far less
    // than the block_reach kernel does on PoCL.
    const BlockGrid grid(v);
    cl::check(clEnqueueReadBuffer(rt_->queue(), occupied_, CL_TRUE, 0, grid.blocks(), occupied_host_.data(), 0,
                                  nullptr, nullptr),
              "read block occupancy");
    block_reach_.compute(occupied_host_.data(), grid);
    // Not blocking, the raycast queued behind it at once; the wait at the end keeps the host's
    // bytes free to change once this returns.
    cl::check(clEnqueueWriteBuffer(rt_->queue(), reach_[0], CL_FALSE, 0, grid.blocks(), block_reach_.reach.data(), 0,
                                   nullptr, &reach_written),
              "write block reach");
  } else {
    // The blocks' reach, an axis at a time: occupancy -> reach_[1] -> reach_[2] -> reach_[0].
    const cl_mem from[3] = {occupied_, reach_[1], reach_[2]}, to[3] = {reach_[1], reach_[2], reach_[0]};
    for (cl_int axis = 0; axis < 3; ++axis) {
      set_args(k_block_reach_, to[axis], from[axis], blocks, axis);
      run2d(k_block_reach_, blocks.s[0], static_cast<size_t>(blocks.s[1]) * blocks.s[2]);
    }
  }
  reach_current_ = true;
  set_args(k_raycast_, ref_vertex_, ref_normal_, u2(size_[0]), volume_, res, dim, pose, f4(setup_.k[0]), step,
           largestep, reach_[0], blocks, tsdf_plane_, split_words_);
  if (cpu_shapes_) {
    run_split(k_raycast_);  // the row bands shared out
  } else {
    run2d(k_raycast_, static_cast<size_t>((size_[0].width + 15) / 16),  // GPUs: one 16-ray packet per work-item
          static_cast<size_t>(size_[0].height));
  }
  if (reach_written) cl::wait_and_release(reach_written, "write block reach (wait)");
}

void OpenclBackend::render(uint8_t* rgb) {
  const cl_uint n = static_cast<cl_uint>(size_[0].pixels());
  set_args(k_render_, rgb_, n, ref_vertex_, ref_normal_);
  run1d(k_render_, n, 64);
  cl::check(clEnqueueReadBuffer(rt_->queue(), rgb_, CL_TRUE, 0, static_cast<size_t>(n) * 3, rgb, 0, nullptr, nullptr),
            "read rendering");
}

void OpenclBackend::read_volume(Voxel* out) {
  cl::check(clEnqueueReadBuffer(rt_->queue(), volume_, CL_TRUE, 0, setup_.volume.voxels() * sizeof(Voxel), out, 0,
                                nullptr, nullptr),
            "read volume");
}

void OpenclBackend::write_volume(const Voxel* in) {
  cl::check(clEnqueueWriteBuffer(rt_->queue(), volume_, CL_TRUE, 0, setup_.volume.voxels() * sizeof(Voxel), in, 0,
                                 nullptr, nullptr),
            "write volume");
  fill_plane();
  reach_current_ = false;
  const std::vector<uint8_t> occ = block_occupancy(in, setup_.volume);
  cl::check(clEnqueueWriteBuffer(rt_->queue(), occupied_, CL_TRUE, 0, occ.size(), occ.data(), 0, nullptr, nullptr),
            "write block occupancy");
}

void OpenclBackend::read_map(MapKind kind, int level, float* out) {
  cl_mem m = nullptr;
  size_t n = size_[level].pixels();
  switch (kind) {
    case MapKind::kFilteredDepth: m = depth_[0]; n = size_[0].pixels(); break;
    case MapKind::kDepth: m = depth_[level]; break;
    case MapKind::kVertex: m = vertex_[level]; n *= 3; break;
    case MapKind::kNormal: m = normal_[level]; n *= 3; break;
    case MapKind::kRaycastVertex: m = ref_vertex_; n = size_[0].pixels() * 3; break;
    case MapKind::kRaycastNormal: m = ref_normal_; n = size_[0].pixels() * 3; break;
  }
  cl::check(clEnqueueReadBuffer(rt_->queue(), m, CL_TRUE, 0, n * sizeof(float), out, 0, nullptr, nullptr), "read map");
}

void OpenclBackend::write_reference(const float* vertex, const float* normal) {
  const size_t bytes = size_[0].pixels() * 3 * sizeof(float);
  cl::check(clEnqueueWriteBuffer(rt_->queue(), ref_vertex_, CL_TRUE, 0, bytes, vertex, 0, nullptr, nullptr), "write");
  cl::check(clEnqueueWriteBuffer(rt_->queue(), ref_normal_, CL_TRUE, 0, bytes, normal, 0, nullptr, nullptr), "write");
}

}  // namespace slamperf::kfusion
