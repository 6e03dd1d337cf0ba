// kfusion-cpp's pyramid and maps, one image row per call: half-sampling of the depth, the
// vertex map and the normal map (SLAMBench's rules). Branch-free, so GCC vectorises them, and
// built without fused multiply-adds, so every clone gives the same bits as the scalar rules.
#pragma once

#include "kfusion_types.h"
#include "vec3.h"

namespace slamperf::kfusion {

// Row y of the half-sampled depth (W pixels) from rows 2y and 2y + 1 of the finer level
// (`in`, `in_width` pixels wide): the mean of each 2x2 block over its pixels within 3 e_d of the
// block's first pixel, 0 where that pixel has no depth.
void half_sample_row(const float* in, int in_width, int W, float* out);

// Row y of the vertex map from the depth row: (z (x - cx) / fx, z (y - cy) / fy, z), 0 where z <= 0.
void vertex_row(const float* depth, int W, int y, const Intrinsics& k, Float3* out);

// A row of the normal map from the vertex rows above, at and below it (clamped at the image's
// edges): the normalised cross product of the vertical and horizontal differences, invalid
// (x = kInvalidNormal) where a neighbour or the pixel has no depth or the product is 0.
void normal_row(const Float3* up, const Float3* row, const Float3* down, int W, Float3* out);

}  // namespace slamperf::kfusion
