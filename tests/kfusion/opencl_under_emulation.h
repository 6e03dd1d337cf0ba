// kfusion-opencl under qemu-user: the cross sysroots have the OpenCL ICD loader but no driver
// (pocl-opencl-icd for the target cannot be installed next to the rest, docs/boards-and-cross.md),
// so the plugin finds no OpenCL platform there. Tests that need a working kfusion-opencl skip
// with the plugin's own message in that case, and only then: on the host, or wherever the plugin
// fails for any other reason, they run (and fail) as before.
#pragma once

#include "tests/kfusion/plugin_harness.h"
#include "tests/kfusion/synthetic_scene.h"

#include "tests/support/test_support.h"

#include <gtest/gtest.h>

#include <string>

namespace slamperf::test {

// Why kfusion-opencl cannot run here, or "" when it can (or when we are not emulated).
inline std::string opencl_missing_under_emulation() {
  if (!running_under_emulation()) return "";
  static const std::string why = [] {
    PluginHarness h("kfusion-opencl");
    if (!h.configure({{"volume-resolution", "64,64,64"}})) return std::string();
    if (h.init({depth_sensor_info(SceneCamera{})})) return std::string();
    for (const std::string& line : h.logs())
      if (line.find("no OpenCL platform") != std::string::npos)
        return "kfusion-opencl cannot run under qemu-user (the target sysroot has no OpenCL driver): " + line;
    return std::string();
  }();
  return why;
}

}  // namespace slamperf::test

// In a test of `plugin`: skips when it is kfusion-opencl and that cannot run under emulation.
#define SLAMPERF_SKIP_OPENCL_UNDER_EMULATION(plugin)                                          \
  do {                                                                                        \
    if (std::string(plugin) == "kfusion-opencl") {                                            \
      const std::string why_ = ::slamperf::test::opencl_missing_under_emulation();            \
      if (!why_.empty()) GTEST_SKIP() << why_;                                                \
    }                                                                                         \
  } while (0)
