// The C interface of the pagmo2 module (libslamperf-explore-pagmo.so), loaded only by
// `slamperf explore`, so that pagmo, TBB and Boost.Serialization never load into the runner.
#pragma once

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

// Evaluates `count` decision vectors of `dim` doubles (xs, row after row) and writes `nobj`
// minimised objectives per vector into f_out. Returns 0 to go on, 1 to stop the search (the
// budget is spent: the vectors past it were not evaluated).
typedef int (*slamperf_explore_eval_fn)(void* context, const double* xs, size_t count, size_t dim,
                                        double* f_out, size_t nobj);

typedef struct slamperf_explore_nsga2_spec {
  size_t dim;
  const double* lower;          // dim bounds; lower < upper in every dimension
  const double* upper;
  const unsigned char* integer; // dim flags: 1 = integer dimension (bounds integral)
  size_t nobj;                  // >= 2
  size_t population;            // >= 8, a multiple of 4
  const double* x0;             // the first individual (the plugin's defaults), already evaluated
  const double* f0;             // its nobj objectives
  uint64_t seed;
} slamperf_explore_nsga2_spec;

// Runs NSGA-II generation after generation until `eval` returns 1. Returns 0, or -1 with the
// reason in `error` (NUL-terminated, at most error_size bytes).
int slamperf_explore_nsga2(const slamperf_explore_nsga2_spec* spec, slamperf_explore_eval_fn eval,
                           void* context, char* error, size_t error_size);

// Hypervolume dominated by `count` points of `nobj` minimised objectives (each strictly below
// `ref` in every objective) up to the reference point. Returns 0, or -1 with `error`.
int slamperf_explore_hypervolume(const double* points, size_t count, size_t nobj, const double* ref,
                                 double* volume, char* error, size_t error_size);

#ifdef __cplusplus
}
#endif
