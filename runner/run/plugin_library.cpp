#include "runner/run/plugin_library.h"

#include <dlfcn.h>

#include <iterator>

#include "runner/common/error.h"

namespace slamperf::run {
namespace {

std::string abi_string(slamperf_abi_version v) {
  return std::to_string(v.major) + "." + std::to_string(v.minor);
}

bool valid_plugin_name(const char* name) {
  if (!name || !*name) return false;
  for (const char* c = name; *c; ++c)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-')) return false;
  return true;
}

}  // namespace

std::shared_ptr<PluginLibrary> PluginLibrary::load(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw UserError("plugin '" + path.string() + "' does not exist");
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    throw UserError("cannot load plugin '" + path.string() + "': " + (err ? err : "dlopen failed"));
  }
  dlerror();
  void* sym = dlsym(handle, SLAMPERF_PLUGIN_ENTRY_SYMBOL);
  if (!sym) {
    const char* err = dlerror();
    std::string msg = "plugin '" + path.string() + "' has no entry symbol '" +
                      SLAMPERF_PLUGIN_ENTRY_SYMBOL + "' (" + (err ? err : "null symbol") +
                      "): not a slamperf plugin (export it with SLAMPERF_PLUGIN)";
    dlclose(handle);
    throw UserError(msg);
  }
  auto entry = reinterpret_cast<slamperf_plugin_entry_fn>(sym);
  const slamperf_plugin_descriptor* d = entry();
  auto fail = [&](const std::string& why) {
    dlclose(handle);
    throw UserError("plugin '" + path.string() + "': " + why);
  };
  if (!d) fail("slamperf_plugin_entry() returned NULL");
  // The ABI version is the first field and the only one read before this check.
  const slamperf_abi_version runner{SLAMPERF_ABI_VERSION_MAJOR, SLAMPERF_ABI_VERSION_MINOR};
  if (!slamperf_abi_is_compatible(runner, d->abi))
    fail("built for plugin ABI " + abi_string(d->abi) + ", this runner supports ABI " +
         abi_string(runner) + " (same major, minor <= " + std::to_string(runner.minor) +
         "); rebuild the plugin against this SDK");
  if (d->struct_size < sizeof(slamperf_plugin_descriptor))
    fail("descriptor struct_size " + std::to_string(d->struct_size) + " is smaller than " +
         std::to_string(sizeof(slamperf_plugin_descriptor)));
  if (!valid_plugin_name(d->name)) fail("descriptor name is missing or not [a-z0-9-]+");
  if (!d->configure || !d->init || !d->update_frame || !d->process_once || !d->update_outputs ||
      !d->clean)
    fail("descriptor lacks one of the six lifecycle functions");
  if (d->sensor_set_count == 0 || !d->sensor_sets) fail("descriptor declares no sensor set");
  return std::shared_ptr<PluginLibrary>(new PluginLibrary(path, handle, d));
}

PluginLibrary::~PluginLibrary() {
  // Plugins may leave threads or atexit handlers behind; unloading them is not worth the risk.
  (void)handle_;
}

std::vector<uint32_t> PluginLibrary::sensor_sets() const {
  return {descriptor_->sensor_sets, descriptor_->sensor_sets + descriptor_->sensor_set_count};
}

std::vector<std::string> sensor_set_names(uint32_t set) {
  static const char* names[] = {"rgb", "grey", "depth", "imu", "gt-trajectory", "gt-pointcloud", "accelerometer"};
  static_assert(std::size(names) == SLAMPERF_SENSOR_TYPE_COUNT);
  std::vector<std::string> out;
  for (uint32_t t = 0; t < SLAMPERF_SENSOR_TYPE_COUNT; ++t)
    if (set & SLAMPERF_SENSOR_BIT(t)) out.push_back(names[t]);
  if (set & SLAMPERF_SENSOR_BIT_STEREO) out.push_back("stereo");
  return out;
}

std::string sensor_set_to_string(uint32_t set) {
  std::string s;
  for (const auto& n : sensor_set_names(set)) s += (s.empty() ? "" : "+") + n;
  return s.empty() ? "none" : s;
}

}  // namespace slamperf::run
