// The largest raw depth of the compute image (every `ratio`-th pixel of every `ratio`-th row),
// which sets integration's far bound: the OpenCL back-end's host scan (kfusion-cpp takes it
// while converting to metres).
#pragma once

#include <cstddef>
#include <cstdint>

namespace slamperf::kfusion {

uint16_t raw_depth_max(const uint16_t* raw, size_t stride, int ratio, int width, int height);

}  // namespace slamperf::kfusion
