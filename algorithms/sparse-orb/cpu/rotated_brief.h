// ORB's orientation and descriptor: the intensity-centroid angle over a circular patch of
// radius 15 (Rublee et al. 2011), and a 256-bit BRIEF test pattern rotated by that angle. The
// pattern is this project's own: 256 point pairs drawn once from an isotropic Gaussian
// (sigma = patch size / 5, BRIEF's G II) inside the radius-15 circle by a fixed integer
// generator, so it is the same on every platform.
#pragma once

#include "feature_set.h"

#include <opencv2/core.hpp>

#include <vector>

namespace slamperf::sparse_orb {

inline constexpr int kPatchRadius = 15;
inline constexpr int kPatchSize = 2 * kPatchRadius + 1;

// Angle in degrees [0, 360) of the patch centred on the integer pixel (x, y) of `image`, which
// must lie at least kPatchRadius pixels inside the image.
float intensity_centroid_angle(const cv::Mat& image, int x, int y);

// Descriptor of the patch centred on (x, y) of the smoothed `image`, the pattern rotated by
// `angle_deg`; (x, y) must lie at least kPatchRadius + 1 pixels inside the image.
void rotated_brief(const cv::Mat& image, int x, int y, float angle_deg, Descriptor& out);

// The pattern's 512 points (x, y): test i compares point 2i with point 2i + 1 (bit i % 8 of
// byte i / 8 is set when the first is darker); for the OpenCL back-end and the tests.
std::vector<cv::Point> brief_pattern();

}  // namespace slamperf::sparse_orb
