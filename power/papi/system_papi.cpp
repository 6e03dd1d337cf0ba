// make_system_papi(): the real libpapi through the PAPI module (papi_module.cpp), loaded on
// first use.
#include <dlfcn.h>

#include "power/papi/papi_api.h"
#include "runner/common/runtime_module.h"

namespace slamperf::power {

#if SLAMPERF_HAVE_PAPI
namespace {

constexpr const char* kModuleFile = "libslamperf_papi.so";

// Stands in when the module cannot be loaded: library_init fails and strerror says why, which
// FrameCounters turns into its "PAPI counters unavailable" warning.
class UnloadablePapi final : public PapiApi {
 public:
  explicit UnloadablePapi(std::string why) : why_(std::move(why)) {}
  int library_init() override { return -1; }
  int version_current() const override { return 0; }
  int create_eventset(int*) override { return -1; }
  int set_inherit(int) override { return -1; }
  int add_named_event(int, const std::string&) override { return -1; }
  int start(int) override { return -1; }
  int reset(int) override { return -1; }
  int read(int, long long*) override { return -1; }
  int stop(int, long long*) override { return -1; }
  std::string strerror(int) override { return "the PAPI module cannot be loaded: " + why_; }
  std::string disabled_reason() override { return ""; }

 private:
  std::string why_;
};

}  // namespace

std::unique_ptr<PapiApi> make_system_papi() {
  static const RuntimeModule module = open_runtime_module(kModuleFile);
  if (!module.handle) return std::make_unique<UnloadablePapi>(module.error);
  using CreateFn = PapiApi* (*)();
  const auto create = reinterpret_cast<CreateFn>(dlsym(module.handle, "slamperf_papi_create"));
  if (!create) return std::make_unique<UnloadablePapi>(module.file.string() + " has no slamperf_papi_create");
  return std::unique_ptr<PapiApi>(create());
}
#else
std::unique_ptr<PapiApi> make_system_papi() { return nullptr; }
#endif

}  // namespace slamperf::power
