// The plugin's map at the end of a run: one more update_outputs call after the last frame,
// untimed, with want_point_cloud set; the points returned are written to `<alias>.ply` in the
// result directory for the reconstruction error (run_reconstruction.h, `slamperf eval-cloud`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <slamperf/plugin.h>

namespace slamperf::run {

// `<output_dir>/<alias>.ply`.
std::filesystem::path estimated_cloud_file(const std::filesystem::path& output_dir, const std::string& alias);

struct FinalCloud {
  uint64_t points = 0;  // 0: the plugin returned no cloud (and no file is left behind)
  std::string error;    // why there is none, when update_outputs failed or the file could not be written
};

// Calls update_outputs(instance) once with want_point_cloud = 1 and writes the cloud to `file`.
// Failures are returned, never thrown: the frames measured stay valid without a cloud.
FinalCloud save_final_cloud(const slamperf_plugin_descriptor& plugin, void* instance,
                            const std::filesystem::path& file);

}  // namespace slamperf::run
