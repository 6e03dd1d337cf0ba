#include "tests/explore/explore_test_data.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "runner/explore/trials_table.h"

namespace fs = std::filesystem;

namespace slamperf::test {
namespace {

// Made once per test binary with `slamperf generate` (removed at exit).
fs::path generate(const std::string& name, int gt_points) {
  const fs::path out = ProcessFile::path_for(name, ".spseq");
  auto r = run_slamperf("generate -o '" + out.string() + "' --frames 600 --size 32x24 --compression none --threads 1 "
                        "--gt-points " + std::to_string(gt_points));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

}  // namespace

const fs::path& explore_sequence() {
  static ProcessFile file;
  if (file.path.empty()) file.path = generate("explore", 300);
  return file.path;
}

const fs::path& explore_sequence_without_cloud() {
  static ProcessFile file;
  if (file.path.empty()) file.path = generate("explore-nocloud", 0);
  return file.path;
}

std::string explore_args(const fs::path& dir, const std::string& args) {
  const char* plugins = std::getenv("SLAMPERF_PLUGIN_PATH");
  const fs::path plugin = fs::path(plugins ? plugins : ".") / "libtest-tradeoff.so";
  return "explore -i '" + explore_sequence().string() + "' -a '" + plugin.string() + "' -o '" + dir.string() + "' " +
         args + (args.find(" -- ") == std::string::npos ? " -- --frames 12" : "");
}

CommandResult explore(const fs::path& dir, const std::string& args) { return run_slamperf(explore_args(dir, args)); }

std::vector<std::vector<std::string>> read_trials(const fs::path& dir) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(read_file(dir / "trials.csv"));
  std::string line;
  while (std::getline(in, line)) rows.push_back(explore::split_csv_line(line, "trials.csv"));
  return rows;
}

std::string field(const std::vector<std::vector<std::string>>& table, size_t row, const std::string& name) {
  const auto& header = table.at(0);
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return "<no column " + name + ">";
  return table.at(row).at(static_cast<size_t>(it - header.begin()));
}

}  // namespace slamperf::test
