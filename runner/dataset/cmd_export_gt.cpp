// `slamperf export-gt <file> [-o traj.tum] [--cloud model.ply]`: the ground-truth trajectory
// as TUM text, "t tx ty tz qx qy qz qw", t in seconds with exactly 9 decimals (from the int64
// ns, no floating point), pose values in the shortest form that reads back to the same double;
// the ground-truth point cloud as binary PLY (for `slamperf eval-cloud --ref`).
#include <boost/program_options.hpp>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "runner/cli/command_registry.h"
#include "runner/cloud/ply_writer.h"
#include "runner/common/error.h"
#include "runner/common/output_guard.h"
#include "runner/common/printable.h"
#include "runner/dataset/container.h"
#include "runner/dataset/tum_time.h"

namespace po = boost::program_options;

namespace slamperf::dataset {
namespace {

void append_double(std::string& line, double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  SLAMPERF_CHECK(ec == std::errc());
  line += ' ';
  line.append(buf, end);
}

void write_trajectory(const Container& c, const SensorDesc& gt, const std::string& file, const std::string& output) {
  const auto poses = c.ground_truth();
  // Escaped: a newline in the sensor name or the path would end the comment line.
  std::string text = "# ground truth '" + printable(gt.name) + "' of " + printable(file) +
                     "\n# timestamp tx ty tz qx qy qz qw\n";
  for (const auto& [t_ns, p] : poses) {
    std::string line = format_tum_seconds(t_ns);
    for (double v : p.t) append_double(line, v);
    for (double v : p.q) append_double(line, v);
    text += line;
    text += '\n';
  }
  std::FILE* f = std::fopen(output.c_str(), "w");
  if (!f) throw UserError(output + ": cannot create: " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw UserError(output + ": write failed: " + std::strerror(errno));
  std::printf("%s: %zu poses of '%s' written to %s\n", printable(file).c_str(), poses.size(),
              printable(gt.name).c_str(), printable(output).c_str());
}

int run_export_gt(cli::Invocation& command) {
  command.usage("<file> [-o <traj.tum>] [--cloud <model.ply>]");
  std::string file, output, cloud_file;
  command.add_options()("output,o", po::value(&output), "TUM trajectory to write")(
      "cloud", po::value(&cloud_file), "PLY file to write the ground-truth point cloud to");
  command.positional("file", po::value(&file)->required(), "container file");
  if (!command.parse()) return 0;
  if (output.empty() && cloud_file.empty())
    throw UsageError("nothing to export: give --output/-o <traj.tum> and/or --cloud <model.ply>");

  const std::filesystem::path input = file;
  if (!output.empty()) refuse_output_over_inputs(output, std::span(&input, 1));
  if (!cloud_file.empty()) refuse_output_over_inputs(cloud_file, std::span(&input, 1));
  const Container c = Container::open(file);
  const SensorDesc* gt = c.find_sensor(SensorType::GtTrajectory);
  if (!output.empty() && !gt) throw UserError(file + ": no ground-truth trajectory in this container");
  const SensorDesc* gt_cloud = c.find_sensor(SensorType::GtPointCloud);
  if (!cloud_file.empty() && !gt_cloud) throw UserError(file + ": no ground-truth point cloud in this container");
  if (!output.empty()) write_trajectory(c, *gt, file, output);
  if (!cloud_file.empty()) {
    const std::vector<float> xyz = c.ground_truth_points();
    cloud::write_ply_vertices(cloud_file, xyz);
    std::printf("%s: %zu points of '%s' written to %s\n", printable(file).c_str(), xyz.size() / 3,
                printable(gt_cloud->name).c_str(), printable(cloud_file).c_str());
  }
  return 0;
}

}  // namespace
}  // namespace slamperf::dataset

SLAMPERF_COMMAND("export-gt", "write a container's ground truth: trajectory as TUM text, point cloud as PLY",
                 slamperf::dataset::run_export_gt);
