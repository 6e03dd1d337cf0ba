#include "tests/kfusion/plugin_harness.h"

#include <dlfcn.h>

#include <cstdlib>
#include <ctime>
#include <sstream>
#include <stdexcept>

namespace slamperf::test {

int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

PluginHarness::PluginHarness(const std::string& plugin_name) {
  const char* dir = std::getenv("SLAMPERF_PLUGIN_PATH");
  const std::filesystem::path file =
      std::filesystem::path(dir ? dir : ".") / ("lib" + plugin_name + ".so");
  library_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library_) throw std::runtime_error(std::string("cannot load plugin: ") + dlerror());
  auto entry = reinterpret_cast<slamperf_plugin_entry_fn>(dlsym(library_, SLAMPERF_PLUGIN_ENTRY_SYMBOL));
  if (!entry) throw std::runtime_error(file.string() + " has no " SLAMPERF_PLUGIN_ENTRY_SYMBOL);
  descriptor_ = entry();
  if (!slamperf_abi_is_compatible({SLAMPERF_ABI_VERSION_MAJOR, SLAMPERF_ABI_VERSION_MINOR}, descriptor_->abi))
    throw std::runtime_error(file.string() + ": incompatible ABI");
  host_.struct_size = sizeof(host_);
  host_.abi = {SLAMPERF_ABI_VERSION_MAJOR, SLAMPERF_ABI_VERSION_MINOR};
  host_.host_data = this;
  host_.declare_param = &PluginHarness::declare_param;
  host_.get_bool = &PluginHarness::get_bool;
  host_.get_int = &PluginHarness::get_int;
  host_.get_double = &PluginHarness::get_double;
  host_.get_string = &PluginHarness::get_string;
  host_.get_int_vector = &PluginHarness::get_int_vector;
  host_.get_double_vector = &PluginHarness::get_double_vector;
  host_.log = &PluginHarness::log;
  host_.add_phase = &PluginHarness::add_phase;
  host_.phase_begin = &PluginHarness::phase_begin;
  host_.phase_end = &PluginHarness::phase_end;
  host_.gpu_memory = &PluginHarness::gpu_memory;
  host_.output_dir = &PluginHarness::output_dir;
}

PluginHarness::~PluginHarness() {
  if (instance_) descriptor_->clean(instance_);
  if (library_) dlclose(library_);
}

bool PluginHarness::configure(const std::map<std::string, std::string>& values) {
  instance_ = descriptor_->configure(&host_);
  if (!instance_) return false;
  for (const auto& [name, value] : values) {
    if (!declared_.count(name)) throw std::runtime_error("plugin has no parameter '" + name + "'");
    values_[name] = value;
  }
  return true;
}

bool PluginHarness::init(const std::vector<slamperf_sensor_info>& sensors) {
  sensors_ = sensors;
  return descriptor_->init(instance_, sensors_.data(), static_cast<uint32_t>(sensors_.size()));
}

bool PluginHarness::feed(const slamperf_frame& frame, bool want_point_cloud) {
  if (!descriptor_->update_frame(instance_, &frame)) return false;
  outputs_ = slamperf_outputs{};
  outputs_.struct_size = sizeof(outputs_);
  outputs_.timestamp_ns = frame.timestamp_ns;
  for (int i = 0; i < 16; ++i) outputs_.T_world_body[i] = (i % 5 == 0) ? 1 : 0;
  outputs_.want_point_cloud = want_point_cloud ? 1 : 0;
  const int64_t t0 = monotonic_ns();
  const bool ok = descriptor_->process_once(instance_) && descriptor_->update_outputs(instance_, &outputs_);
  process_ns_ += monotonic_ns() - t0;
  if (!ok) throw std::runtime_error("plugin failed: " + (logs_.empty() ? std::string("?") : logs_.back()));
  return true;
}

PluginHarness* PluginHarness::self(const slamperf_host* h) { return static_cast<PluginHarness*>(h->host_data); }

bool PluginHarness::declare_param(const slamperf_host* h, const slamperf_param_decl* d) {
  auto* s = self(h);
  if (!d->name || s->declared_.count(d->name)) return false;
  s->declared_[d->name] = {static_cast<slamperf_param_type>(d->type), d->default_value ? d->default_value : "",
                           d->choices ? d->choices : "", d->vector_length};
  return true;
}

const std::string* PluginHarness::value_of(const char* name, slamperf_param_type type) const {
  auto it = declared_.find(name);
  if (it == declared_.end() || it->second.type != type) return nullptr;
  auto v = values_.find(name);
  return v != values_.end() ? &v->second : &it->second.default_value;
}

std::vector<std::string> PluginHarness::elements_of(const char* name, slamperf_param_type type) const {
  std::vector<std::string> out;
  const std::string* v = value_of(name, type);
  if (!v) return out;
  std::stringstream ss(*v);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  const uint32_t n = declared_.at(name).vector_length;
  if (out.size() == 1 && n > 1) out.assign(n, out[0]);
  return out;
}

bool PluginHarness::get_bool(const slamperf_host* h, const char* n, bool* out) {
  const std::string* v = self(h)->value_of(n, SLAMPERF_PARAM_BOOL);
  if (!v) return false;
  *out = *v == "true" || *v == "1";
  return true;
}
bool PluginHarness::get_int(const slamperf_host* h, const char* n, int64_t* out) {
  const std::string* v = self(h)->value_of(n, SLAMPERF_PARAM_INT);
  if (!v) return false;
  *out = std::stoll(*v);
  return true;
}
bool PluginHarness::get_double(const slamperf_host* h, const char* n, double* out) {
  const std::string* v = self(h)->value_of(n, SLAMPERF_PARAM_DOUBLE);
  if (!v) v = self(h)->value_of(n, SLAMPERF_PARAM_FLOAT);
  if (!v) return false;
  *out = std::stod(*v);
  return true;
}
const char* PluginHarness::get_string(const slamperf_host* h, const char* n) {
  const std::string* v = self(h)->value_of(n, SLAMPERF_PARAM_STRING);
  return v ? v->c_str() : nullptr;
}
int64_t PluginHarness::get_int_vector(const slamperf_host* h, const char* n, int64_t* out, size_t cap) {
  if (!self(h)->value_of(n, SLAMPERF_PARAM_INT_VECTOR)) return -1;
  auto e = self(h)->elements_of(n, SLAMPERF_PARAM_INT_VECTOR);
  for (size_t i = 0; i < e.size() && i < cap; ++i) out[i] = std::stoll(e[i]);
  return static_cast<int64_t>(e.size());
}
int64_t PluginHarness::get_double_vector(const slamperf_host* h, const char* n, double* out, size_t cap) {
  if (!self(h)->value_of(n, SLAMPERF_PARAM_DOUBLE_VECTOR)) return -1;
  auto e = self(h)->elements_of(n, SLAMPERF_PARAM_DOUBLE_VECTOR);
  for (size_t i = 0; i < e.size() && i < cap; ++i) out[i] = std::stod(e[i]);
  return static_cast<int64_t>(e.size());
}
void PluginHarness::log(const slamperf_host* h, uint32_t level, const char* msg) {
  self(h)->logs_.push_back("[" + std::to_string(level) + "] " + msg);
}
int32_t PluginHarness::add_phase(const slamperf_host* h, const char* name) {
  auto* s = self(h);
  s->phases_.push_back({name, 0, 0, -1});
  return static_cast<int32_t>(s->phases_.size() - 1);
}
void PluginHarness::phase_begin(const slamperf_host* h, int32_t id) {
  self(h)->phases_.at(static_cast<size_t>(id)).started_ns = monotonic_ns();
}
void PluginHarness::phase_end(const slamperf_host* h, int32_t id) {
  PhaseTotal& p = self(h)->phases_.at(static_cast<size_t>(id));
  if (p.started_ns < 0) throw std::logic_error("phase_end without phase_begin: " + p.name);
  p.total_ns += monotonic_ns() - p.started_ns;
  p.count += 1;
  p.started_ns = -1;
}
void PluginHarness::gpu_memory(const slamperf_host* h, int64_t delta) {
  auto* s = self(h);
  s->gpu_memory_ += delta;
  if (s->gpu_memory_ > s->gpu_memory_peak_) s->gpu_memory_peak_ = s->gpu_memory_;
}
const char* PluginHarness::output_dir(const slamperf_host* h) { return self(h)->output_dir_.c_str(); }

}  // namespace slamperf::test
