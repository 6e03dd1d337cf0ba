/* Test plugin built the way a plugin of ABI 1.1 is: it says 1.1 and reads no host field of
 * 1.2, and brackets a "work" phase per frame. A newer runner must drive it unchanged. */
#include <slamperf/plugin.h>

#include <stdlib.h>

typedef struct instance {
  const slamperf_host* host;
  uint32_t primary;
  int32_t phase;
} instance;

static void* configure(const slamperf_host* host) {
  instance* i = (instance*)calloc(1, sizeof(instance));
  if (i) i->host = host;
  return i;
}
static bool init(void* p, const slamperf_sensor_info* sensors, uint32_t count) {
  instance* i = (instance*)p;
  if (count == 0) return false;
  i->primary = sensors[0].id;
  i->phase = i->host->add_phase(i->host, "work");
  return i->phase >= 0;
}
static bool update_frame(void* p, const slamperf_frame* frame) {
  return frame->sensor_id == ((instance*)p)->primary;
}
static bool process_once(void* p) {
  instance* i = (instance*)p;
  i->host->phase_begin(i->host, i->phase);
  i->host->phase_end(i->host, i->phase);
  return true;
}
static bool update_outputs(void* p, slamperf_outputs* out) {
  (void)p;
  out->tracking_status = SLAMPERF_TRACKING_OK;
  return true;
}
static void clean(void* p) { free(p); }

static const uint32_t sets[] = {SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_RGB)};
static const slamperf_plugin_descriptor descriptor = {
    {1u, 1u}, sizeof(slamperf_plugin_descriptor), 0u, "test-abi-1-1", "1.0", "a plugin of ABI 1.1",
    sets, 1u, 0u, configure, init, update_frame, process_once, update_outputs, clean};

SLAMPERF_EXPORT const slamperf_plugin_descriptor* slamperf_plugin_entry(void) { return &descriptor; }
