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
// centres are a + x * b in camera coordinates. Voxels that are not updated keep their value.
// `tsdf_row`, where not null, is the line's tsdf plane (TsdfPlane): the kernel keeps each
// voxel's entry equal to its tsdf.
using RowKernel = RowResult (*)(Voxel* row, int16_t* tsdf_row, int first, int last, Float3 a, Float3 b,
                                const RowParams& p);

enum class IntegrationIsa { portable, avx512 };

// The kernel for `isa`, or nullptr where this build or CPU cannot run it.
RowKernel row_kernel(IntegrationIsa isa);
// The fastest kernel this CPU runs.
IntegrationIsa best_integration_isa();
const char* integration_isa_name(IntegrationIsa isa);

}  // namespace slamperf::kfusion
