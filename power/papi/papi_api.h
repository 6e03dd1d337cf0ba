// The few PAPI calls slamperf makes, behind an interface so counting can be tested with a
// fake (this VM has no PMU) while the real library's failure codes are tested for real.
#pragma once

#include <memory>
#include <string>

namespace slamperf::power {

class PapiApi {
 public:
  virtual ~PapiApi() = default;
  // PAPI_library_init(PAPI_VER_CURRENT): returns the version on success, < 0 on error.
  virtual int library_init() = 0;
  virtual int version_current() const = 0;
  virtual int create_eventset(int* eventset) = 0;
  // PAPI_set_opt(PAPI_INHERIT): count threads the process creates after start.
  virtual int set_inherit(int eventset) = 0;
  virtual int add_named_event(int eventset, const std::string& name) = 0;
  virtual int start(int eventset) = 0;
  virtual int reset(int eventset) = 0;
  virtual int read(int eventset, long long* values) = 0;
  virtual int stop(int eventset, long long* values) = 0;
  virtual std::string strerror(int code) = 0;
  // Why the perf_event component is disabled ("" if it is enabled or unknown).
  virtual std::string disabled_reason() = 0;
};

// The real libpapi; nullptr when slamperf was built without PAPI.
std::unique_ptr<PapiApi> make_system_papi();

}  // namespace slamperf::power
