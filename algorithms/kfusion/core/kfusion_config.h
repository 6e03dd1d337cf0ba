// KinectFusion's tunable parameters, with SLAMBench2's names, defaults and design-space
// choices, declared once for both back-ends.
#pragma once

#include <slamperf/plugin.hpp>

#include <array>
#include <string>

namespace slamperf::kfusion {

struct Config {
  int compute_size_ratio = 1;                 // input subsampling: 1, 2, 4 or 8
  int integration_rate = 2;                   // integrate every n-th frame
  int tracking_rate = 1;                      // track every n-th frame
  int rendering_rate = 4;                     // render every n-th frame (when render is on)
  bool render = false;                        // produce the shaded debug image
  double icp_threshold = 1e-5;                // early exit of an ICP level on |xi|
  float mu = 0.1f;                            // TSDF truncation, metres
  std::array<float, 3> volume_size{8, 8, 8};  // metres
  std::array<int, 3> volume_resolution{256, 256, 256};
  // First camera position as a fraction of volume_size (SLAMBench's -p), so it stays inside
  // the volume whatever its size. The centre by default: slamperf's generated room surrounds
  // its camera, which at SLAMBench's 0.5,0.5,0 (the z = 0 face) would leave most of the room
  // outside the volume.
  std::array<float, 3> initial_position{0.5f, 0.5f, 0.5f};
  std::array<int, 3> pyramid_iterations{10, 5, 4};  // index 0 = finest level
  std::string cloud_file = "kfusion-surface.ply";   // written to the output dir on request
};

// Declares every parameter (the plugin's configure call).
void declare_parameters(const Host& host);
// Reads them back after the user's values were applied (init); throws std::invalid_argument
// naming the parameter when a value is outside what the method can run with.
Config read_config(const Host& host);

}  // namespace slamperf::kfusion
