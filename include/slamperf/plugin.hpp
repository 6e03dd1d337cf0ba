// Header-only C++ helper for writing a slamperf plugin as a class.
//
//   class MyAlgo : public slamperf::Algorithm {
//    public:
//     explicit MyAlgo(slamperf::Host host) : Algorithm(host) {
//       host.declare_int("iterations", "ICP iterations", 10, 1, 100);
//     }
//     bool init(std::span<const slamperf_sensor_info> sensors) override;
//     bool update_frame(const slamperf_frame& frame) override;
//     bool process_once() override;
//     bool update_outputs(slamperf_outputs& out) override;
//   };
//   SLAMPERF_PLUGIN(MyAlgo, "my-algo", "1.0", "What it does",
//                   SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB) | SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH))
//
// Exceptions never cross the C boundary: they are logged through the host and turned into a
// failure return.
#ifndef SLAMPERF_PLUGIN_HPP
#define SLAMPERF_PLUGIN_HPP

#include <slamperf/plugin.h>

#include <cstring>
#include <exception>
#include <stdexcept>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace slamperf {

// Thin, copyable view of the host services.
class Host {
 public:
  explicit Host(const slamperf_host* host) : host_(host) {}
  const slamperf_host* raw() const { return host_; }

  // --- parameter declaration (constructor = configure) ---
  bool declare(const slamperf_param_decl& decl) const { return host_->declare_param(host_, &decl); }
  bool declare_bool(const char* name, const char* description, bool def) const {
    return declare(make(SLAMPERF_PARAM_BOOL, name, description, def ? "true" : "false"));
  }
  bool declare_int(const char* name, const char* description, long long def, double min,
                   double max, const char* choices = nullptr) const {
    std::string d = std::to_string(def);
    slamperf_param_decl p = make(SLAMPERF_PARAM_INT, name, description, d.c_str(), choices);
    p.has_range = 1;
    p.min = min;
    p.max = max;
    return declare(p);
  }
  bool declare_double(const char* name, const char* description, const char* def, double min,
                      double max, const char* choices = nullptr,
                      slamperf_param_type type = SLAMPERF_PARAM_DOUBLE) const {
    slamperf_param_decl p = make(type, name, description, def, choices);
    p.has_range = 1;
    p.min = min;
    p.max = max;
    return declare(p);
  }
  bool declare_string(const char* name, const char* description, const char* def,
                      const char* choices = nullptr) const {
    return declare(make(SLAMPERF_PARAM_STRING, name, description, def, choices));
  }
  bool declare_vector(slamperf_param_type type, const char* name, const char* description,
                      const char* def, uint32_t length, const char* choices = nullptr,
                      bool has_range = false, double min = 0, double max = 0) const {
    slamperf_param_decl p = make(type, name, description, def, choices);
    p.vector_length = length;
    p.has_range = has_range ? 1u : 0u;
    p.min = min;
    p.max = max;
    return declare(p);
  }

  // --- parameter values (init and later); throw on a name the plugin never declared ---
  bool get_bool(const char* name) const {
    bool v = false;
    if (!host_->get_bool(host_, name, &v)) throw_unknown(name);
    return v;
  }
  long long get_int(const char* name) const {
    int64_t v = 0;
    if (!host_->get_int(host_, name, &v)) throw_unknown(name);
    return static_cast<long long>(v);
  }
  double get_double(const char* name) const {
    double v = 0;
    if (!host_->get_double(host_, name, &v)) throw_unknown(name);
    return v;
  }
  std::string get_string(const char* name) const {
    const char* s = host_->get_string(host_, name);
    if (!s) throw_unknown(name);
    return s;
  }
  std::vector<long long> get_int_vector(const char* name) const {
    int64_t n = host_->get_int_vector(host_, name, nullptr, 0);
    if (n < 0) throw_unknown(name);
    std::vector<int64_t> v(static_cast<size_t>(n));
    host_->get_int_vector(host_, name, v.data(), v.size());
    return {v.begin(), v.end()};
  }
  std::vector<double> get_double_vector(const char* name) const {
    int64_t n = host_->get_double_vector(host_, name, nullptr, 0);
    if (n < 0) throw_unknown(name);
    std::vector<double> v(static_cast<size_t>(n));
    host_->get_double_vector(host_, name, v.data(), v.size());
    return v;
  }

  // --- services ---
  void log(slamperf_log_level level, const std::string& msg) const {
    host_->log(host_, level, msg.c_str());
  }
  int32_t add_phase(const char* name) const { return host_->add_phase(host_, name); }
  void phase_begin(int32_t phase) const { host_->phase_begin(host_, phase); }
  void phase_end(int32_t phase) const { host_->phase_end(host_, phase); }
  // Concurrent phases (ABI 1.2); -1 / no-op on an older host. See ConcurrentPhase.
  int32_t concurrent_phase_begin(int32_t phase) const {
    return SLAMPERF_HOST_HAS(host_, concurrent_phase_begin) ? host_->concurrent_phase_begin(host_, phase) : -1;
  }
  void concurrent_phase_end(int32_t ticket) const {
    if (SLAMPERF_HOST_HAS(host_, concurrent_phase_end)) host_->concurrent_phase_end(host_, ticket);
  }
  void concurrent_phase_start(int32_t ticket) const {
    if (SLAMPERF_HOST_HAS(host_, concurrent_phase_start)) host_->concurrent_phase_start(host_, ticket);
  }
  void gpu_memory(int64_t delta_bytes) const { host_->gpu_memory(host_, delta_bytes); }
  std::string output_dir() const { return host_->output_dir(host_); }

 private:
  static slamperf_param_decl make(slamperf_param_type type, const char* name,
                                  const char* description, const char* def,
                                  const char* choices = nullptr) {
    slamperf_param_decl p{};
    p.struct_size = sizeof(p);
    p.type = type;
    p.name = name;
    p.description = description;
    p.default_value = def;
    p.choices = choices;
    return p;
  }
  [[noreturn]] static void throw_unknown(const char* name) {
    throw std::invalid_argument(std::string("parameter '") + name + "' was not declared");
  }
  const slamperf_host* host_;
};

// RAII phase timer: ScopedPhase p(host, phase_id);
class ScopedPhase {
 public:
  ScopedPhase(const Host& host, int32_t phase) : host_(host), phase_(phase) {
    host_.phase_begin(phase_);
  }
  ~ScopedPhase() { host_.phase_end(phase_); }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  const Host& host_;
  int32_t phase_;
};

// Work of a phase that starts in process_once and ends on another thread (ABI 1.2): created
// on the runner thread, moved along with the work, ended there with end() (or by the
// destructor). Its time counts for the frame it was created in: from creation, or from
// start() when the worker calls it on taking the work from its queue.
//   jobs.push({keyframe, slamperf::ConcurrentPhase(host(), mapping_phase_)});   // process_once
//   job.phase.start(); map(job.keyframe); job.phase.end();                      // mapping thread
class ConcurrentPhase {
 public:
  ConcurrentPhase() = default;
  ConcurrentPhase(const Host& host, int32_t phase)
      : host_(host.raw()), ticket_(host.concurrent_phase_begin(phase)) {}
  ConcurrentPhase(ConcurrentPhase&& other) noexcept : host_(other.host_), ticket_(other.ticket_) {
    other.ticket_ = -1;
  }
  ConcurrentPhase& operator=(ConcurrentPhase&& other) noexcept {
    if (this != &other) {
      end();
      host_ = other.host_;
      ticket_ = other.ticket_;
      other.ticket_ = -1;
    }
    return *this;
  }
  ConcurrentPhase(const ConcurrentPhase&) = delete;
  ConcurrentPhase& operator=(const ConcurrentPhase&) = delete;
  ~ConcurrentPhase() { end(); }

  // The work really starts now: the time before is not counted. Any thread, before end().
  void start() const {
    if (ticket_ >= 0) Host(host_).concurrent_phase_start(ticket_);
  }
  // Ends the work; later calls do nothing. Any thread, lock-free.
  void end() {
    if (ticket_ >= 0) Host(host_).concurrent_phase_end(ticket_);
    ticket_ = -1;
  }
  // False when the host gave no ticket (unknown phase, table full, older host).
  bool open() const { return ticket_ >= 0; }

 private:
  const slamperf_host* host_ = nullptr;
  int32_t ticket_ = -1;
};

// Base class of a C++ plugin. The constructor is the `configure` call.
class Algorithm {
 public:
  explicit Algorithm(Host host) : host_(host) {}
  virtual ~Algorithm() = default;
  virtual bool init(std::span<const slamperf_sensor_info> sensors) = 0;
  virtual bool update_frame(const slamperf_frame& frame) = 0;
  virtual bool process_once() = 0;
  virtual bool update_outputs(slamperf_outputs& outputs) = 0;

 protected:
  const Host& host() const { return host_; }

 private:
  Host host_;
};

namespace detail {
inline void report(const slamperf_host* host, const char* where, const char* what) {
  std::string msg = std::string(where) + ": " + what;
  host->log(host, SLAMPERF_LOG_ERROR, msg.c_str());
}

template <class Algo>
struct Adapter {
  struct Instance {
    const slamperf_host* host;
    Algo algo;
  };
  static void* configure(const slamperf_host* host) {
    try {
      return new Instance{host, Algo(Host(host))};
    } catch (const std::exception& e) {
      report(host, "configure", e.what());
    } catch (...) {
      report(host, "configure", "unknown exception");
    }
    return nullptr;
  }
  template <class F>
  static bool guard(void* inst, const char* where, F&& f) {
    auto* i = static_cast<Instance*>(inst);
    try {
      return f(i->algo);
    } catch (const std::exception& e) {
      report(i->host, where, e.what());
    } catch (...) {
      report(i->host, where, "unknown exception");
    }
    return false;
  }
  static bool init(void* inst, const slamperf_sensor_info* s, uint32_t n) {
    return guard(inst, "init", [&](Algo& a) { return a.init({s, n}); });
  }
  static bool update_frame(void* inst, const slamperf_frame* f) {
    return guard(inst, "update_frame", [&](Algo& a) { return a.update_frame(*f); });
  }
  static bool process_once(void* inst) {
    return guard(inst, "process_once", [&](Algo& a) { return a.process_once(); });
  }
  static bool update_outputs(void* inst, slamperf_outputs* o) {
    return guard(inst, "update_outputs", [&](Algo& a) { return a.update_outputs(*o); });
  }
  static void clean(void* inst) { delete static_cast<Instance*>(inst); }
};
}  // namespace detail

template <class Algo>
slamperf_plugin_descriptor make_descriptor(const char* name, const char* version,
                                           const char* description, const uint32_t* sets,
                                           uint32_t set_count) {
  slamperf_plugin_descriptor d{};
  d.abi = {SLAMPERF_ABI_VERSION_MAJOR, SLAMPERF_ABI_VERSION_MINOR};
  d.struct_size = sizeof(d);
  d.name = name;
  d.version = version;
  d.description = description;
  d.sensor_sets = sets;
  d.sensor_set_count = set_count;
  d.configure = &detail::Adapter<Algo>::configure;
  d.init = &detail::Adapter<Algo>::init;
  d.update_frame = &detail::Adapter<Algo>::update_frame;
  d.process_once = &detail::Adapter<Algo>::process_once;
  d.update_outputs = &detail::Adapter<Algo>::update_outputs;
  d.clean = &detail::Adapter<Algo>::clean;
  return d;
}

}  // namespace slamperf

// Exports the plugin's single entry symbol. The variadic arguments are its sensor sets.
#define SLAMPERF_PLUGIN(AlgoClass, name, version, description, ...)                        \
  extern "C" SLAMPERF_EXPORT const slamperf_plugin_descriptor* slamperf_plugin_entry(void) { \
    static const uint32_t sets[] = {__VA_ARGS__};                                           \
    static const slamperf_plugin_descriptor descriptor = ::slamperf::make_descriptor<AlgoClass>( \
        name, version, description, sets, static_cast<uint32_t>(sizeof(sets) / sizeof(sets[0]))); \
    return &descriptor;                                                                     \
  }

#endif  // SLAMPERF_PLUGIN_HPP
