// Intrinsics and distortion of the TUM RGB-D (Freiburg) Kinect colour cameras, as published on
// the TUM RGB-D "file formats" page (values at the precision of ORB-SLAM2's TUM1/2/3.yaml).
// The depth images of the TUM dataset are pre-registered to the colour images, so the depth
// camera uses the same model.
#pragma once

#include <filesystem>
#include <string>

#include "runner/dataset/sensor.h"

namespace slamperf::convert {

struct FreiburgCamera {
  std::string name;  // "fr1", "fr2", "fr3", "ros"
  double fx, fy, cx, cy;
  dataset::Distortion distortion;
  std::array<double, 5> coeffs;  // k1 k2 p1 p2 k3
};

// name: "fr1"/"freiburg1", "fr2"/"freiburg2", "fr3"/"freiburg3", "ros". Throws UserError
// (listing the choices) for anything else.
FreiburgCamera freiburg_camera(const std::string& name);

// "fr1", "fr2", "fr3" when the directory's own name contains freiburg<N> or fr<N>;
// empty when none does.
std::string freiburg_camera_from_path(const std::filesystem::path& dir);

}  // namespace slamperf::convert
