#include "tests/run/run_test_data.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "runner/generate/generator.h"
#include "tests/support/summary_json.h"
#include "tests/support/test_support.h"

namespace fs = std::filesystem;

namespace slamperf::test {
namespace {

// Made once per test binary, removed at exit.
fs::path generate_small(const std::string& name, int64_t frames, int width, int height, bool stereo) {
  const fs::path out = ProcessFile::path_for(name, ".spseq");
  generate::GeneratorOptions options;
  options.frames = frames;
  options.width = width;
  options.height = height;
  options.fx = options.fy = width * 50.0 / 64.0;
  options.cx = (width - 1) / 2.0;
  options.cy = (height - 1) / 2.0;
  options.gt_points = 500;
  options.stereo = stereo;
  options.compression = "none";
  options.threads = 1;
  generate::generate_sequence(options, out);
  return out;
}

}  // namespace

const fs::path& rgbd_sequence() {
  static ProcessFile file;
  if (file.path.empty()) file.path = generate_small("run-rgbd", 12, 64, 48, false);
  return file.path;
}

const fs::path& long_rgbd_sequence() {
  static ProcessFile file;
  if (file.path.empty()) file.path = generate_small("run-rgbd-long", 150, 32, 24, false);
  return file.path;
}

const fs::path& stereo_sequence() {
  static ProcessFile file;
  if (file.path.empty()) file.path = generate_small("run-stereo", 12, 64, 48, true);
  return file.path;
}

fs::path test_plugin(const std::string& name) {
  const char* dir = std::getenv("SLAMPERF_PLUGIN_PATH");
  return fs::path(dir ? dir : ".") / ("lib" + name + ".so");
}

CommandResult run_on(const fs::path& input, const TempDir& out, const std::string& args) {
  return run_slamperf("run -i '" + input.string() + "' -o '" + out.path().string() + "' " + args);
}

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(read_file(path)); }

int FrameTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::vector<std::string> parse_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"' && (quoted || cells.back().empty())) {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) throw std::runtime_error(where + ": unterminated quote");
  return cells;
}

}  // namespace

FrameTable read_frames(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  FrameTable table;
  std::string line;
  for (size_t line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    const std::string where = path.string() + ":" + std::to_string(line_no);
    auto cells = parse_csv_line(line, where);
    if (table.header.empty()) {
      table.header = std::move(cells);
    } else if (cells.size() != table.header.size()) {
      throw std::runtime_error(where + ": " + std::to_string(cells.size()) + " cells, header has " +
                               std::to_string(table.header.size()));
    } else {
      table.rows.push_back(std::move(cells));
    }
  }
  return table;
}

size_t rows_of(const FrameTable& table, const std::string& alias) {
  int col = table.column("algorithm");
  size_t n = 0;
  for (const auto& row : table.rows) n += row[static_cast<size_t>(col)] == alias ? 1 : 0;
  return n;
}

size_t wait_for_rows(const fs::path& dir, size_t rows) {
  size_t have = 0;
  for (int i = 0; i < 1000 && have < rows; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (fs::exists(dir / "frames.csv")) {
      std::string csv = read_file(dir / "frames.csv");
      have = static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n'));
      have = have > 0 ? have - 1 : 0;
    }
  }
  return have;
}

nlohmann::json algorithm_block(const nlohmann::json& summary, const std::string& alias) {
  const nlohmann::json* block = summary_algorithm(summary, alias);
  return block ? *block : nlohmann::json(nullptr);
}

}  // namespace slamperf::test
