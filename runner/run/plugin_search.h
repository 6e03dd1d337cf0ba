// Where `slamperf run -a <name>` finds plugins: $SLAMPERF_PLUGIN_PATH (colon-separated, an
// explicit override), then the build tree (<build>/plugins next to <build>/bin/slamperf),
// then the install tree (<prefix>/<libdir>/slamperf/plugins). A name with a '/' or ending
// in ".so" is a path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace slamperf::run {

std::vector<std::filesystem::path> plugin_search_path();
// The plugin file for `name_or_path`; throws UserError listing the directories searched.
std::filesystem::path find_plugin(const std::string& name_or_path);
// Every lib*.so in the search path, first occurrence of a file name wins.
std::vector<std::filesystem::path> all_plugin_files();

}  // namespace slamperf::run
