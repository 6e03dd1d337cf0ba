// The PAPI module: PapiApi over the real libpapi (PAPI 7.0 in Debian 12), a runtime module
// (common/runtime_module.h) that system_papi.cpp loads only for `run --papi`, so libpapi and
// libpfm (tens of thousands of relocations) are not loaded by every command.
#include <papi.h>

#include "power/papi/papi_api.h"

namespace slamperf::power {
namespace {

class SystemPapi final : public PapiApi {
 public:
  int library_init() override { return PAPI_library_init(PAPI_VER_CURRENT); }
  int version_current() const override { return PAPI_VER_CURRENT; }
  int create_eventset(int* eventset) override {
    *eventset = PAPI_NULL;
    return PAPI_create_eventset(eventset);
  }
  int set_inherit(int eventset) override {
    PAPI_option_t opt{};
    opt.inherit.eventset = eventset;
    opt.inherit.inherit = PAPI_INHERIT_ALL;
    return PAPI_set_opt(PAPI_INHERIT, &opt);
  }
  int add_named_event(int eventset, const std::string& name) override {
    return PAPI_add_named_event(eventset, name.c_str());
  }
  int start(int eventset) override { return PAPI_start(eventset); }
  int reset(int eventset) override { return PAPI_reset(eventset); }
  int read(int eventset, long long* values) override { return PAPI_read(eventset, values); }
  int stop(int eventset, long long* values) override { return PAPI_stop(eventset, values); }
  std::string strerror(int code) override {
    const char* s = PAPI_strerror(code);
    return s ? s : "unknown PAPI error";
  }
  std::string disabled_reason() override {
    int cid = PAPI_get_component_index("perf_event");
    if (cid < 0) return "";
    const PAPI_component_info_t* info = PAPI_get_component_info(cid);
    if (!info || !info->disabled) return "";
    return info->disabled_reason;
  }
};

}  // namespace
}  // namespace slamperf::power

extern "C" __attribute__((visibility("default"))) slamperf::power::PapiApi* slamperf_papi_create() {
  return new slamperf::power::SystemPapi();
}
