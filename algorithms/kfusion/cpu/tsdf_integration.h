// TSDF integration of one line of voxels along x (kfusion-cpp's inner loop), in two builds of
// the same arithmetic: a portable one (GCC vectorises it: SSE2, or AVX2 through a clone picked
// at load time) and an AVX-512 one written with intrinsics (16 lanes, a native gather for the
// depth read). Both give bit-identical voxels; test_kfusion_integration checks that.
#pragma once

#include "kfusion_types.h"
#include "vec3.h"

#include <cstdint>

namespace slamperf::kfusion {

// What a row kernel needs besides the row itself.
struct RowParams {
  float fx, fy, cx, cy;  // level-0 intrinsics
  float width, height;   // image size as float (bounds)
  int stride;            // image width in pixels
  const float* depth;
  float mu, inv_mu;
};

// A line of voxel centres a + t * b (camera coordinates) in the form both row kernels project
// it in: the image's homogeneous coordinates, so that fu = hu / z and fv = hv / z, with hu, hv
// and z linear in t (the pixel centre's +0.5 folded in: hu = fx x + (cx + 0.5) z), and the
// squared distance to the camera over mu^2 as a quadratic in t, so that sqrt(q) / z is
// SLAMBench's sqrt(1 + (x/z)^2 + (y/z)^2) / mu, its sdf's factor. The same formulas as
// SLAMBench's (x/z and y/z never formed) in eight operations fewer per voxel; the rounding
// differs (test_kfusion_integration bounds by how much).
struct LineProjection {
  float u0, u1, v0, v1, z0, z1;  // hu = u0 + u1 t, hv = v0 + v1 t, z = z0 + z1 t
  float q0, q1, q2;              // q = (q2 t + q1) t + q0
};

inline LineProjection line_projection(Float3 a, Float3 b, const RowParams& p) {
  const float su = p.cx + 0.5f, sv = p.cy + 0.5f, m2 = p.inv_mu * p.inv_mu;
  return {p.fx * a.x + su * a.z,
          p.fx * b.x + su * b.z,
          p.fy * a.y + sv * a.z,
          p.fy * b.y + sv * b.z,
          a.z,
          b.z,
          dot(a, a) * m2,
          2 * dot(a, b) * m2,
          dot(b, b) * m2};
}

struct RowResult {
  uint32_t updated = 0;  // voxels given a new value
  // Bit b: the 8-voxel block b of the line (x >> 3) must be marked occupied (tsdf_blocks.h).
  // At least the blocks this call wrote a non-empty value into, at most those holding a
  // non-empty voxel in [first, last] afterwards (the portable kernel reports all of these,
  // the AVX-512 one the first set: a block with an older non-empty voxel is marked already).
  uint64_t nonempty_blocks = 0;
};

static_assert(kMaxVolumeResolution / 8 <= 64, "RowResult::nonempty_blocks has a bit per 8-voxel block of a line");

// TSDF update of voxels [first, last] of one line of at most kMaxVolumeResolution voxels along x, whose
// centres are a + x * b in camera coordinates, given as line_projection(a, b, p) (the caller makes
// a slice's projections together, GCC vectorising them, so a call starts from loads rather than
// behind their chain of products). Voxels that are not updated keep their value.
// `tsdf_row`, where not null, is the line's tsdf plane (TsdfPlane): the kernel keeps each
// voxel's entry equal to its tsdf.
using RowKernel = RowResult (*)(Voxel* row, int16_t* tsdf_row, int first, int last, const LineProjection& l,
                                const RowParams& p);

enum class IntegrationIsa { portable, avx512 };

// The kernel for `isa`, or nullptr where this build or CPU cannot run it.
RowKernel row_kernel(IntegrationIsa isa);
// The fastest kernel this CPU runs.
IntegrationIsa best_integration_isa();
const char* integration_isa_name(IntegrationIsa isa);

}  // namespace slamperf::kfusion
