// e^x for x <= 0, the bilateral filter's range weight exp(-d^2 / (2 e_d^2)) on both back-ends.
// Plain float and integer arithmetic (no call into libm), so a loop over pixels that uses it
// vectorises; opencl/kfusion_kernels.cl computes the same steps in OpenCL C.
//
// Method (Cody-Waite range reduction, as in Cephes' expf): x = k ln2 + r with |r| <= ln2 / 2,
// e^r by a degree-7 polynomial, then 2^k put into the exponent bits. Within 1 ulp of expf
// on every float of [-86, 0]; below that (where e^x nears the subnormal floats, slow on many CPUs) x is
// taken as -86: a neighbour 1.3 m or more off the centre depth weighs about 4e-38 instead of
// less (against the centre pixel's weight of 1). No select on x after the polynomial: GCC
// would turn it into a branch and not vectorise the caller's loop.
#pragma once

#include <bit>
#include <cstdint>

namespace slamperf::kfusion {

inline float exp_negative(float x) {
  constexpr float kLog2e = 1.44269504088896341f;
  constexpr float kLn2Hi = 0.693359375f;  // ln 2 split so that k * kLn2Hi is exact
  constexpr float kLn2Lo = -2.12194440e-4f;
  constexpr float kMin = -86.0f;  // k >= -124: p * 2^k stays a normal float
  const float xc = x > kMin ? x : kMin;
  // k = x log2 e rounded to the nearest integer (the conversion truncates towards 0, and
  // x log2 e - 0.5 is negative).
  const float k = static_cast<float>(static_cast<int32_t>(xc * kLog2e - 0.5f));
  const float r = (xc - k * kLn2Hi) - k * kLn2Lo;
  const float r2 = r * r;
  const float p = ((((((1.9875691500e-4f * r + 1.3981999507e-3f) * r + 8.3334519073e-3f) * r + 4.1665795894e-2f) * r +
                     1.6666665459e-1f) * r + 5.0000001201e-1f) * r2 + r) + 1.0f;
  const float scale = std::bit_cast<float>((static_cast<int32_t>(k) + 127) << 23);
  return p * scale;
}

}  // namespace slamperf::kfusion
