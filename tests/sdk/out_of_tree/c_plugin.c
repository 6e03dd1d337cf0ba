/* A minimal slamperf plugin in plain C: dead reckoning at a constant, user-given velocity along
 * x. It exists to prove that the C ABI alone is enough to build and run a plugin. */
#include <slamperf/plugin.h>

#include <stdlib.h>
#include <string.h>

typedef struct instance {
  const slamperf_host* host;
  double speed;         /* m/s along x */
  int64_t t0_ns, t_ns;  /* first and latest depth timestamps */
  uint32_t depth_id;
  int32_t phase;
  int started;
} instance;

static void* configure(const slamperf_host* host) {
  instance* self = calloc(1, sizeof(instance));
  if (!self) return NULL;
  self->host = host;
  slamperf_param_decl p;
  memset(&p, 0, sizeof p);
  p.struct_size = sizeof p;
  p.type = SLAMPERF_PARAM_DOUBLE;
  p.name = "speed";
  p.description = "constant velocity along x [m/s]";
  p.default_value = "0.5";
  p.has_range = 1;
  p.min = -10;
  p.max = 10;
  if (!host->declare_param(host, &p)) {
    free(self);
    return NULL;
  }
  return self;
}

static bool init(void* inst, const slamperf_sensor_info* sensors, uint32_t n) {
  instance* self = inst;
  for (uint32_t i = 0; i < n; ++i)
    if (sensors[i].type == SLAMPERF_SENSOR_DEPTH) self->depth_id = sensors[i].id;
  self->phase = self->host->add_phase(self->host, "integrate");
  return self->host->get_double(self->host, "speed", &self->speed);
}

static bool update_frame(void* inst, const slamperf_frame* f) {
  instance* self = inst;
  if (f->sensor_id != self->depth_id) return false;
  if (!self->started) {
    self->t0_ns = f->timestamp_ns;
    self->started = 1;
  }
  self->t_ns = f->timestamp_ns;
  return true;
}

static bool process_once(void* inst) {
  instance* self = inst;
  self->host->phase_begin(self->host, self->phase);
  self->host->phase_end(self->host, self->phase);
  return true;
}

static bool update_outputs(void* inst, slamperf_outputs* out) {
  instance* self = inst;
  out->timestamp_ns = self->t_ns;
  out->T_world_body[3] = self->speed * (double)(self->t_ns - self->t0_ns) * 1e-9;
  out->tracking_status = SLAMPERF_TRACKING_OK;
  return true;
}

static void clean(void* inst) { free(inst); }

static const uint32_t sensor_sets[] = {SLAMPERF_SENSOR_BIT(SLAMPERF_SENSOR_DEPTH)};
static const slamperf_plugin_descriptor descriptor = {
    {SLAMPERF_ABI_VERSION_MAJOR, SLAMPERF_ABI_VERSION_MINOR},
    sizeof(slamperf_plugin_descriptor), 0, "oot-c-plugin", "1.0",
    "out-of-tree C plugin: constant-velocity dead reckoning",
    sensor_sets, 1, 0,
    configure, init, update_frame, process_once, update_outputs, clean};

SLAMPERF_EXPORT const slamperf_plugin_descriptor* slamperf_plugin_entry(void) { return &descriptor; }
