// kfusion-cpp's ICP step over one row of a pyramid level: projective association with the
// raycast reference, SLAMBench's distance and normal checks, and the point-to-plane sums
// (Reduction) of the inliers.
#pragma once

#include "kfusion_types.h"
#include "vec3.h"

namespace slamperf::kfusion {

// Adds the row's contribution to the 32 sums `s` (Reduction's layout): `vert` and `norm` are the
// row's W pixels, `pose` moves them into the volume, `view` (K * reference pose^-1) projects
// them into the refW x refH reference maps.
void track_row(const Float3* vert, const Float3* norm, int W, const Float3* ref_vertex, const Float3* ref_normal,
               int refW, int refH, const Mat4f& pose, const Mat4f& view, double* s);

}  // namespace slamperf::kfusion
