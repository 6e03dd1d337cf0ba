#include "runner/convert/freiburg_camera.h"

#include <regex>

#include "runner/common/error.h"

namespace slamperf::convert {

FreiburgCamera freiburg_camera(const std::string& name) {
  using dataset::Distortion;
  if (name == "fr1" || name == "freiburg1")
    return {"fr1", 517.306408, 516.469215, 318.643040, 255.313989, Distortion::RadTan,
            {0.262383, -0.953104, -0.005358, 0.002628, 1.163314}};
  if (name == "fr2" || name == "freiburg2")
    return {"fr2", 520.908620, 521.007327, 325.141442, 249.701764, Distortion::RadTan,
            {0.231222, -0.784899, -0.003257, -0.000105, 0.917205}};
  if (name == "fr3" || name == "freiburg3")  // fr3 images are already undistorted
    return {"fr3", 535.4, 539.2, 320.1, 247.6, Distortion::None, {0, 0, 0, 0, 0}};
  if (name == "ros")
    return {"ros", 525.0, 525.0, 319.5, 239.5, Distortion::None, {0, 0, 0, 0, 0}};
  throw UsageError("unknown TUM camera '" + name + "' (choose fr1, fr2, fr3 or ros)");
}

std::string freiburg_camera_from_path(const std::filesystem::path& dir) {
  static const std::regex pattern(R"((^|[^a-z0-9])(freiburg|fr)([123])([^0-9]|$))",
                                  std::regex::icase);
  // Only the sequence directory's own name ("rgbd_dataset_freiburg1_xyz"): parents such as
  // a build or home directory must not decide the camera by accident.
  std::filesystem::path p = std::filesystem::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::string name = p.filename().string();
  std::smatch m;
  if (std::regex_search(name, m, pattern)) return "fr" + m[3].str();
  return {};
}

}  // namespace slamperf::convert
