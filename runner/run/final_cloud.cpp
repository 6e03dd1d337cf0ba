#include "runner/run/final_cloud.h"

#include <exception>
#include <span>

#include "runner/cloud/ply_writer.h"
#include "runner/run/heap_counters.h"

namespace slamperf::run {

std::filesystem::path estimated_cloud_file(const std::filesystem::path& output_dir, const std::string& alias) {
  return output_dir / (alias + ".ply");
}

FinalCloud save_final_cloud(const slamperf_plugin_descriptor& plugin, void* instance,
                            const std::filesystem::path& file) {
  FinalCloud result;
  slamperf_outputs out{};
  out.struct_size = sizeof out;
  for (int k = 0; k < 4; ++k) out.T_world_body[k * 5] = 1.0;
  out.want_point_cloud = 1;
  bool ok;
  {
    heap::Scope algorithm(false);
    ok = plugin.update_outputs(instance, &out);
  }
  if (!ok) {
    result.error = "update_outputs returned false when asked for the point cloud";
    return result;
  }
  if (!out.points_xyz || out.point_count == 0) return result;
  try {
    cloud::write_ply_vertices(file, std::span<const float>(out.points_xyz, 3 * out.point_count));
    result.points = out.point_count;
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  return result;
}

}  // namespace slamperf::run
