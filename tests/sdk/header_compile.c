/* plugin.h alone, as strict C11. */
#include <slamperf/plugin.h>

int slamperf_sdk_c_abi_ok(void);
int slamperf_sdk_c_abi_ok(void) {
  slamperf_abi_version runner = {SLAMPERF_ABI_VERSION_MAJOR, SLAMPERF_ABI_VERSION_MINOR};
  slamperf_abi_version older_plugin = {SLAMPERF_ABI_VERSION_MAJOR, 0};
  return slamperf_abi_is_compatible(runner, older_plugin) ? 1 : 0;
}
