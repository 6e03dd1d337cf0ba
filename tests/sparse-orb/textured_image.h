// Deterministic textured test images for the ORB extractor: overlapping rectangles and discs of
// random grey levels over smooth noise, so corners are everywhere in the image.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace slamperf::sparse_orb::test {

// `contrast` scales the texture's deviation from mid grey (1 = full range).
cv::Mat textured_image(int width, int height, uint64_t seed, double contrast = 1.0);

}  // namespace slamperf::sparse_orb::test
