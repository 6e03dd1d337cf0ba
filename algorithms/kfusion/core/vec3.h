// Minimal float3 arithmetic for the CPU kernels and the host side of both back-ends (mirrors
// OpenCL C's float3 built-ins).
#pragma once

#include "kfusion_types.h"

#include <cmath>

namespace slamperf::kfusion {

struct Float3 {
  float x, y, z;
};
static_assert(sizeof(Float3) == 12);

inline Float3 operator+(Float3 a, Float3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Float3 operator-(Float3 a, Float3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Float3 operator*(Float3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float dot(Float3 a, Float3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Float3 cross(Float3 a, Float3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length(Float3 a) { return std::sqrt(dot(a, a)); }
inline Float3 normalize(Float3 a) { return a * (1.0f / length(a)); }

// m * (p, 1): rigid or projective transform of a point (no division).
inline Float3 transform(const Mat4f& m, Float3 p) {
  const float* r = m.m;
  return {r[0] * p.x + r[1] * p.y + r[2] * p.z + r[3], r[4] * p.x + r[5] * p.y + r[6] * p.z + r[7],
          r[8] * p.x + r[9] * p.y + r[10] * p.z + r[11]};
}
// Rotation part only.
inline Float3 rotate(const Mat4f& m, Float3 p) {
  const float* r = m.m;
  return {r[0] * p.x + r[1] * p.y + r[2] * p.z, r[4] * p.x + r[5] * p.y + r[6] * p.z,
          r[8] * p.x + r[9] * p.y + r[10] * p.z};
}
inline Float3 translation(const Mat4f& m) { return {m.m[3], m.m[7], m.m[11]}; }

// Inverse of a rigid transform (rotation transposed).
inline Mat4f rigid_inverse(const Mat4f& a) {
  const float* r = a.m;
  Mat4f o{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) o.m[i * 4 + j] = r[j * 4 + i];
  for (int i = 0; i < 3; ++i)
    o.m[i * 4 + 3] = -(o.m[i * 4 + 0] * r[3] + o.m[i * 4 + 1] * r[7] + o.m[i * 4 + 2] * r[11]);
  o.m[15] = 1;
  return o;
}

}  // namespace slamperf::kfusion
