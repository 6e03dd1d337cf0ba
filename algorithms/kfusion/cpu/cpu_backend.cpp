#include "cpu_backend.h"

#include "block_reach.h"
#include "frustum_pyramid.h"
#include "icp_reduction.h"
#include "line_clipper.h"
#include "pyramid_maps.h"
#include "raycast_packets.h"
#include "run_split.h"
#include "tsdf_integration.h"
#include "tsdf_plane.h"
#include "tsdf_sampling.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>

namespace slamperf::kfusion {

namespace {
constexpr Float3 kInvalidNormal3{kInvalidNormal, 0, 0};
// Parallel loops share their rows (or slices) through RunSplit (run_split.h): each thread its own
// contiguous run, the same rows in the maps, the ICP iterations and the raycast of a frame, and
// the runs' ends taken by whoever is done first, so a thread the OS has descheduled holds up at
// most the chunk it is on. (The depth filter's bands gained nothing from it.)
//
// Below this many pixels a loop runs on one thread: waking the team costs more than it saves
// (and much more on a loaded machine). Level 2 of a 320x240 pyramid (4800 pixels) runs on the
// team since its rows stay with the threads that hold them (faster than on one thread).
constexpr int kMinParallelPixels = 4096;
constexpr int kTrackChunkRows = 8;  // ICP rows per parallel work item
constexpr int kPrefetchLines = 4;  // integration: lines of voxels requested ahead
constexpr int kRaycastChunkRows = 4;  // raycast rows per take (run_split.h)
constexpr int kMapChunkRows = 8;      // pyramid and map rows per take
constexpr int kIntegrationChunkSlices = 2;  // integration: voxel slices per take
constexpr size_t kCacheLineFloats = 64 / sizeof(float);
}

CpuBackend::CpuBackend(const BackendSetup& setup) : setup_(setup), depth_filter_(setup.compute) {
  set_integration_isa(best_integration_isa());
  size_[0] = setup.compute;
  for (int l = 1; l < kPyramidLevels; ++l) size_[l] = size_[l - 1].half();
  for (int l = 0; l < kPyramidLevels; ++l) {
    depth_[l].resize(size_[l].pixels());
    vertex_[l].resize(size_[l].pixels());
    normal_[l].resize(size_[l].pixels());
  }
  ref_vertex_.assign(size_[0].pixels(), Float3{0, 0, 0});
  ref_normal_.assign(size_[0].pixels(), kInvalidNormal3);
  volume_.assign(setup.volume.voxels(), Voxel{static_cast<int16_t>(kTsdfScale), 0});
  block_occupied_.assign(BlockGrid(setup.volume).bytes(), 0);
  size_depth_copies();
  packet_row_ = packet_row(setup.volume);
  if (packet_row_) tsdf_plane_ = empty_tsdf_plane(setup.volume.voxels());
  track_partial_.resize(static_cast<size_t>((size_[0].height + kTrackChunkRows - 1) / kTrackChunkRows) *
                        Reduction::kSize);
}

void CpuBackend::size_depth_copies() {
  const size_t team = static_cast<size_t>(omp_get_max_threads());
  // A cache line more than the image, so no two threads' copies share one.
  if (team > 1 && depth_copy_.size() < team)
    depth_copy_.resize(team, std::vector<float>(depth_[0].size() + kCacheLineFloats));
}

std::string CpuBackend::describe() const {
  return "C++/OpenMP, " + std::to_string(omp_get_max_threads()) + " threads, " +
         integration_isa_name(integration_isa_) + " integration, " +
         (packet_row_ ? "16-ray avx512" : "one-ray") + " raycast";
}

bool CpuBackend::set_raycast_packets(bool on) {
  const PacketRow row = packet_row(setup_.volume);
  if (on && !row) return false;
  packet_row_ = on ? row : nullptr;  // the tsdf plane it reads exists where `row` does (the constructor's test)
  return true;
}

bool CpuBackend::set_integration_isa(IntegrationIsa isa) {
  const RowKernel kernel = row_kernel(isa);
  if (!kernel) return false;
  integration_isa_ = isa;
  row_kernel_ = kernel;
  return true;
}

void CpuBackend::preprocess(const uint16_t* raw, size_t stride, float metres_per_unit) {
  max_depth_ = depth_filter_.run(raw, stride, setup_.ratio, metres_per_unit, depth_[0].data());
}

void CpuBackend::build_pyramid() {
  // Half-sampling: mean of the 2x2 block, over pixels within 3 e_d of the block's first pixel.
  for (int l = 1; l < kPyramidLevels; ++l) {
    const int W = size_[l].width, H = size_[l].height, inW = size_[l - 1].width;
    const float* in = depth_[l - 1].data();
    float* out = depth_[l].data();
    for_each_split(0, H, kMapChunkRows, W * H >= kMinParallelPixels, [&](int y) {
      half_sample_row(in + static_cast<size_t>(2 * y) * static_cast<size_t>(inW), inW, W,
                      out + static_cast<size_t>(y) * static_cast<size_t>(W));
    });
  }
  for (int l = 0; l < kPyramidLevels; ++l) {
    const int W = size_[l].width, H = size_[l].height;
    const size_t w = static_cast<size_t>(W);
    const Intrinsics k = setup_.k[l];
    const float* d = depth_[l].data();
    Float3* vert = vertex_[l].data();
    Float3* norm = normal_[l].data();
    const bool parallel = W * H >= kMinParallelPixels;
    for_each_split(0, H, kMapChunkRows, parallel, [&](int y) {
      vertex_row(d + static_cast<size_t>(y) * w, W, y, k, vert + static_cast<size_t>(y) * w);
    });
    // After every row's vertices (a second region): a row's normals read its neighbours' vertices.
    for_each_split(0, H, kMapChunkRows, parallel, [&](int y) {
      normal_row(vert + static_cast<size_t>(std::max(y - 1, 0)) * w, vert + static_cast<size_t>(y) * w,
                 vert + static_cast<size_t>(std::min(y + 1, H - 1)) * w, W, norm + static_cast<size_t>(y) * w);
    });
  }
}

void CpuBackend::track(int level, const Mat4f& pose, const Mat4f& view, Reduction& out) {
  const int W = size_[level].width, H = size_[level].height;
  const int refW = size_[0].width, refH = size_[0].height;
  const Float3* vert = vertex_[level].data();
  const Float3* norm = normal_[level].data();
  // Rows in chunks, each chunk's sums in its own slot, added in chunk order afterwards: the
  // result does not depend on which thread ran what. A thread's chunks are the rows it built the
  // maps of and raycast the reference for, at every iteration (run_split.h), so they are still in
  // its core's cache, where a dynamic schedule dealt each iteration's chunks out afresh.
  const int chunks = (H + kTrackChunkRows - 1) / kTrackChunkRows;
  double* partial = track_partial_.data();
  for_each_split(0, chunks, 1, W * H >= kMinParallelPixels, [&](int c) {
    double acc[Reduction::kSize] = {};
    // The chunk's rows as one run of pixels (the maps are row-major and a pixel's terms do not
    // depend on its row): at the coarse levels, rows of 160 and 80 pixels, each pass over the
    // terms and its horizontal additions are paid per 320 pixels instead of per row.
    const int y0 = c * kTrackChunkRows, y1 = std::min(H, y0 + kTrackChunkRows);
    const size_t p = static_cast<size_t>(y0) * static_cast<size_t>(W);
    track_pixels(vert + p, norm + p, (y1 - y0) * W, ref_vertex_.data(), ref_normal_.data(), refW, refH, pose, view,
                 acc);
    for (int i = 0; i < Reduction::kSize; ++i) partial[c * Reduction::kSize + i] = acc[i];
  });
  for (int i = 0; i < Reduction::kSize; ++i) out.sums[i] = 0;
  for (int c = 0; c < chunks; ++c)
    for (int i = 0; i < Reduction::kSize; ++i) out.sums[i] += partial[c * Reduction::kSize + i];
}

void CpuBackend::integrate(const Mat4f& pose) {
  const Mat4f inv = rigid_inverse(pose);  // volume to camera
  const VolumeShape& vol = setup_.volume;
  const int X = vol.res[0], Y = vol.res[1];
  const float vx = vol.voxel_size(0), vy = vol.voxel_size(1), vz = vol.voxel_size(2);
  const Intrinsics k = setup_.k[0];
  const ImageSize size = size_[0];
  const float zfar = max_depth_ + setup_.mu;
  const RowParams params{k.fx, k.fy, k.cx, k.cy, static_cast<float>(size.width), static_cast<float>(size.height),
                         size.width, depth_[0].data(), setup_.mu, 1.0f / setup_.mu};
  Voxel* data = volume_.data();
  int16_t* plane = tsdf_plane_.empty() ? nullptr : tsdf_plane_.data();
  uint8_t* occupied = block_occupied_.data();
  const BlockGrid grid(vol);
  // One step along x in camera coordinates; rows of voxels are clipped to the frustum
  // analytically so voxels that cannot project into the image are never touched, and only the
  // lines of a slice that cross the frustum's bounding pyramid are clipped at all (a quarter
  // of them, typically).
  const Float3 step_x = rotate(inv, Float3{vx, 0, 0});
  const FrustumPyramid frustum(pose, k, size, zfar);
  const LineClipper clipper(step_x, k, size, zfar);
  uint64_t updated = 0, visited = 0;
  // The slices the frustum's bounding box spans, split into runs (run_split.h): a thread's
  // slices are neighbours, whose lines read neighbouring pixels of the depth image.
  int lo[3], hi[3];
  const bool in_view = frustum.voxel_bounds(vol, lo, hi);
  RunSplit slices(in_view ? lo[2] : 0, in_view ? hi[2] + 1 : 0, omp_get_max_threads(), kIntegrationChunkSlices);
  size_depth_copies();  // allocates only where the team has grown since the last call
#pragma omp parallel reduction(+ : updated, visited)
  {
    // Every thread's lines read all of the depth image at random, and its rows were filtered by
    // all the threads: each thread gathers from its own copy. Gathers on lines that another core
    // wrote and still shares wait for them: with the shared image read in whole first, one
    // thread still started every integration slowly. What every slice reads besides is copied
    // from the calling thread's stack frame too (measured faster, cause not pinned down).
    RowParams own = params;
    const LineClipper own_clipper = clipper;
    const FrustumPyramid own_frustum = frustum;
    const Float3 own_step = step_x;
    const Mat4f own_inv = inv;
    const int me = omp_get_thread_num();
    if (omp_get_num_threads() > 1) {
      float* copy = depth_copy_[static_cast<size_t>(me)].data();
      std::memcpy(copy, params.depth, depth_[0].size() * sizeof(float));
      own.depth = copy;
    }
    // What every line's projection shares, depending on the step alone (u1, v1, z1, q2); a
    // line's own fields (u0, v0, z0, q0, q1) are set before its kernel call.
    LineProjection projection = line_projection(Float3{0, 0, 0}, own_step, own);
    for (int z0, z1; slices.next(me, z0, z1);) {
      for (int z = z0; z < z1; ++z) {
        // The lines that can cross the frustum (with a margin: the line clipping and the per-voxel
        // tests still decide).
        int y0, y1;
        if (!own_frustum.slice_lines(vol, z, y0, y1)) continue;
        // The slice's line ranges first, so the voxels of the line kPrefetchLines ahead can be
        // requested while this one is computed: each range (about 150 voxels at 256^3) is a volume
        // row (1 KiB) from the next, a stride the hardware prefetchers do not pick up in time, and
        // the kernel otherwise starts every line on a cache miss.
        int first[kMaxVolumeResolution], last[kMaxVolumeResolution];
        float start_x[kMaxVolumeResolution], start_y[kMaxVolumeResolution], start_z[kMaxVolumeResolution];
        for (int y = y0; y <= y1; ++y) {
          const Float3 start = transform(
              own_inv, Float3{0.5f * vx, (static_cast<float>(y) + 0.5f) * vy, (static_cast<float>(z) + 0.5f) * vz});
          start_x[y] = start.x;
          start_y[y] = start.y;
          start_z[y] = start.z;
        }
        own_clipper.ranges(start_x + y0, start_y + y0, start_z + y0, y1 - y0 + 1, X, first + y0, last + y0);
        // The lines' projections (tsdf_integration.h) as arrays, which GCC vectorises; a kernel
        // call then starts from loads, not behind their chain of products.
        float u0[kMaxVolumeResolution], v0[kMaxVolumeResolution], q0[kMaxVolumeResolution], q1[kMaxVolumeResolution];
        for (int y = y0; y <= y1; ++y) {
          const LineProjection l = line_projection(Float3{start_x[y], start_y[y], start_z[y]}, own_step, own);
          u0[y] = l.u0;
          v0[y] = l.v0;
          q0[y] = l.q0;
          q1[y] = l.q1;
        }
        const size_t slice_start = static_cast<size_t>(X) * static_cast<size_t>(Y) * static_cast<size_t>(z);
        Voxel* slice = data + slice_start;
        // Per row of blocks (8 lines), the blocks its lines wrote a non-empty value into, marked
        // after the slice's lines: a branch on a line's result waits for the whole kernel call,
        // and where it mispredicted, the next call started again behind it.
        uint64_t nonempty_blocks[kMaxVolumeResolution >> kBlockShift];
        for (int by = y0 >> kBlockShift; by <= y1 >> kBlockShift; ++by) nonempty_blocks[by] = 0;
        for (int y = y0; y <= y1; ++y) {
          if (const int ahead = y + kPrefetchLines; ahead <= y1) {
            const char* line =
                reinterpret_cast<const char*>(slice + static_cast<size_t>(X) * static_cast<size_t>(ahead));
            for (int x = first[ahead] & ~15; x <= last[ahead]; x += 16)  // 16 voxels = one 64-byte cache line
              __builtin_prefetch(line + static_cast<size_t>(x) * sizeof(Voxel), 1);
          }
          if (first[y] > last[y]) continue;
          const size_t line = static_cast<size_t>(X) * static_cast<size_t>(y);
          projection.u0 = u0[y];
          projection.v0 = v0[y];
          projection.z0 = start_z[y];
          projection.q0 = q0[y];
          projection.q1 = q1[y];
          const RowResult r = row_kernel_(slice + line, plane ? plane + slice_start + line : nullptr, first[y], last[y],
                                          projection, own);
          updated += r.updated;
          visited += static_cast<uint64_t>(last[y] - first[y] + 1);
          nonempty_blocks[y >> kBlockShift] |= r.nonempty_blocks;
        }
        // Occupancy of the blocks where the slice now holds a non-empty voxel (bytes only ever
        // set to 1, so concurrent threads writing the same block agree).
        for (int by = y0 >> kBlockShift; by <= y1 >> kBlockShift; ++by) {
          for (uint64_t bits = nonempty_blocks[by]; bits; bits &= bits - 1) {
            const int bx = std::countr_zero(bits) << kBlockShift, y = by << kBlockShift;
            std::atomic_ref<uint8_t> o(occupied[grid.index(bx, y, z)]);
            if (!o.load(std::memory_order_relaxed)) {
              o.store(1, std::memory_order_relaxed);
              std::atomic_ref<uint8_t>(occupied[grid.super_index(bx, y, z)]).store(1, std::memory_order_relaxed);
            }
          }
        }
      }
    }
  }
  integrated_voxels_ = updated;
  visited_voxels_ = visited;
}

void CpuBackend::raycast(const Mat4f& pose) {
  const int W = size_[0].width, H = size_[0].height;
  const Intrinsics k = setup_.k[0];
  const VolumeShape& vol = setup_.volume;
  VolumeView view(volume_.data(), vol, block_occupied_.data());
  const float step = std::min({vol.dim[0], vol.dim[1], vol.dim[2]}) /
                     static_cast<float>(std::max({vol.res[0], vol.res[1], vol.res[2]}));
  const float largestep = 0.75f * setup_.mu;
  const Float3 origin = translation(pose);
  // The ray through pixel (x, y): unit direction and its [tmin, tmax) inside the volume, clipped
  // to the near and far planes.
  auto ray = [&](int x, int y, Float3& dir, float& tmin, float& tmax) {
    dir = normalize(
        rotate(pose, Float3{(static_cast<float>(x) - k.cx) / k.fx, (static_cast<float>(y) - k.cy) / k.fy, 1}));
    tmin = kNearPlane;
    tmax = kFarPlane;
    const float o[3] = {origin.x, origin.y, origin.z}, d[3] = {dir.x, dir.y, dir.z};
    for (int a = 0; a < 3; ++a) {
      const float inv = 1.0f / d[a];
      const float t0 = (0 - o[a]) * inv, t1 = (vol.dim[a] - o[a]) * inv;
      tmin = std::fmax(tmin, std::fmin(t0, t1));
      tmax = std::fmin(tmax, std::fmax(t0, t1));
    }
  };
  // The reference vertex and normal of pixel p from its ray's distance t (or none, t <= 0) and,
  // where it hit, the gradient there.
  auto finish = [&](size_t p, Float3 dir, float t) {
    if (t > 0) {
      const Float3 hit = origin + dir * t;
      const Float3 g = gradient(view, hit);
      const float len = length(g);
      ref_vertex_[p] = hit;
      ref_normal_[p] = len > 0 ? g * (1.0f / len) : kInvalidNormal3;
    } else {
      ref_vertex_[p] = Float3{0, 0, 0};
      ref_normal_[p] = kInvalidNormal3;
    }
  };
  const PacketRow packets = packet_row_;
  if (packets) {
    block_reach_.compute(block_occupied_.data(), BlockGrid(vol));
    view.reach = block_reach_.reach.data();
    view.tsdf = tsdf_plane_.data();  // there where packet_row() gives a kernel
  }
  const RaycastCamera camera{pose, k, W, step, largestep};
  // A run of rows per thread (run_split.h): a row's rays sample the voxels next to those of the
  // row above, which the same core then still holds in its cache, and the threads end together
  // (bands dealt out dynamically started each band's first rows cold, and the last band left
  // one thread idle).
  for_each_split(0, H, kRaycastChunkRows, true, [&](int y) {
    const size_t row = static_cast<size_t>(y) * static_cast<size_t>(W);
    if (packets) {  // 16 rays at a time (raycast_packets.h): the same maps as the loop below
      packets(view, camera, y, ref_vertex_.data() + row, ref_normal_.data() + row);
      return;
    }
    for (int x = 0; x < W; ++x) {
      Float3 dir;
      float tmin, tmax;
      ray(x, y, dir, tmin, tmax);
      const float t = tmin < tmax ? march_ray(view, origin, dir, tmin, tmax, step, largestep) : -1;
      finish(row + static_cast<size_t>(x), dir, t);
    }
  });
}

void CpuBackend::render(uint8_t* rgb) {
  const size_t n = size_[0].pixels();
  const Float3 light{1, 1, -1};
  const float ambient = 0.1f;
#pragma omp parallel for schedule(dynamic, 4096)
  for (size_t p = 0; p < n; ++p) {
    uint8_t c = 0;
    const Float3 nrm = ref_normal_[p];
    if (nrm.x != kInvalidNormal) {
      const float diffuse = std::max(dot(nrm, normalize(light - ref_vertex_[p])), 0.0f);
      c = static_cast<uint8_t>(std::clamp(diffuse + ambient, 0.0f, 1.0f) * 255.0f);
    }
    rgb[3 * p] = rgb[3 * p + 1] = rgb[3 * p + 2] = c;
  }
}

void CpuBackend::read_volume(Voxel* out) {
  std::memcpy(out, volume_.data(), volume_.size() * sizeof(Voxel));
}
void CpuBackend::write_volume(const Voxel* in) {
  std::memcpy(volume_.data(), in, volume_.size() * sizeof(Voxel));
  block_occupied_ = block_occupancy(volume_.data(), setup_.volume);
  if (!tsdf_plane_.empty()) fill_tsdf_plane(volume_.data(), tsdf_plane_);
}

void CpuBackend::read_map(MapKind kind, int level, float* out) {
  const size_t n = size_[level].pixels();
  auto copy3 = [&](const std::vector<Float3>& v) { std::memcpy(out, v.data(), n * sizeof(Float3)); };
  switch (kind) {
    case MapKind::kFilteredDepth: std::memcpy(out, depth_[0].data(), size_[0].pixels() * sizeof(float)); break;
    case MapKind::kDepth: std::memcpy(out, depth_[level].data(), n * sizeof(float)); break;
    case MapKind::kVertex: copy3(vertex_[level]); break;
    case MapKind::kNormal: copy3(normal_[level]); break;
    case MapKind::kRaycastVertex: std::memcpy(out, ref_vertex_.data(), size_[0].pixels() * sizeof(Float3)); break;
    case MapKind::kRaycastNormal: std::memcpy(out, ref_normal_.data(), size_[0].pixels() * sizeof(Float3)); break;
  }
}

void CpuBackend::write_reference(const float* vertex, const float* normal) {
  std::memcpy(ref_vertex_.data(), vertex, ref_vertex_.size() * sizeof(Float3));
  std::memcpy(ref_normal_.data(), normal, ref_normal_.size() * sizeof(Float3));
}

}  // namespace slamperf::kfusion
