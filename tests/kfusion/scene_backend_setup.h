// A KinectFusion back-end set up for a synthetic scene's camera at full resolution: what the
// kernel-level tests and the benchmark construct back-ends from.
#pragma once

#include "backend.h"
#include "tests/kfusion/synthetic_scene.h"

namespace slamperf::test {

inline kfusion::BackendSetup backend_setup_for(const SceneCamera& c, const kfusion::VolumeShape& volume,
                                               float mu = 0.1f) {
  kfusion::BackendSetup setup;
  setup.input = {c.width, c.height};
  setup.ratio = 1;
  setup.compute = setup.input;
  setup.k[0] = {static_cast<float>(c.fx), static_cast<float>(c.fy), static_cast<float>(c.cx), static_cast<float>(c.cy)};
  for (int l = 1; l < kfusion::kPyramidLevels; ++l) setup.k[l] = setup.k[l - 1].half();
  setup.volume = volume;
  setup.mu = mu;
  return setup;
}

}  // namespace slamperf::test
