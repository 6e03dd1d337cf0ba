// `slamperf run -i <directory>`: convert a TUM / EuRoC / ICL-NUIM directory once, into a
// cache file keyed by the directory's content, and run from that container.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "runner/common/error.h"
#include "runner/common/printable.h"
#include "runner/convert/convert_directory.h"
#include "runner/dataset/container.h"
#include "runner/run/file_hash.h"
#include "runner/run/run_session.h"

namespace fs = std::filesystem;

namespace slamperf::run {
namespace {

fs::path cache_dir(const fs::path& output_dir) {
  fs::path user = user_cache_dir();
  return user.empty() ? output_dir / "cache" : user;
}

}  // namespace

fs::path user_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "slamperf";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "slamperf";
  return {};
}

std::string directory_content_key(const fs::path& dir) {
  std::vector<std::string> lines;
  for (const auto& e : fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink)) {
    if (!e.is_regular_file()) continue;
    auto mtime = e.last_write_time().time_since_epoch().count();
    lines.push_back(fs::relative(e.path(), dir).string() + "\t" + std::to_string(e.file_size()) + "\t" +
                    std::to_string(mtime));
  }
  std::sort(lines.begin(), lines.end());
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  return sha256_hex(all.data(), all.size());
}

fs::path resolve_input(const fs::path& input, const fs::path& output_dir, nlohmann::json& provenance) {
  if (!fs::exists(input)) throw UserError("input '" + input.string() + "' does not exist");
  if (!fs::is_directory(input)) return input;
  auto layout = convert::detect_layout(input);
  if (layout == convert::Layout::Unknown)
    throw UserError("input directory '" + input.string() +
                    "' is not a TUM, EuRoC or ICL-NUIM dataset (and not a container file)");
  // The directory's own path is part of the key: the conversion reads it too (TUM's camera
  // comes from the directory name, the metadata records it).
  const std::string content = directory_content_key(input) + "\n" + fs::absolute(input).lexically_normal().string();
  const std::string key = sha256_hex(content.data(), content.size());
  fs::path dir = cache_dir(output_dir);
  fs::create_directories(dir);
  fs::path cached = dir / (std::string(convert::to_string(layout)) + "-" + key.substr(0, 24) + ".spseq");
  bool hit = fs::exists(cached) && dataset::Container::is_container(cached);
  if (!hit) {
    std::fprintf(stderr, "slamperf run: converting %s dataset '%s' into %s (once)\n", convert::to_string(layout),
                 printable(input.string()).c_str(), printable(cached.string()).c_str());
    convert::ConvertOptions options;
    options.metadata["source-directory"] = fs::absolute(input).string();
    convert::convert_directory(input, cached, options);
  }
  provenance = {{"source_directory", fs::absolute(input).string()},
                {"source_layout", convert::to_string(layout)},
                {"source_content_key", key},
                {"cache_file", cached.string()},
                {"cache_hit", hit}};
  return cached;
}

}  // namespace slamperf::run
