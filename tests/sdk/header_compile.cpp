// plugin.hpp (and through it plugin.h) alone, as strict C++20.
#include <slamperf/plugin.hpp>

int slamperf_sdk_cxx_abi_ok();
int slamperf_sdk_cxx_abi_ok() {
  return slamperf_abi_is_compatible({SLAMPERF_ABI_VERSION_MAJOR, SLAMPERF_ABI_VERSION_MINOR},
                                    {SLAMPERF_ABI_VERSION_MAJOR + 1, 0})
             ? 0
             : 1;
}
