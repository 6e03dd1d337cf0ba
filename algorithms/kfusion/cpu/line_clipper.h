// Clipping the lines of voxels of an integration to the camera frustum (kfusion-cpp).
#pragma once

#include "kfusion_types.h"
#include "vec3.h"

namespace slamperf::kfusion {

// Clips lines of voxels p(t) = a + t * b (camera frame; one b for all lines of an
// integration) to the t where the voxel can project into the image at a depth in
// [1e-4, zfar]. Each bound is a plane c0 + c1 t >= 0 with c1 fixed by b, so the divisions
// are done once per integration (a multiply per line and plane after that); one voxel of
// margin, so the exact per-voxel checks still decide.
class LineClipper {
 public:
  LineClipper(Float3 b, const Intrinsics& k, ImageSize size, float zfar);

  // The t range in [0, count) of each of n lines, line j starting at (ax[j], ay[j], az[j]):
  // first[j] > last[j] where it misses the frustum. One slice's lines at once, so the loop
  // runs across lines in vector lanes (cloned for AVX-512 and AVX2); one line at a time, the
  // clipping was a tenth of the integration.
  void ranges(const float* ax, const float* ay, const float* az, int n, int count, int* first, int* last) const;

 private:
  static constexpr int kPlanes = 6;
  // The planes' c0 (for a point, with the constant terms) or c1 (for a direction): z >= 1e-4,
  // z <= zfar, and u, v within [0, W) x [0, H) (the pixel the per-voxel test rounds to).
  struct Planes {
    float fx, fy, cx, cy, W, H, zfar;
    float c(int i, float x, float y, float z, float one) const;
  };
  Planes planes_;
  // Per plane, from its c1: the lines rise through it (it bounds t below), fall (above), or
  // run parallel to it.
  bool rising_[kPlanes], falling_[kPlanes], parallel_[kPlanes];
  float neg_inv_[kPlanes];  // -1 / c1
};

}  // namespace slamperf::kfusion
