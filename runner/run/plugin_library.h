// Loading one plugin shared library: dlopen, the one entry symbol, the ABI check before any
// other descriptor field, then a sanity check of the descriptor. Every failure is a UserError
// naming the plugin path (with dlerror() and both ABI versions where they apply).
#pragma once

#include <slamperf/plugin.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace slamperf::run {

class PluginLibrary {
 public:
  static std::shared_ptr<PluginLibrary> load(const std::filesystem::path& path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const slamperf_plugin_descriptor& descriptor() const { return *descriptor_; }
  std::string name() const { return descriptor_->name; }
  std::vector<uint32_t> sensor_sets() const;

 private:
  PluginLibrary(std::filesystem::path path, void* handle, const slamperf_plugin_descriptor* d)
      : path_(std::move(path)), handle_(handle), descriptor_(d) {}
  std::filesystem::path path_;
  void* handle_;
  const slamperf_plugin_descriptor* descriptor_;
};

// "rgb+depth", "grey+stereo+imu", ...
std::string sensor_set_to_string(uint32_t set);
std::vector<std::string> sensor_set_names(uint32_t set);

}  // namespace slamperf::run
