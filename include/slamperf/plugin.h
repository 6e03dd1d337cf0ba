/*
 * slamperf algorithm plugin ABI — pure C, versioned, one exported symbol.
 *
 * A plugin is a shared library exporting exactly one symbol:
 *
 *     SLAMPERF_EXPORT const slamperf_plugin_descriptor* slamperf_plugin_entry(void);
 *
 * The runner dlopen()s the library, calls slamperf_plugin_entry(), checks
 * descriptor->abi with slamperf_abi_is_compatible() before touching any other field, and then
 * drives each instance through the six-call lifecycle of SLAMBench2:
 *
 *   configure -> init -> { update_frame [-> process_once -> update_outputs] }* -> clean
 *
 * All calls for one instance happen on one thread ([runner-thread]); several instances of the
 * same plugin may live in one process, so plugins must keep all state in the instance. A
 * plugin may run threads of its own; the only host call they may make is
 * concurrent_phase_start/end (and log, gpu_memory, output_dir).
 *
 * Conventions (fixed everywhere in slamperf):
 *  - time: int64 nanoseconds since the dataset's epoch;
 *  - depth: raw integers plus an explicit scale (raw units per metre);
 *  - intrinsics: pixels, with an explicit distortion model;
 *  - poses: 4x4 double, row-major, T_world_body (maps body-frame points to world);
 *    sensor extrinsics are T_body_sensor.
 *
 * Compatibility rule: same major version, runner minor >= plugin minor. Every struct starts
 * with (or contains) struct_size so fields can be appended in minor versions.
 */
#ifndef SLAMPERF_PLUGIN_H
#define SLAMPERF_PLUGIN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SLAMPERF_ABI_VERSION_MAJOR 1u
#define SLAMPERF_ABI_VERSION_MINOR 2u
#define SLAMPERF_PLUGIN_ENTRY_SYMBOL "slamperf_plugin_entry"

#if defined(_WIN32)
#define SLAMPERF_EXPORT __declspec(dllexport)
#else
#define SLAMPERF_EXPORT __attribute__((visibility("default")))
#endif

typedef struct slamperf_abi_version {
  uint32_t major;
  uint32_t minor;
} slamperf_abi_version;

/* True when a runner built with ABI `runner` can drive a plugin built with ABI `plugin`. */
static inline bool slamperf_abi_is_compatible(slamperf_abi_version runner,
                                              slamperf_abi_version plugin) {
  return runner.major == plugin.major && runner.minor >= plugin.minor;
}

/* ---------------------------------------------------------------------------------------- */
/* Sensors                                                                                   */
/* ---------------------------------------------------------------------------------------- */

typedef enum slamperf_sensor_type {
  SLAMPERF_SENSOR_RGB = 0,           /* colour camera, RGB8 pixels                        */
  SLAMPERF_SENSOR_GREY = 1,          /* grey camera (several for stereo), GREY8 pixels    */
  SLAMPERF_SENSOR_DEPTH = 2,         /* depth camera, DEPTH_U16 raw units                  */
  SLAMPERF_SENSOR_IMU = 3,           /* gyro + accelerometer, slamperf_imu_sample          */
  SLAMPERF_SENSOR_GT_TRAJECTORY = 4, /* never delivered to plugins                         */
  SLAMPERF_SENSOR_GT_POINTCLOUD = 5, /* never delivered to plugins                         */
  /* Since ABI 1.1: an accelerometer without a gyroscope (TUM RGB-D's Kinect), so a plugin
   * never takes a missing gyroscope for "not rotating"; slamperf_accel_sample.          */
  SLAMPERF_SENSOR_ACCELEROMETER = 6,
  SLAMPERF_SENSOR_TYPE_COUNT = 7
} slamperf_sensor_type;

/* Bit for a sensor type in slamperf_plugin_descriptor::sensor_sets. */
#define SLAMPERF_SENSOR_BIT(type) (1u << (unsigned)(type))
/* Sensor set bit meaning "two or more grey cameras" (stereo). */
#define SLAMPERF_SENSOR_BIT_STEREO (1u << 16)

typedef enum slamperf_pixel_format {
  SLAMPERF_PIXEL_NONE = 0,
  SLAMPERF_PIXEL_RGB8 = 1,      /* 3 bytes per pixel, R G B                               */
  SLAMPERF_PIXEL_GREY8 = 2,     /* 1 byte per pixel                                        */
  SLAMPERF_PIXEL_DEPTH_U16 = 3  /* uint16 raw depth, 0 = invalid; metres = raw/depth_scale */
} slamperf_pixel_format;

typedef enum slamperf_distortion_model {
  SLAMPERF_DISTORTION_NONE = 0,
  SLAMPERF_DISTORTION_RADTAN = 1,     /* k1 k2 p1 p2 k3 (OpenCV order)                     */
  SLAMPERF_DISTORTION_EQUIDISTANT = 2 /* k1 k2 k3 k4 (Kannala-Brandt / OpenCV fisheye)     */
} slamperf_distortion_model;

typedef struct slamperf_camera_info {
  uint32_t width;
  uint32_t height;
  uint32_t pixel_format;      /* slamperf_pixel_format */
  uint32_t distortion_model;  /* slamperf_distortion_model */
  double fx, fy, cx, cy;      /* pixels */
  double distortion[5];
  double depth_scale;         /* raw units per metre (DEPTH_U16 only, e.g. 5000 for TUM) */
} slamperf_camera_info;

typedef struct slamperf_imu_info {
  double gyro_noise_density;      /* rad/s/sqrt(Hz)   */
  double gyro_random_walk;        /* rad/s^2/sqrt(Hz) */
  double accel_noise_density;     /* m/s^2/sqrt(Hz)   */
  double accel_random_walk;       /* m/s^3/sqrt(Hz)   */
} slamperf_imu_info;

typedef struct slamperf_sensor_info {
  uint32_t struct_size;   /* sizeof(slamperf_sensor_info) of the runner */
  uint32_t id;            /* frames carry this id */
  uint32_t type;          /* slamperf_sensor_type */
  uint32_t reserved0;
  const char* name;       /* e.g. "rgb", "depth", "cam0", "imu0"; owned by the runner */
  double rate_hz;         /* nominal rate, 0 if unknown */
  double T_body_sensor[16]; /* row-major 4x4 */
  slamperf_camera_info camera; /* RGB, GREY, DEPTH */
  slamperf_imu_info imu;       /* IMU; ACCELEROMETER: the accel fields only (gyro ones 0) */
} slamperf_sensor_info;

/* IMU frame payload. */
typedef struct slamperf_imu_sample {
  double gyro[3];   /* rad/s   */
  double accel[3];  /* m/s^2   */
} slamperf_imu_sample;

/* ACCELEROMETER frame payload (since ABI 1.1). */
typedef struct slamperf_accel_sample {
  double accel[3];  /* m/s^2   */
} slamperf_accel_sample;

/* One sensor measurement. `data` is owned by the runner and valid only during the
 * update_frame call that receives it: copy what you keep. */
typedef struct slamperf_frame {
  uint32_t struct_size;
  uint32_t sensor_id;
  int64_t timestamp_ns;
  const void* data;
  uint64_t size_bytes;
  uint32_t width, height;   /* images; 0 otherwise */
  uint32_t stride_bytes;    /* bytes per image row */
  uint32_t pixel_format;    /* slamperf_pixel_format; NONE for IMU */
} slamperf_frame;

/* ---------------------------------------------------------------------------------------- */
/* Parameters                                                                                */
/* ---------------------------------------------------------------------------------------- */

typedef enum slamperf_param_type {
  SLAMPERF_PARAM_BOOL = 0,
  SLAMPERF_PARAM_INT = 1,           /* int64 */
  SLAMPERF_PARAM_FLOAT = 2,         /* stored as double, declared float for tuners */
  SLAMPERF_PARAM_DOUBLE = 3,
  SLAMPERF_PARAM_STRING = 4,
  SLAMPERF_PARAM_INT_VECTOR = 5,    /* comma-separated: "10,5,4" */
  SLAMPERF_PARAM_DOUBLE_VECTOR = 6, /* comma-separated: "8,8,8"; one value broadcasts if
                                       vector_length > 1 */
  SLAMPERF_PARAM_STRING_VECTOR = 7
} slamperf_param_type;

/* A parameter declaration. All strings are copied by the host during declare_param. */
typedef struct slamperf_param_decl {
  uint32_t struct_size;
  uint32_t type;              /* slamperf_param_type */
  const char* name;           /* [a-z0-9-]+, unique within the plugin */
  const char* description;
  const char* default_value;  /* in command-line syntax, e.g. "true", "0.1", "10,5,4" */
  const char* choices;        /* NULL, or '|'-separated allowed values: "1|2|4|8" */
  uint32_t has_range;         /* nonzero: every numeric element must be in [min, max] */
  uint32_t vector_length;     /* vectors: required element count, 0 = any */
  double min, max;
} slamperf_param_decl;

/* ---------------------------------------------------------------------------------------- */
/* Host services                                                                              */
/* ---------------------------------------------------------------------------------------- */

typedef enum slamperf_log_level {
  SLAMPERF_LOG_DEBUG = 0,
  SLAMPERF_LOG_INFO = 1,
  SLAMPERF_LOG_WARNING = 2,
  SLAMPERF_LOG_ERROR = 3,
  SLAMPERF_LOG_PLUGIN_MISBEHAVING = 4
} slamperf_log_level;

/* Services the runner offers each instance. The pointer and every function stay valid for
 * the instance's whole life. Calls are cheap; phase_begin/phase_end, the concurrent_phase_*
 * calls and gpu_memory are safe inside the timed window (no allocation, no I/O). */
typedef struct slamperf_host {
  uint32_t struct_size;
  slamperf_abi_version abi;
  void* host_data;  /* runner-private */

  /* [configure only] Declares a parameter; false on a bad or duplicate declaration. */
  bool (*declare_param)(const struct slamperf_host* host, const slamperf_param_decl* decl);

  /* [init and later] Current value of a declared parameter (default or user-given).
   * get_* return false when the name is unknown or of another type. Strings are owned by
   * the host and valid until clean. Vector getters copy at most `capacity` elements and
   * return the element count (or -1 if the name is unknown or of another type). */
  bool (*get_bool)(const struct slamperf_host* host, const char* name, bool* out);
  bool (*get_int)(const struct slamperf_host* host, const char* name, int64_t* out);
  bool (*get_double)(const struct slamperf_host* host, const char* name, double* out);
  const char* (*get_string)(const struct slamperf_host* host, const char* name);
  int64_t (*get_int_vector)(const struct slamperf_host* host, const char* name, int64_t* out,
                            size_t capacity);
  int64_t (*get_double_vector)(const struct slamperf_host* host, const char* name,
                               double* out, size_t capacity);

  /* [any] A message for the run record (never printed straight to the terminal). */
  void (*log)(const struct slamperf_host* host, uint32_t level, const char* message);

  /* [init only] Declares a named phase ("tracking"); returns its id (>= 0) or -1. */
  int32_t (*add_phase)(const struct slamperf_host* host, const char* name);
  /* [process_once/update_outputs] Brackets a phase; nesting the same phase is an error. */
  void (*phase_begin)(const struct slamperf_host* host, int32_t phase);
  void (*phase_end)(const struct slamperf_host* host, int32_t phase);

  /* [any] Reports device memory: positive bytes on allocation, negative on release. */
  void (*gpu_memory)(const struct slamperf_host* host, int64_t delta_bytes);

  /* [any] Directory where the plugin may write files (e.g. a PLY); valid until clean. */
  const char* (*output_dir)(const struct slamperf_host* host);

  /* Since ABI 1.2: work of a declared phase that starts during a frame's processing and ends
   * later on another thread (e.g. local mapping), reported as a phase of the frame it started
   * on (summary.json marks the phase "concurrent"). A runner new enough to load the plugin
   * has these fields; SLAMPERF_HOST_HAS() tells a plugin that also wants to run on an
   * older host.
   * [process_once/update_outputs] Starts the work; returns a ticket (>= 0), or -1 on an
   * unknown phase, outside a frame, or when too many tickets are open (see
   * SLAMPERF_MAX_OPEN_CONCURRENT_PHASES). */
  int32_t (*concurrent_phase_begin)(const struct slamperf_host* host, int32_t phase);
  /* [any thread] Ends the work of a ticket, exactly once; lock-free, no allocation or I/O.
   * The time counted runs from begin (or start) to end. Tickets still open when the
   * instance is cleaned are counted as unfinished. */
  void (*concurrent_phase_end)(const struct slamperf_host* host, int32_t ticket);
  /* [any thread, before end] Optional: the work really starts now (taken from a queue by
   * the worker), so the time it waited is not counted. Lock-free, no allocation or I/O. */
  void (*concurrent_phase_start)(const struct slamperf_host* host, int32_t ticket);
} slamperf_host;

/* Tickets of concurrent phases an instance can hold at once: open ones, and ended ones the
 * runner has not collected yet (it collects after each frame). */
#define SLAMPERF_MAX_OPEN_CONCURRENT_PHASES 256

/* True when `host` (a host of any version) has the field `member` of slamperf_host. */
#define SLAMPERF_HOST_HAS(host, member)                                              \
  ((host)->struct_size >= offsetof(slamperf_host, member) + sizeof((host)->member) && \
   (host)->member != NULL)

/* ---------------------------------------------------------------------------------------- */
/* Outputs                                                                                   */
/* ---------------------------------------------------------------------------------------- */

typedef enum slamperf_tracking_status {
  SLAMPERF_TRACKING_OK = 0,
  SLAMPERF_TRACKING_LOST = 1,
  SLAMPERF_TRACKING_INITIALISING = 2
} slamperf_tracking_status;

/* Filled by update_outputs. The runner zero-initialises it, sets struct_size and
 * timestamp_ns (of the frame that triggered processing) and T_world_body to identity.
 * Pointers set by the plugin must stay valid until the next call on the instance. */
typedef struct slamperf_outputs {
  uint32_t struct_size;
  uint32_t tracking_status;   /* slamperf_tracking_status (mandatory) */
  int64_t timestamp_ns;       /* timestamp the pose belongs to */
  double T_world_body[16];    /* row-major 4x4 (mandatory) */

  /* Optional map: xyz triplets in world coordinates. Only read when the runner asked for
   * it (want_point_cloud != 0): `slamperf run` does so once, after the last frame, in an
   * extra untimed update_outputs call, when the dataset has a ground-truth point cloud to
   * score it against (summary.json "rer"). */
  uint32_t want_point_cloud;  /* set by the runner */
  uint32_t reserved0;
  const float* points_xyz;
  uint64_t point_count;

  /* Optional debug image (e.g. a rendering), RGB8, for viewers; may be NULL. */
  const uint8_t* debug_rgb;
  uint32_t debug_width, debug_height;
} slamperf_outputs;

/* ---------------------------------------------------------------------------------------- */
/* The descriptor                                                                            */
/* ---------------------------------------------------------------------------------------- */

typedef struct slamperf_plugin_descriptor {
  slamperf_abi_version abi;   /* FIRST FIELD: checked before anything else */
  uint32_t struct_size;       /* sizeof(slamperf_plugin_descriptor) of the plugin */
  uint32_t reserved0;
  const char* name;           /* [a-z0-9-]+, e.g. "kfusion-cpp" */
  const char* version;        /* plugin's own version string */
  const char* description;

  /* Sensor combinations the plugin can work with, each a bit set of SLAMPERF_SENSOR_BIT()
   * (plus SLAMPERF_SENSOR_BIT_STEREO); the runner picks the first one the dataset offers. */
  const uint32_t* sensor_sets;
  uint32_t sensor_set_count;
  uint32_t reserved1;

  /* 1. configure [runner-thread]: create an instance and declare its parameters through
   *    host->declare_param. Return NULL on failure. */
  void* (*configure)(const slamperf_host* host);

  /* 2. init [runner-thread & configured]: parameters are final; `sensors` lists the
   *    sensors of the chosen set (array owned by the runner, valid until clean). Declare
   *    phases here. Return false on failure (e.g. missing sensor). */
  bool (*init)(void* instance, const slamperf_sensor_info* sensors, uint32_t sensor_count);

  /* 3. update_frame [runner-thread & initialised]: one measurement; return true when enough
   *    data has arrived to process (e.g. both RGB and depth of one time step). Not timed. */
  bool (*update_frame)(void* instance, const slamperf_frame* frame);

  /* 4. process_once [runner-thread & initialised, after update_frame returned true]:
   *    do the algorithm's work. Timed. Return false on a fatal error (the run stops). */
  bool (*process_once)(void* instance);

  /* 5. update_outputs [runner-thread, after process_once]: publish the pose and status.
   *    Timed together with process_once. Return false on a fatal error. May be called once
   *    more after the last frame, untimed, with want_point_cloud set (see slamperf_outputs). */
  bool (*update_outputs)(void* instance, slamperf_outputs* outputs);

  /* 6. clean [runner-thread]: free everything; the instance pointer is dead afterwards. */
  void (*clean)(void* instance);
} slamperf_plugin_descriptor;

typedef const slamperf_plugin_descriptor* (*slamperf_plugin_entry_fn)(void);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* SLAMPERF_PLUGIN_H */
