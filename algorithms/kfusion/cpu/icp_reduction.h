// kfusion-cpp's ICP step over a run of pixels of a pyramid level (a row, or consecutive rows):
// projective association with the raycast reference, SLAMBench's distance and normal checks,
// and the point-to-plane sums (Reduction) of the inliers.
#pragma once

#include "kfusion_types.h"
#include "vec3.h"

namespace slamperf::kfusion {

// Adds the run's contribution to the 32 sums `s` (Reduction's layout): `vert` and `norm` are its
// n pixels (a pixel's terms do not depend on where it lies in the map), `pose` moves them into
// the volume, `view` (K * reference pose^-1) projects them into the refW x refH reference maps.
void track_pixels(const Float3* vert, const Float3* norm, int n, const Float3* ref_vertex, const Float3* ref_normal,
                  int refW, int refH, const Mat4f& pose, const Mat4f& view, double* s);

}  // namespace slamperf::kfusion
