// A minimal host for driving a slamperf plugin through its C ABI (dlopen + descriptor), so the
// KinectFusion plugins are tested exactly as the runner loads them: parameters, phases, GPU
// memory, logs and the output directory are provided here.
#pragma once

#include <slamperf/plugin.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace slamperf::test {

struct DeclaredParam {
  slamperf_param_type type;
  std::string default_value;
  std::string choices;
  uint32_t vector_length = 0;
};

struct PhaseTotal {
  std::string name;
  int64_t total_ns = 0;
  int64_t count = 0;
  int64_t started_ns = -1;
};

class PluginHarness {
 public:
  // Loads <SLAMPERF_PLUGIN_PATH>/lib<name>.so; throws std::runtime_error with dlerror().
  explicit PluginHarness(const std::string& plugin_name);
  ~PluginHarness();
  PluginHarness(const PluginHarness&) = delete;
  PluginHarness& operator=(const PluginHarness&) = delete;

  const slamperf_plugin_descriptor& descriptor() const { return *descriptor_; }

  // configure: the plugin declares its parameters; `values` then override defaults
  // (throws on a name that was not declared).
  bool configure(const std::map<std::string, std::string>& values);
  bool init(const std::vector<slamperf_sensor_info>& sensors);
  // update_frame; when it returns true also process_once + update_outputs.
  bool feed(const slamperf_frame& frame, bool want_point_cloud = false);

  const slamperf_outputs& outputs() const { return outputs_; }
  const std::map<std::string, DeclaredParam>& params() const { return declared_; }
  const std::vector<PhaseTotal>& phases() const { return phases_; }
  int64_t gpu_memory_bytes() const { return gpu_memory_; }
  int64_t gpu_memory_peak_bytes() const { return gpu_memory_peak_; }
  const std::vector<std::string>& logs() const { return logs_; }
  int64_t process_ns() const { return process_ns_; }  // sum of timed windows
  void set_output_dir(const std::filesystem::path& dir) { output_dir_ = dir.string(); }

 private:
  static PluginHarness* self(const slamperf_host* h);
  static bool declare_param(const slamperf_host*, const slamperf_param_decl*);
  static bool get_bool(const slamperf_host*, const char*, bool*);
  static bool get_int(const slamperf_host*, const char*, int64_t*);
  static bool get_double(const slamperf_host*, const char*, double*);
  static const char* get_string(const slamperf_host*, const char*);
  static int64_t get_int_vector(const slamperf_host*, const char*, int64_t*, size_t);
  static int64_t get_double_vector(const slamperf_host*, const char*, double*, size_t);
  static void log(const slamperf_host*, uint32_t, const char*);
  static int32_t add_phase(const slamperf_host*, const char*);
  static void phase_begin(const slamperf_host*, int32_t);
  static void phase_end(const slamperf_host*, int32_t);
  static void gpu_memory(const slamperf_host*, int64_t);
  static const char* output_dir(const slamperf_host*);

  const std::string* value_of(const char* name, slamperf_param_type type) const;
  std::vector<std::string> elements_of(const char* name, slamperf_param_type type) const;

  void* library_ = nullptr;
  const slamperf_plugin_descriptor* descriptor_ = nullptr;
  slamperf_host host_{};
  void* instance_ = nullptr;
  std::map<std::string, DeclaredParam> declared_;
  std::map<std::string, std::string> values_;
  std::vector<PhaseTotal> phases_;
  std::vector<std::string> logs_;
  int64_t gpu_memory_ = 0, gpu_memory_peak_ = 0, process_ns_ = 0;
  std::string output_dir_;
  std::vector<slamperf_sensor_info> sensors_;
  slamperf_outputs outputs_{};
};

int64_t monotonic_ns();

}  // namespace slamperf::test
