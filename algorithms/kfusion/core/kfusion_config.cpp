#include "kfusion_config.h"

#include <stdexcept>

namespace slamperf::kfusion {

void declare_parameters(const Host& host) {
  host.declare_int("compute-size-ratio", "input subsampling factor (every n-th pixel)", 1, 1, 8,
                   "1|2|4|8");
  host.declare_int("integration-rate", "integrate every n-th frame", 2, 1, 1000);
  host.declare_int("tracking-rate", "track every n-th frame", 1, 1, 1000);
  host.declare_int("rendering-rate", "render every n-th frame when render is on", 4, 1, 1000);
  host.declare_bool("render", "shade the raycast into the debug image (rendering phase)", false);
  host.declare_double("icp-threshold", "ICP level stops when the update norm is below this",
                      "1e-05", 0.0, 1.0);
  host.declare_double("mu", "TSDF truncation distance in metres", "0.1", 0.005, 1.0, nullptr,
                      SLAMPERF_PARAM_FLOAT);
  host.declare_vector(SLAMPERF_PARAM_DOUBLE_VECTOR, "volume-size", "volume extent x,y,z in metres",
                      "8,8,8", 3, nullptr, true, 0.1, 100.0);
  host.declare_vector(SLAMPERF_PARAM_INT_VECTOR, "volume-resolution",
                      "volume resolution x,y,z in voxels", "256,256,256", 3, "64|128|256|512");
  host.declare_vector(SLAMPERF_PARAM_DOUBLE_VECTOR, "initial-position",
                      "position of the first camera x,y,z as a fraction of volume-size", "0.5,0.5,0.5",
                      3, nullptr, true, -1.0, 2.0);
  host.declare_vector(SLAMPERF_PARAM_INT_VECTOR, "pyramid-levels",
                      "ICP iterations per pyramid level, finest first", "10,5,4", 3, nullptr, true,
                      0, 100);
  host.declare_string("cloud-file", "PLY file name (in the output dir) of the extracted surface",
                      "kfusion-surface.ply");
}

namespace {
template <class T, class V>
std::array<T, 3> three(const V& values, const char* name) {
  if (values.size() != 3)
    throw std::invalid_argument(std::string("parameter '") + name + "' needs 3 values");
  return {static_cast<T>(values[0]), static_cast<T>(values[1]), static_cast<T>(values[2])};
}
}  // namespace

Config read_config(const Host& host) {
  Config c;
  c.compute_size_ratio = static_cast<int>(host.get_int("compute-size-ratio"));
  c.integration_rate = static_cast<int>(host.get_int("integration-rate"));
  c.tracking_rate = static_cast<int>(host.get_int("tracking-rate"));
  c.rendering_rate = static_cast<int>(host.get_int("rendering-rate"));
  c.render = host.get_bool("render");
  c.icp_threshold = host.get_double("icp-threshold");
  c.mu = static_cast<float>(host.get_double("mu"));
  c.volume_size = three<float>(host.get_double_vector("volume-size"), "volume-size");
  c.volume_resolution = three<int>(host.get_int_vector("volume-resolution"), "volume-resolution");
  c.initial_position = three<float>(host.get_double_vector("initial-position"), "initial-position");
  c.pyramid_iterations = three<int>(host.get_int_vector("pyramid-levels"), "pyramid-levels");
  c.cloud_file = host.get_string("cloud-file");
  const int r = c.compute_size_ratio;
  if (r != 1 && r != 2 && r != 4 && r != 8)
    throw std::invalid_argument("parameter 'compute-size-ratio' must be 1, 2, 4 or 8");
  for (int v : c.volume_resolution)
    if (v != 64 && v != 128 && v != 256 && v != 512)
      throw std::invalid_argument("parameter 'volume-resolution' values must be 64, 128, 256 or 512");
  if (c.cloud_file.empty() || c.cloud_file.find('/') != std::string::npos)
    throw std::invalid_argument("parameter 'cloud-file' must be a plain file name");
  return c;
}

}  // namespace slamperf::kfusion
