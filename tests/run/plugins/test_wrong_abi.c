/* Test plugin built for a future ABI major version: the runner must refuse it before reading
 * any other descriptor field. */
#include <slamperf/plugin.h>

static const slamperf_plugin_descriptor descriptor = {
    {SLAMPERF_ABI_VERSION_MAJOR + 98u, 0u}, 0u, 0u, "test-wrong-abi", "1.0", "wrong ABI",
    NULL, 0u, 0u, NULL, NULL, NULL, NULL, NULL, NULL};

SLAMPERF_EXPORT const slamperf_plugin_descriptor* slamperf_plugin_entry(void) { return &descriptor; }
