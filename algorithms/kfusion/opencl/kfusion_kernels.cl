// KinectFusion kernels, OpenCL C 1.1/1.2 (PoCL, Mali-T628, NVIDIA). Buffers only; float3
// data packed as 3 floats (vload3/vstore3); every bounds check is written so NaN fails it.
// The CPU counterparts are in cpu/cpu_backend.cpp and cpu/tsdf_sampling.h.

// No fused multiply-add: keeps results within rounding of the CPU back-end (same association).
#pragma OPENCL FP_CONTRACT OFF

// Helpers taking or returning 16-lane vectors are inlined by force: PoCL otherwise called
// trilinear16 out of line, passing its vectors through memory (a quarter of the raycast's time).
#define INLINE inline __attribute__((always_inline))

typedef struct { float4 r[4]; } Mat4;  // row-major rigid or projective transform

// any() / all() of a 16-lane comparison, without branches: PoCL's built-ins test the lanes one
// pair at a time, each test a branch (mispredicted often, as a mask's first set lane moves from
// vector to vector). Clang's vector reduction lets LLVM test the comparison's mask register
// directly (one kortestw on AVX-512); an OR tree of the lanes, for compilers without it, is
// turned back into a vector and reduced by shuffles (about ten instructions per test).
// KFUSION_PORTABLE_KERNELS (the back-end's KernelCode::kPortable) takes the portable code.
#if defined(__has_builtin) && !defined(KFUSION_PORTABLE_KERNELS)
#if __has_builtin(__builtin_reduce_or)
#define KFUSION_REDUCE_OR(m) __builtin_reduce_or(m)
#endif
#if __has_builtin(__builtin_elementwise_floor)
// floor() as LLVM's own (one vrndscaleps on AVX-512): PoCL's library floor() takes about ten
// instructions per vector (truncate, convert back, compare, correct), three per trilinear sample.
#define KFUSION_FLOOR(x) __builtin_elementwise_floor(x)
#endif
#if __has_builtin(__builtin_prefetch)
// A cache line requested for writing (OpenCL's prefetch() is a no-op on PoCL).
#define KFUSION_PREFETCH_WRITE(p) __builtin_prefetch((p), 1)
#endif
#endif
#ifndef KFUSION_FLOOR
#define KFUSION_FLOOR(x) floor(x)
#endif
#ifndef KFUSION_PREFETCH_WRITE
#define KFUSION_PREFETCH_WRITE(p) ((void)(p))
#endif
// Gathers with 32-bit indices (AVX-512, PoCL on this machine): built lane by lane, LLVM made
// 32-bit reads at computed indices two 8-lane gathers with 64-bit indices each, and 8-, 16- and
// 64-bit reads 16 scalar loads and inserts (the raycast's every large step read its reach and
// voxel that way).
#if defined(__AVX512F__) && defined(__has_builtin) && !defined(KFUSION_PORTABLE_KERNELS)
#if __has_builtin(__builtin_ia32_gathersiv16si) && __has_builtin(__builtin_ia32_gathersiv8di)
#define KFUSION_GATHER
// The 32-bit words at byte offsets q * scale from base (scale 1, 2, 4 or 8, a constant).
#define GATHER32(base, q, scale) as_uint16(__builtin_ia32_gathersiv16si((int16)0, (base), (q), (ushort)0xffff, (scale)))
// The same for the lanes of lane mask m (each 0 or -1) only; the others read nothing and give 0.
#define GATHER32_MASKED(base, q, scale, m) \
  as_uint16(__builtin_ia32_gathersiv16si((int16)0, (base), (q), (ushort)__builtin_ia32_cvtd2mask512(m), (scale)))
// The 64-bit words at byte offsets q * scale, in two gathers of 8.
#define GATHER64(base, q, scale)                                                                        \
  ((ulong16)(as_ulong8(__builtin_ia32_gathersiv8di((long8)0, (base), (q).lo, (uchar)0xff, (scale))),     \
             as_ulong8(__builtin_ia32_gathersiv8di((long8)0, (base), (q).hi, (uchar)0xff, (scale)))))
#endif
#endif

// 16-lane stores to unaligned addresses, each one vector store on CPU devices (RUN_SPLIT, set
// with their shapes): PoCL's vstore16 stores a float16 or uint16 as three or four narrower
// stores and a short16 as 16 scalar ones (with shifts and extracts); a store through a pointer
// to a vector type aligned as its elements is one unaligned vector store. GPUs keep vstore16.
#ifdef RUN_SPLIT
typedef float16 __attribute__((aligned(4))) float16_unaligned;
typedef uint16 __attribute__((aligned(4))) uint16_unaligned;
typedef short16 __attribute__((aligned(2))) short16_unaligned;
INLINE void store_float16(const float16 v, __global float* p) { *(__global float16_unaligned*)p = v; }
INLINE void store_uint16(const uint16 v, __global uint* p) { *(__global uint16_unaligned*)p = v; }
INLINE void store_short16(const short16 v, __global short* p) { *(__global short16_unaligned*)p = v; }
#else
INLINE void store_float16(const float16 v, __global float* p) { vstore16(v, 0, p); }
INLINE void store_uint16(const uint16 v, __global uint* p) { vstore16(v, 0, p); }
INLINE void store_short16(const short16 v, __global short* p) { vstore16(v, 0, p); }
#endif

// `m` is a lane mask (each lane 0 or -1, as comparisons and their &, |, ~ give): the
// reduction is then tested against 0, which LLVM does with vptest also for the masks that a
// loop carries as vectors (testing the sign bit took the shuffle tree again there).
INLINE bool any16(const int16 m) {
#ifdef KFUSION_REDUCE_OR
  return KFUSION_REDUCE_OR(m) != 0;
#else
  const int8 a = m.lo | m.hi;
  const int4 b = a.lo | a.hi;
  const int2 c = b.lo | b.hi;
  return (c.x | c.y) < 0;
#endif
}
INLINE bool all16(const int16 m) { return !any16(~m); }

#define TSDF_SCALE 32766.0f
#define INVALID_NORMAL -2.0f
#define BILATERAL_DELTA 0.1f
#define BILATERAL_RADIUS 2
#define DIST_THRESHOLD 0.1f
#define NORMAL_THRESHOLD 0.8f
#define MAX_WEIGHT 100
#define NEAR_PLANE 0.4f
#define FAR_PLANE 4.0f
#define REDUCTION_SIZE 32

inline float3 mat_transform(const Mat4 m, const float3 p) {
  return (float3)(dot(m.r[0].xyz, p) + m.r[0].w, dot(m.r[1].xyz, p) + m.r[1].w,
                  dot(m.r[2].xyz, p) + m.r[2].w);
}
inline float3 mat_rotate(const Mat4 m, const float3 p) {
  return (float3)(dot(m.r[0].xyz, p), dot(m.r[1].xyz, p), dot(m.r[2].xyz, p));
}
// Explicit arithmetic (no fused dot) where the CPU code must be matched closely.
inline float3 xform(const Mat4 m, const float3 p) {
  return (float3)(m.r[0].x * p.x + m.r[0].y * p.y + m.r[0].z * p.z + m.r[0].w,
                  m.r[1].x * p.x + m.r[1].y * p.y + m.r[1].z * p.z + m.r[1].w,
                  m.r[2].x * p.x + m.r[2].y * p.y + m.r[2].z * p.z + m.r[2].w);
}
inline float3 rot(const Mat4 m, const float3 p) {
  return (float3)(m.r[0].x * p.x + m.r[0].y * p.y + m.r[0].z * p.z,
                  m.r[1].x * p.x + m.r[1].y * p.y + m.r[1].z * p.z,
                  m.r[2].x * p.x + m.r[2].y * p.y + m.r[2].z * p.z);
}

// Block occupancy (core/tsdf_blocks.h): one byte per 8x8x8 voxels, 0 while every voxel of the
// block holds the empty value TSDF_SCALE, then one byte per 32x32x32-voxel superblock (after
// all the blocks, at `blocks.w`); integration sets them, and the raycast reads the blocks' reach
// derived from them (block_reach below, or the host: core/block_reach.h).
#define BLOCK_SHIFT 3
#define SUPER_SHIFT 5

// ---- Work sharing on CPU devices (RUN_SPLIT, which the host sets with CPU devices' shapes):
// cpu/run_split.h's scheme in 32-bit atomics. PoCL deals a launch's work-groups out in fixed
// halves (one per thread, with under 128 groups), so the thread with the costlier half set a
// kernel's time, and which thread took which half changed from launch to launch. Instead a
// launch runs a few work-items per compute unit; each takes units (rows, slices, ICP items)
// from the front of its home run, the run its core had last time, and once that is empty from
// the back of the fullest run. words[0] is the number of runs R (the host's: one per compute
// unit); words[1 .. R] the runs, each one word, first unit in the low half and end in the high
// half (so at most 65535 units), or -1 before the launch's first take (every work-item computes
// the same first value for it); words[R + 1] counts the work-items done, and the last one sets
// the runs back to -1 for the next launch.
#ifdef RUN_SPLIT
// Run r of `nruns` (runs[r]), set to its first value if the launch has not yet.
INLINE int run_word(__global int* runs, const int nruns, const int r, const int units) {
  const int w = atomic_add(&runs[r], 0);
  if (w != -1) return w;
  atomic_cmpxchg(&runs[r], -1, (r * units / nruns) | (((r + 1) * units / nruns) << 16));
  return atomic_add(&runs[r], 0);
}
// The run of the core the work-item is on (the same one at every launch while the OS keeps
// PoCL's threads where they are): the CPU's number on x86 (Linux's, else rdtscp's processor
// id), else the work-item's group.
INLINE int split_home(__global const int* words) {
#if defined(__x86_64__) && defined(__linux__)
  // Linux's number of the CPU (its vDSO getcpu's way: the limit of the per-CPU GDT entry 15
  // holds it in its low 12 bits); where the entry is not readable, lsl leaves `limit` as it
  // was, and rdtscp's processor id (TSC_AUX) is taken instead, which a hypervisor may set to
  // anything (this VM's: its host's CPU numbers, 78 and 67).
  uint limit = 0xffffffffu;
  __asm__ volatile("lsl %1, %0" : "+r"(limit) : "r"(0x7bu));
  if (limit != 0xffffffffu) return (limit & 0xfffu) % (uint)words[0];
#endif
#if defined(__has_builtin) && __has_builtin(__builtin_ia32_rdtscp)
  uint aux = 0;
  (void)__builtin_ia32_rdtscp(&aux);
  return aux % (uint)words[0];
#else
  return get_group_id(0) % words[0];
#endif
}
// The next of `units` units for a work-item whose home run is `home`, or -1 when every run is
// empty (every unit taken).
INLINE int split_take(__global int* words, const int home, const int units) {
  __global int* runs = words + 1;
  const int nruns = words[0];
  for (;;) {
    const int w = run_word(runs, nruns, home, units);
    if ((w & 0xffff) >= (w >> 16)) break;
    if (atomic_cmpxchg(&runs[home], w, w + 1) == w) return w & 0xffff;
  }
  for (;;) {
    int best = -1, most = 0, bw = 0;
    for (int r = 0; r < nruns; ++r) {
      const int w = run_word(runs, nruns, r, units);
      if ((w >> 16) - (w & 0xffff) > most) {
        most = (w >> 16) - (w & 0xffff);
        best = r;
        bw = w;
      }
    }
    if (best < 0) return -1;
    if (atomic_cmpxchg(&runs[best], bw, bw - 0x10000) == bw) return (bw >> 16) - 1;
  }
}
// Wait while *at reads `value` (another work-item's unit is being done), for at most `limit`
// polls; false if it still reads `value` then.
INLINE bool wait_while(__global int* at, const int value, const int limit) {
  for (int i = 0; *(volatile __global int*)at == value; ++i) {
    if (i == limit) return false;
#if defined(__has_builtin) && __has_builtin(__builtin_ia32_pause)
    __builtin_ia32_pause();
#endif
  }
  return true;
}
// Every run back to unset (-1): the next split_take sets it from its `units`.
INLINE void split_unset(__global int* words) {
  for (int r = 0; r < words[0]; ++r) words[1 + r] = -1;
}
// A work-item is done (after its last take returned -1). True for the launch's last: the runs
// and the count are then back to their start for the next launch.
INLINE bool split_done(__global int* words) {
  const int runs = words[0];
  mem_fence(CLK_GLOBAL_MEM_FENCE);
  if (atomic_inc(&words[1 + runs]) != (int)get_global_size(0) - 1) return false;
  split_unset(words);
  words[1 + runs] = 0;
  return true;
}
#endif

__kernel void init_volume(__global short2* volume, const uint count, __global uchar* occupied,
                          const uint blocks) {
  const uint i = get_global_id(0);
  if (i < count) volume[i] = (short2)((short)TSDF_SCALE, 0);
  if (i < blocks) occupied[i] = 0;
}

// The tsdf plane (TSDF_PLANE, set by the host on CPU devices): the voxels' tsdf alone, one short
// each (x fastest, then one more entry), which the integration kernels keep equal to the voxels'
// and the raycast reads: a trilinear pair along x is one 32-bit read per lane instead of two
// 16-bit ones, each converted to float on its own (cpu/tsdf_plane.h is kfusion-cpp's). Without
// it (GPUs) the kernels take a placeholder buffer and do not touch it.
__kernel void fill_plane(__global short* plane, __global const short2* volume, const uint count) {
  const uint i = get_global_id(0);
  if (i < count) plane[i] = volume[i].x;
}

// Depth to metres (every ratio-th raw pixel) with the sensor's scale, into an image with a
// border of BILATERAL_RADIUS pixels that repeats the edge pixels (clamped reads): `size` is the
// image's, the work-items cover the padded image.
__kernel void depth_to_metres(__global float* out, const uint2 size, __global const ushort* raw,
                              const uint raw_stride, const int ratio, const float metres_per_unit) {
  const int px = get_global_id(0), py = get_global_id(1);
  const int PW = size.x + 2 * BILATERAL_RADIUS, PH = size.y + 2 * BILATERAL_RADIUS;
  if (px >= PW || py >= PH) return;
  const int x = clamp(px - BILATERAL_RADIUS, 0, (int)size.x - 1), y = clamp(py - BILATERAL_RADIUS, 0, (int)size.y - 1);
  out[px + py * PW] = (float)raw[x * ratio + y * ratio * raw_stride] * metres_per_unit;
}

// e^x for x <= 0 (x below -86 taken as -86): core/exp_negative.h, the same steps, 16 lanes.
INLINE float16 exp_negative16(const float16 x) {
  const float16 xc = fmax(x, -86.0f);
  const float16 k = convert_float16(convert_int16_rtz(xc * 1.44269504088896341f - 0.5f));
  const float16 r = (xc - k * 0.693359375f) - k * -2.12194440e-4f;
  const float16 r2 = r * r;
  const float16 p = ((((((1.9875691500e-4f * r + 1.3981999507e-3f) * r + 8.3334519073e-3f) * r + 4.1665795894e-2f) * r +
                       1.6666665459e-1f) * r + 5.0000001201e-1f) * r2 + r) + 1.0f;
  return p * as_float16((convert_int16(k) + 127) << 23);
}

// Pixels x0 .. x0 + 15 of a filtered row, those inside the row (W pixels) at its end.
INLINE void store_filtered(const float16 q, const int x0, const int W, __global float* row) {
  if (x0 + 16 <= W) {
    store_float16(q, row + x0);
  } else {
    const float lanes[16] = {q.s0, q.s1, q.s2, q.s3, q.s4, q.s5, q.s6, q.s7,
                             q.s8, q.s9, q.sa, q.sb, q.sc, q.sd, q.se, q.sf};
    for (int i = 0; x0 + i < W; ++i) row[x0 + i] = lanes[i];
  }
}

// The bilateral filter, 16 consecutive pixels of a row per work-item (PoCL does not vectorise
// across work-items here; explicit vectors it does), over the padded image of
// depth_to_metres so every window is a plain 5x5 read. A tap without depth weighs 0 (a factor,
// as on the CPU: adding 0 is skipping it). The buffer `in` has 16 floats of slack at its end
// for the last row's reads past the image.
__kernel void bilateral_filter(__global float* out, __global const float* in, const uint2 size,
                               __constant float* gaussian) {
  const int x0 = get_global_id(0) * 16, y = get_global_id(1);
  const int W = size.x, H = size.y, PW = W + 2 * BILATERAL_RADIUS;
  if (x0 >= W || y >= H) return;
  __global const float* centre = in + (x0 + BILATERAL_RADIUS) + (y + BILATERAL_RADIUS) * PW;
  const float16 c = vload16(0, centre);
  const float inv_2ed2 = 1.0f / (2 * BILATERAL_DELTA * BILATERAL_DELTA);
  float16 sum = 0, t = 0;
  for (int dy = -BILATERAL_RADIUS; dy <= BILATERAL_RADIUS; ++dy) {
    const float gy = gaussian[dy + BILATERAL_RADIUS];
    for (int dx = -BILATERAL_RADIUS; dx <= BILATERAL_RADIUS; ++dx) {
      const float16 v = vload16(0, centre + dx + dy * PW);
      const float16 d = v - c;
      const float16 w = (gy * gaussian[dx + BILATERAL_RADIUS]) * exp_negative16(-d * d * inv_2ed2) *
                        select((float16)0.0f, (float16)1.0f, v > 0);
      sum += w * v;
      t += w;
    }
  }
  store_filtered(select((float16)0.0f, sum / t, c > 0), x0, W, out + y * W);
}

#ifdef RUN_SPLIT
// The bilateral filter on CPU devices (RUN_SPLIT), with each range weight computed once for the
// two pixels it serves, as kfusion-cpp's cpu/depth_filter.cpp: exp(-d^2 / 2 e_d^2) of a pixel
// and the one at forward offset f (a tap after the window's centre) is also the second pixel's
// weight for the mirror tap -f (the same square), so a pixel takes 12 exps, not 25 (24 and
// e^0). A unit is a band of BILATERAL_BAND rows; its work-item keeps a ring of the range
// weights of 3 rows (a row's taps read its own row's and the 2 rows' above it) in its scratch,
// and computes the 2 rows above the band again. The taps are added in the same order as by
// bilateral_filter above, each weight the same bits: the same output.
#define BILATERAL_BAND 12
#define BILATERAL_TAPS (2 * BILATERAL_RADIUS + 1)
#define BILATERAL_FORWARD ((BILATERAL_TAPS * BILATERAL_TAPS - 1) / 2)
#define BILATERAL_RING_ROWS (BILATERAL_RADIUS + 1)
// The range weights of padded row `row` (column 0 of the image at row[0]) for the forward
// offsets, each array of `rw` floats with column q at q + BILATERAL_RADIUS, over the columns its
// two uses read (q = p and q = p - f); whole vectors, so up to 15 more columns, which the
// arrays' stride and the input's slack hold and nothing reads.
INLINE void range_weights_row(__global const float* row, const int PW, const int W, const int rw,
                              __global float* weights) {
  const float inv_2ed2 = 1.0f / (2 * BILATERAL_DELTA * BILATERAL_DELTA);
  for (int f = 0; f < BILATERAL_FORWARD; ++f) {
    const int i = BILATERAL_FORWARD + 1 + f;
    const int dy = i / BILATERAL_TAPS - BILATERAL_RADIUS, dx = i % BILATERAL_TAPS - BILATERAL_RADIUS;
    __global const float* other = row + dy * PW + dx;
    __global float* out = weights + f * rw + BILATERAL_RADIUS;
    const int lo = dx >= 0 ? -dx : 0, hi = dx >= 0 ? W : W - dx;
    for (int q = lo; q < hi; q += 16) {
      const float16 d = vload16(0, other + q) - vload16(0, row + q);
      store_float16(exp_negative16(-d * d * inv_2ed2), out + q);
    }
  }
}

__kernel void bilateral_bands(__global float* out, __global const float* in, const uint2 size,
                              __constant float* gaussian, __global float* scratch, __global int* claim) {
  const int W = size.x, H = size.y, PW = W + 2 * BILATERAL_RADIUS;
  const int rw = PW + 16;  // a weight array's stride (range_weights_row's whole vectors)
  __global float* ring = scratch + get_global_id(0) * (BILATERAL_RING_ROWS * BILATERAL_FORWARD * rw + 16);
  // The taps' spatial weights, g_dy g_dx as bilateral_filter multiplies them.
  float g[BILATERAL_TAPS * BILATERAL_TAPS];
  for (int i = 0; i < BILATERAL_TAPS * BILATERAL_TAPS; ++i) g[i] = gaussian[i / BILATERAL_TAPS] * gaussian[i % BILATERAL_TAPS];
  const int units = (H + BILATERAL_BAND - 1) / BILATERAL_BAND;
  const int home = split_home(claim);
  for (int u; (u = split_take(claim, home, units)) >= 0;) {
    const int y0 = u * BILATERAL_BAND, y1 = min(H, y0 + BILATERAL_BAND);
    for (int y = y0 - BILATERAL_RADIUS; y < y1; ++y) {
      // Row y's weights (y >= -BILATERAL_RADIUS: the padded rows above the image too).
      __global const float* row = in + (y + BILATERAL_RADIUS) * PW + BILATERAL_RADIUS;
      range_weights_row(row, PW, W, rw,
                        ring + ((y + BILATERAL_RADIUS) % BILATERAL_RING_ROWS) * BILATERAL_FORWARD * rw);
      if (y < y0) continue;
      // The weights of rows y - 2, y - 1 and y (row r in ring slot (r + 2) % 3), column 0 of
      // each array at [0].
      __global const float* wrow[BILATERAL_RING_ROWS];
      for (int j = 0; j < BILATERAL_RING_ROWS; ++j)
        wrow[j] = ring + ((y + j) % BILATERAL_RING_ROWS) * BILATERAL_FORWARD * rw + BILATERAL_RADIUS;
      for (int x0 = 0; x0 < W; x0 += 16) {
        const float16 c = vload16(0, row + x0);
        float16 sum = 0, t = 0;
#pragma unroll
        for (int dy = -BILATERAL_RADIUS; dy <= BILATERAL_RADIUS; ++dy) {
#pragma unroll
          for (int dx = -BILATERAL_RADIUS; dx <= BILATERAL_RADIUS; ++dx) {
            const int i = (dy + BILATERAL_RADIUS) * BILATERAL_TAPS + dx + BILATERAL_RADIUS;
            const float16 v = vload16(0, row + dx + dy * PW + x0);
            // Tap i's range weight: the centre's is 1; a tap after the centre is forward
            // offset f of this row at column x; one before it (offset -f) is offset f of row
            // y + dy at column x + dx.
            float16 e = 1.0f;
            if (i > BILATERAL_FORWARD)
              e = vload16(0, wrow[BILATERAL_RADIUS] + (i - BILATERAL_FORWARD - 1) * rw + x0);
            else if (i < BILATERAL_FORWARD)
              e = vload16(0, wrow[BILATERAL_RADIUS + dy] + (BILATERAL_FORWARD - 1 - i) * rw + dx + x0);
            const float16 w = g[i] * e * select((float16)0.0f, (float16)1.0f, v > 0);
            sum += w * v;
            t += w;
          }
        }
        store_filtered(select((float16)0.0f, sum / t, c > 0), x0, W, out + y * W);
      }
    }
  }
  split_done(claim);
}
#endif

// Half-size depth: the mean of the 2x2 block's depths within 3 * BILATERAL_DELTA of its first.
// 16 output pixels of a row per work-item in float16 (as depth_to_vertex below), the row's last
// ones past its last multiple of 16 one at a time, with the same operations.
INLINE float half_sample_pixel(const float v0, const float v1, const float v2, const float v3) {
  const float v[4] = {v0, v1, v2, v3};
  float sum = 0, n = 0;
  for (int i = 0; i < 4; ++i)
    if (v[i] > 0 && fabs(v[i] - v0) < 3 * BILATERAL_DELTA) {
      sum += v[i];
      n += 1;
    }
  return v0 > 0 ? sum / n : 0.0f;
}
// Pixels x0 .. x0 + 15 (fewer at the row's end) of a half-sampled row from the finer level's
// rows `top` and `bottom` below it.
INLINE void half_sample_chunk(__global const float* top, __global const float* bottom, const int x0, const int W,
                              __global float* out) {
  if (x0 + 16 > W) {
    for (int x = x0; x < W; ++x) out[x] = half_sample_pixel(top[2 * x], top[2 * x + 1], bottom[2 * x], bottom[2 * x + 1]);
    return;
  }
  const uint16 even = (uint16)(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30), odd = even + 1;
  const float16 t0 = vload16(0, top + 2 * x0), t1 = vload16(1, top + 2 * x0);
  const float16 b0 = vload16(0, bottom + 2 * x0), b1 = vload16(1, bottom + 2 * x0);
  const float16 v[4] = {shuffle2(t0, t1, even), shuffle2(t0, t1, odd), shuffle2(b0, b1, even), shuffle2(b0, b1, odd)};
  float16 sum = 0, n = 0;
  for (int i = 0; i < 4; ++i) {
    const int16 in_range = (v[i] > 0) & (fabs(v[i] - v[0]) < 3 * BILATERAL_DELTA);
    sum += select((float16)0.0f, v[i], in_range);
    n += select((float16)0.0f, (float16)1.0f, in_range);
  }
  store_float16(select((float16)0.0f, sum / n, v[0] > 0), out + x0);
}
__kernel void half_sample(__global float* out, const uint2 size, __global const float* in) {
  const int x0 = get_global_id(0) * 16, y = get_global_id(1);
  const int W = size.x, H = size.y;
  if (x0 >= W || y >= H) return;
  __global const float* top = in + 2 * y * 2 * W;
  half_sample_chunk(top, top + 2 * W, x0, W, out + y * W);
}

// depth_to_vertex and vertex_to_normal take 16 pixels of a row per work-item in float16 (PoCL
// runs a work-item's code as written, one pixel's few operations each otherwise); a row's last
// pixels, past its last multiple of 16, one at a time with the same operations.
INLINE float3 pixel_vertex(const float z, const int x, const int y, const float4 k) {
  return z > 0 ? (float3)(z * ((float)x - k.z) / k.x, z * ((float)y - k.w) / k.y, z) : (float3)(0, 0, 0);
}
// 16 consecutive float3 starting at element p0, as three float16: three vector loads, then
// shuffles (load3_lanes' 48 scalar loads were half of track_reduce's time on PoCL).
INLINE void load3_run(__global const float* a, const int p0, float16* x, float16* y, float16* z) {
  const float16 c0 = vload16(0, a + 3 * p0), c1 = vload16(1, a + 3 * p0), c2 = vload16(2, a + 3 * p0);
  *x = (float16)(c0.s0, c0.s3, c0.s6, c0.s9, c0.sc, c0.sf, c1.s2, c1.s5, c1.s8, c1.sb, c1.se, c2.s1, c2.s4, c2.s7, c2.sa, c2.sd);
  *y = (float16)(c0.s1, c0.s4, c0.s7, c0.sa, c0.sd, c1.s0, c1.s3, c1.s6, c1.s9, c1.sc, c1.sf, c2.s2, c2.s5, c2.s8, c2.sb, c2.se);
  *z = (float16)(c0.s2, c0.s5, c0.s8, c0.sb, c0.se, c1.s1, c1.s4, c1.s7, c1.sa, c1.sd, c2.s0, c2.s3, c2.s6, c2.s9, c2.sc, c2.sf);
}
// And back: 16 float3 from their x, y and z lanes to consecutive elements from p0 on.
INLINE void store3_run(__global float* a, const int p0, const float16 x, const float16 y, const float16 z) {
  // Output element j of part q is component (16q + j) % 3 of pixel (16q + j) / 3: first from
  // x|y (indices 0-31), then z's (16 + pixel) where the component is 2.
  const float16 o0 = shuffle2(shuffle2(x, y, (uint16)(0, 16, 0, 1, 17, 0, 2, 18, 0, 3, 19, 0, 4, 20, 0, 5)), z,
                              (uint16)(0, 1, 16, 3, 4, 17, 6, 7, 18, 9, 10, 19, 12, 13, 20, 15));
  const float16 o1 = shuffle2(shuffle2(x, y, (uint16)(21, 0, 6, 22, 0, 7, 23, 0, 8, 24, 0, 9, 25, 0, 10, 26)), z,
                              (uint16)(0, 21, 2, 3, 22, 5, 6, 23, 8, 9, 24, 11, 12, 25, 14, 15));
  const float16 o2 = shuffle2(shuffle2(x, y, (uint16)(0, 11, 27, 0, 12, 28, 0, 13, 29, 0, 14, 30, 0, 15, 31, 0)), z,
                              (uint16)(26, 1, 2, 27, 4, 5, 28, 7, 8, 29, 10, 11, 30, 13, 14, 31));
  store_float16(o0, a + 3 * p0);
  store_float16(o1, a + 3 * p0 + 16);
  store_float16(o2, a + 3 * p0 + 32);
}

// Pixels x0 .. x0 + 15 (fewer at the row's end) of vertex row y (`out`, packed float3) from its
// depth row.
INLINE void vertex_chunk(__global const float* depth, const int x0, const int y, const int W, const float4 k,
                         __global float* out) {
  if (x0 + 16 > W) {
    for (int x = x0; x < W; ++x) vstore3(pixel_vertex(depth[x], x, y, k), x, out);
    return;
  }
  const float16 z = vload16(0, depth + x0);
  const float16 xf = convert_float16(x0 + (int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
  const int16 valid = z > 0;
  store3_run(out, x0, select((float16)0.0f, z * (xf - k.z) / k.x, valid),
             select((float16)0.0f, z * ((float)y - k.w) / k.y, valid), select((float16)0.0f, z, valid));
}
__kernel void depth_to_vertex(__global float* vertex, const uint2 size, __global const float* depth,
                              const float4 k /* fx fy cx cy */) {
  const int x0 = get_global_id(0) * 16, y = get_global_id(1);
  const int W = size.x, H = size.y;
  if (x0 >= W || y >= H) return;
  vertex_chunk(depth + y * W, x0, y, W, k, vertex + 3 * y * W);
}

// The normal from the vertices left/right and above/below (clamped at the image's edges).
INLINE float3 pixel_normal(const float3 c, const float3 l, const float3 r, const float3 u, const float3 d) {
  if (!(c.z > 0 && l.z > 0 && r.z > 0 && u.z > 0 && d.z > 0)) return (float3)(INVALID_NORMAL, 0, 0);
  const float3 dyv = d - u, dxv = r - l;
  const float3 n = (float3)(dyv.y * dxv.z - dyv.z * dxv.y, dyv.z * dxv.x - dyv.x * dxv.z,
                            dyv.x * dxv.y - dyv.y * dxv.x);
  const float len = sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  return len > 0 ? n * (1.0f / len) : (float3)(INVALID_NORMAL, 0, 0);
}

// Pixels x0 .. x0 + 15 (fewer at the row's end) of a normal row (`out`) from the vertex rows
// above, at and below it (each packed float3; clamped at the image's edges by the caller).
INLINE void normal_chunk(__global const float* up, __global const float* row, __global const float* down, const int x0,
                         const int W, __global float* out) {
  if (x0 + 16 > W) {  // a row's last pixels past its last multiple of 16
    for (int x = x0; x < W; ++x)
      vstore3(pixel_normal(vload3(x, row), vload3(max(x - 1, 0), row), vload3(min(x + 1, W - 1), row), vload3(x, up),
                           vload3(x, down)),
              x, out);
    return;
  }
  float16 cx, cy, cz, lx, ly, lz, rx, ry, rz, ux, uy, uz, dx, dy, dz;
  load3_run(row, x0, &cx, &cy, &cz);
  // The neighbours left and right; at the row's ends the pixel itself (clamped), moved in from
  // the centre's lanes (one pixel at a time in the scalar form, these were 2 of a level-2 row's
  // 5 vectors).
  if (x0 == 0) {
    const uint16 left = (uint16)(0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14);
    lx = shuffle(cx, left), ly = shuffle(cy, left), lz = shuffle(cz, left);
  } else {
    load3_run(row, x0 - 1, &lx, &ly, &lz);
  }
  if (x0 + 16 == W) {
    const uint16 right = (uint16)(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 15);
    rx = shuffle(cx, right), ry = shuffle(cy, right), rz = shuffle(cz, right);
  } else {
    load3_run(row, x0 + 1, &rx, &ry, &rz);
  }
  load3_run(up, x0, &ux, &uy, &uz);
  load3_run(down, x0, &dx, &dy, &dz);
  const int16 valid = (cz > 0) & (lz > 0) & (rz > 0) & (uz > 0) & (dz > 0);
  const float16 ax = dx - ux, ay = dy - uy, az = dz - uz;  // dyv
  const float16 bx = rx - lx, by = ry - ly, bz = rz - lz;  // dxv
  const float16 nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
  const float16 len = sqrt(nx * nx + ny * ny + nz * nz);
  const int16 ok = valid & (len > 0);
  const float16 inv = 1.0f / len;
  store3_run(out, x0, select((float16)INVALID_NORMAL, nx * inv, ok), select((float16)0.0f, ny * inv, ok),
             select((float16)0.0f, nz * inv, ok));
}
__kernel void vertex_to_normal(__global float* normal, const uint2 size, __global const float* vertex) {
  const int x0 = get_global_id(0) * 16, y = get_global_id(1);
  const int W = size.x, H = size.y;
  if (x0 >= W || y >= H) return;
  normal_chunk(vertex + 3 * max(y - 1, 0) * W, vertex + 3 * y * W, vertex + 3 * min(y + 1, H - 1) * W, x0, W,
               normal + 3 * y * W);
}

#ifdef RUN_SPLIT
// The pyramid and its maps in one launch on CPU devices, instead of the eight above (on PoCL
// most of their time went in starting and ending eight short launches). A
// unit is a band of rows of every level: the coarsest level's rows [u B, u B + B) (B =
// PYRAMID_BAND) and the finer levels' rows over them, level l's [a_l, b_l) = [u B 2^(2-l), ...),
// the last unit's to the image's end. No unit reads what another writes, so there is no
// barrier: the rows beside a band that its normals and coarser rows need (its halo: the depth
// of two rows either side at level 1 and one at level 2, the vertices of one row either side
// at every level) it computes again into its own scratch, with the same operations, so they
// hold the values their own unit writes. (Three levels: kPyramidLevels.)
#ifndef PYRAMID_BAND
#define PYRAMID_BAND 2
#endif
// Row r of a level: in the band [a, b), row r of the level's buffer `own`; else one of the
// band's halo rows in `halo`: the `below` rows before a, then the rows from b on. Rows of
// `width` floats.
INLINE __global float* band_row(__global float* own, __global float* halo, const int r, const int a, const int b,
                                const int below, const int width) {
  if (r >= a && r < b) return own + r * width;
  return halo + (r < a ? r - (a - below) : below + r - b) * width;
}
// Depth row r of level l for a band (levels 1 and 2 as band_row gives them; level 0's rows
// are all in depth0, the preprocessing's output).
INLINE __global float* band_depth_row(__global float* depth0, __global float* own, __global float* halo, const int l,
                                      const int r, const int a, const int b, const int below, const int width) {
  return l == 0 ? depth0 + r * width : band_row(own, halo, r, a, b, below, width);
}

__kernel void pyramid_bands(__global float* depth0, __global float* depth1, __global float* depth2,
                            __global float* vertex0, __global float* vertex1, __global float* vertex2,
                            __global float* normal0, __global float* normal1, __global float* normal2,
                            const uint2 size0, const uint2 size1, const uint2 size2, const float4 k0,
                            const float4 k1, const float4 k2, __global float* scratch, __global int* claim) {
  __global float* depth[3] = {depth0, depth1, depth2};
  __global float* vertex[3] = {vertex0, vertex1, vertex2};
  __global float* normal[3] = {normal0, normal1, normal2};
  const int W[3] = {size0.x, size1.x, size2.x}, H[3] = {size0.y, size1.y, size2.y};
  const float4 k[3] = {k0, k1, k2};
  // This work-item's scratch: the halo depth rows of levels 1 (4) and 2 (2), then each level's
  // 2 halo vertex rows (the host allocates as much per work-item).
  __global float* mine = scratch + get_global_id(0) * (4 * W[1] + 2 * W[2] + 6 * (W[0] + W[1] + W[2]));
  __global float* halo_depth[3] = {0, mine, mine + 4 * W[1]};  // (level 0 has none: depth0 is whole)
  __global float* halo_vertex[3];
  halo_vertex[0] = mine + 4 * W[1] + 2 * W[2];
  halo_vertex[1] = halo_vertex[0] + 6 * W[0];
  halo_vertex[2] = halo_vertex[1] + 6 * W[1];
  const int depth_below[3] = {0, 2, 1};
  const int units = max(H[2] / PYRAMID_BAND, 1);
  const int home = split_home(claim);
  for (int u; (u = split_take(claim, home, units)) >= 0;) {
    int a[3], b[3];
    for (int l = 0; l < 3; ++l) {
      a[l] = (u * PYRAMID_BAND) << (2 - l);
      b[l] = u == units - 1 ? H[l] : ((u + 1) * PYRAMID_BAND) << (2 - l);
    }
    // Levels 1 and 2: the band's depth rows and their halo rows, each from two rows of the
    // level above (which this unit has: a band's rows and halo at level l + 1 come from rows of
    // its band and halo at level l).
    for (int l = 1; l < 3; ++l)
      for (int r = max(0, a[l] - depth_below[l]); r <= min(H[l] - 1, b[l] - 1 + depth_below[l]); ++r) {
        __global float* out = band_row(depth[l], halo_depth[l], r, a[l], b[l], depth_below[l], W[l]);
        __global const float* top = band_depth_row(depth0, depth[l - 1], halo_depth[l - 1], l - 1, 2 * r, a[l - 1],
                                                   b[l - 1], depth_below[l - 1], W[l - 1]);
        __global const float* bottom = band_depth_row(depth0, depth[l - 1], halo_depth[l - 1], l - 1, 2 * r + 1,
                                                      a[l - 1], b[l - 1], depth_below[l - 1], W[l - 1]);
        for (int x0 = 0; x0 < W[l]; x0 += 16) half_sample_chunk(top, bottom, x0, W[l], out);
      }
    for (int l = 0; l < 3; ++l) {
      // The band's vertex rows and the one either side, then its normals.
      for (int r = max(0, a[l] - 1); r <= min(H[l] - 1, b[l]); ++r) {
        __global const float* d =
            band_depth_row(depth0, depth[l], halo_depth[l], l, r, a[l], b[l], depth_below[l], W[l]);
        __global float* out = band_row(vertex[l], halo_vertex[l], r, a[l], b[l], 1, 3 * W[l]);
        for (int x0 = 0; x0 < W[l]; x0 += 16) vertex_chunk(d, x0, r, W[l], k[l], out);
      }
      for (int y = a[l]; y < b[l]; ++y) {
        __global const float* up = band_row(vertex[l], halo_vertex[l], max(y - 1, 0), a[l], b[l], 1, 3 * W[l]);
        __global const float* down = band_row(vertex[l], halo_vertex[l], min(y + 1, H[l] - 1), a[l], b[l], 1, 3 * W[l]);
        for (int x0 = 0; x0 < W[l]; x0 += 16)
          normal_chunk(up, vertex[l] + 3 * y * W[l], down, x0, W[l], normal[l] + 3 * y * W[l]);
      }
    }
  }
  split_done(claim);
}
#endif

// 16 float3 of a packed float3 array at per-lane indices, as three float16 (x, y, z). (Built
// lane by lane, as the raycast's reads below are, this was slower here.)
INLINE void load3_lanes(__global const float* a, const int16 index, float16* x, float16* y, float16* z) {
#ifdef KFUSION_GATHER
  const int16 q3 = index * 3;
  *x = as_float16(GATHER32(a, q3, 4));
  *y = as_float16(GATHER32(a + 1, q3, 4));
  *z = as_float16(GATHER32(a + 2, q3, 4));
#else
  int q[16];
  float xs[16], ys[16], zs[16];
  vstore16(index, 0, q);
  for (int i = 0; i < 16; ++i) {
    const float3 v = vload3(q[i], a);
    xs[i] = v.x;
    ys[i] = v.y;
    zs[i] = v.z;
  }
  *x = vload16(0, xs);
  *y = vload16(0, ys);
  *z = vload16(0, zs);
#endif
}

// The 28 sums of products of the ICP terms J (6) and e of TRACK_CHUNK steps, one sum at a time:
// s[0] += e e, s[1..6] += J_i e, s[7..27] += J_i J_j (i <= j), each over the steps in order, so
// every sum adds the same products in the same order whatever TRACK_CHUNK is. On CPU devices
// the host sets TRACK_CHUNK to 16, so the accumulators are loaded and stored once per 16 steps
// instead of being live across every step (32 float16 of them fill AVX-512's 32 registers;
// shorter chunks were no better). GPUs keep 1 (a step at a time, no private array).
#ifndef TRACK_CHUNK
#define TRACK_CHUNK 1
#endif
INLINE void add_products(float16* s, float16 (*terms)[TRACK_CHUNK]) {
  float16 a = s[0];
  for (int t = 0; t < TRACK_CHUNK; ++t) a += terms[6][t] * terms[6][t];
  s[0] = a;
  for (int i = 0; i < 6; ++i) {
    a = s[1 + i];
    for (int t = 0; t < TRACK_CHUNK; ++t) a += terms[i][t] * terms[6][t];
    s[1 + i] = a;
  }
  int k = 7;
  for (int i = 0; i < 6; ++i)
    for (int j = i; j < 6; ++j, ++k) {
      a = s[k];
      for (int t = 0; t < TRACK_CHUNK; ++t) a += terms[i][t] * terms[j][t];
      s[k] = a;
    }
}

#ifdef ICP_ON_DEVICE
// The ICP loop on the device (the host's ICP_ON_DEVICE, where the device has fp64): after each
// track_reduce, icp_update does what Pipeline::track does on the host between two iterations
// (core/pipeline.cpp, core/pose_math.cpp), in double precision, so the iterations queue without
// a synchronous round trip to the host each.
#pragma OPENCL EXTENSION cl_khr_fp64 : enable

// Mirrors the host's IcpDeviceState (opencl_backend.cpp).
typedef struct {
  double pose[16];              // camera to volume, row-major: in before the loop, out after it
  double sums[REDUCTION_SIZE];  // the last level-0 iteration's sums (the pose check's)
  double threshold;             // a level ends when |xi| < threshold
  int have_level0;              // whether a level-0 iteration ran
  int pad[3];
} IcpState;

// solve_icp_step(): the normal equations from the sums, Eigen's LDLT of them (left-looking, each
// step pivoting on the largest remaining diagonal entry as the input has it), the same rejections
// (fewer than 6 inliers, a failed factorisation, pivots below 1e-12 of the largest, a result
// that is not finite), and the solve. Equal to the host's to rounding (Eigen's sums may associate
// differently).
inline bool icp_step(const double* s, double* xi) {
  double A[6][6], b[6];
  int k = 7;
  for (int r = 0; r < 6; ++r) {
    b[r] = s[1 + r];
    for (int c = r; c < 6; ++c, ++k) A[r][c] = A[c][r] = s[k];
  }
  if (!(s[28] >= 6)) return false;
  int transposition[6];
  for (int j = 0; j < 6; ++j) {
    int p = j;  // the first of the largest, as Eigen's maxCoeff
    for (int i = j + 1; i < 6; ++i)
      if (fabs(A[i][i]) > fabs(A[p][p])) p = i;
    transposition[j] = p;
    if (p != j) {  // swap j and p in the lower triangle
      for (int c = 0; c < j; ++c) { const double t = A[j][c]; A[j][c] = A[p][c]; A[p][c] = t; }
      for (int r = p + 1; r < 6; ++r) { const double t = A[r][j]; A[r][j] = A[r][p]; A[r][p] = t; }
      { const double t = A[j][j]; A[j][j] = A[p][p]; A[p][p] = t; }
      for (int i = j + 1; i < p; ++i) { const double t = A[i][j]; A[i][j] = A[p][i]; A[p][i] = t; }
    }
    double temp[6];
    for (int c = 0; c < j; ++c) temp[c] = A[c][c] * A[j][c];
    double d = 0;
    for (int c = 0; c < j; ++c) d += A[j][c] * temp[c];
    A[j][j] -= d;
    for (int r = j + 1; r < 6; ++r) {
      double e = 0;
      for (int c = 0; c < j; ++c) e += A[r][c] * temp[c];
      A[r][j] -= e;
    }
    const double pivot = A[j][j];
    if (j == 0 && !(fabs(pivot) > 0)) return false;  // a zero diagonal: no pivot passes the test below
    for (int r = j + 1; r < 6; ++r) {
      if (fabs(pivot) > 0) A[r][j] /= pivot;
      else if (A[r][j] != 0) return false;  // Eigen's NumericalIssue
    }
  }
  double dmax = 0, dmin = A[0][0];
  for (int j = 0; j < 6; ++j) {
    if (isnan(A[j][j])) return false;
    dmax = fmax(dmax, fabs(A[j][j]));
    dmin = fmin(dmin, A[j][j]);
  }
  if (!(dmin > dmax * 1e-12)) return false;
  double x[6];
  for (int j = 0; j < 6; ++j) x[j] = b[j];
  for (int j = 0; j < 6; ++j) { const double t = x[j]; x[j] = x[transposition[j]]; x[transposition[j]] = t; }
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < r; ++c) x[r] -= A[r][c] * x[c];
  for (int r = 0; r < 6; ++r) x[r] /= A[r][r];
  for (int r = 5; r >= 0; --r)
    for (int c = r + 1; c < 6; ++c) x[r] -= A[c][r] * x[c];
  for (int j = 5; j >= 0; --j) { const double t = x[j]; x[j] = x[transposition[j]]; x[transposition[j]] = t; }
  for (int j = 0; j < 6; ++j) {
    if (!isfinite(x[j])) return false;
    xi[j] = x[j];
  }
  return true;
}

// se3_exp() of core/pose_math.cpp: xi = (v, w) to a 4x4 rigid transform, row-major; R = I + a W +
// (b W) W and V = I + b W + (c W) W, or I + W and I + W / 2 where |w| <= 1e-12.
inline void icp_exp(const double* xi, double* T) {
  const double wx = xi[3], wy = xi[4], wz = xi[5];
  const double theta = sqrt(wx * wx + wy * wy + wz * wz);
  const double W[3][3] = {{0, -wz, wy}, {wz, 0, -wx}, {-wy, wx, 0}};
  double ra = 1, rb = 0, va = 0.5, vb = 0;
  if (theta > 1e-12) {
    ra = sin(theta) / theta;
    rb = (1 - cos(theta)) / (theta * theta);
    va = rb;
    vb = (1 - ra) / (theta * theta);
  }
  for (int r = 0; r < 3; ++r) {
    double t = 0;
    for (int c = 0; c < 3; ++c) {
      const double rw = rb * W[r][0] * W[0][c] + rb * W[r][1] * W[1][c] + rb * W[r][2] * W[2][c];
      const double vw = vb * W[r][0] * W[0][c] + vb * W[r][1] * W[1][c] + vb * W[r][2] * W[2][c];
      const double id = r == c ? 1 : 0;
      T[4 * r + c] = id + (ra * W[r][c] + rw);
      t += (id + (va * W[r][c] + vw)) * xi[c];
    }
    T[4 * r + 3] = t;
  }
  T[12] = T[13] = T[14] = 0;
  T[15] = 1;
}

// What the host loop does after an iteration's track_reduce: the partial sums added in double
// (in the host's order), the step solved, the pose moved by it, and stop[level] set where the host
// loop breaks (a failed solve, or |xi| < threshold).
INLINE void icp_update(__global const float* partial, const int items, __global IcpState* state,
                       __global Mat4* pose_buffer, __global int* stop, const int level) {
  double s[REDUCTION_SIZE];
  for (int j = 0; j < REDUCTION_SIZE; ++j) s[j] = 0;
  for (int i = 0; i < items; ++i)
    for (int j = 0; j < REDUCTION_SIZE; ++j) s[j] += partial[i * REDUCTION_SIZE + j];
  if (level == 0) {
    for (int j = 0; j < REDUCTION_SIZE; ++j) state->sums[j] = s[j];
    state->have_level0 = 1;
  }
  double xi[6];
  if (!icp_step(s, xi)) {
    stop[level] = 1;
    return;
  }
  double E[16], P[16];
  icp_exp(xi, E);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      P[4 * r + c] = E[4 * r] * state->pose[c] + E[4 * r + 1] * state->pose[4 + c] + E[4 * r + 2] * state->pose[8 + c] +
                     E[4 * r + 3] * state->pose[12 + c];
  Mat4 f;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) state->pose[4 * r + c] = P[4 * r + c];
    f.r[r] = (float4)((float)P[4 * r], (float)P[4 * r + 1], (float)P[4 * r + 2], (float)P[4 * r + 3]);
  }
  *pose_buffer = f;
  double norm2 = 0;
  for (int j = 0; j < 6; ++j) norm2 += xi[j] * xi[j];
  if (sqrt(norm2) < state->threshold) stop[level] = 1;
}

// icp_update() as a kernel of one work-item, queued after each track_reduce (where track_reduce
// does not run it itself: ICP_SOLVE_IN_TRACK).
__kernel void icp_solve(__global const float* partial, const int items, __global uchar* icp_state,
                        __global Mat4* pose_buffer, __global int* stop, const int level) {
  if (stop[level]) return;
  icp_update(partial, items, (__global IcpState*)icp_state, pose_buffer, stop, level);
}
#endif

// ICP association and its reduction in one pass: each work-item sums the 32 values over a
// strided set of pixels (no local memory, no barriers, so PoCL keeps its fast work-group
// method); the host adds the per-item partial sums in double. 16 consecutive pixels per step of
// a work-item (PoCL does not vectorise across work-items here). Every pixel runs every test (masks, no early
// exit); a rejected pixel's error and Jacobian are selected to 0, so it adds exactly 0 to the
// sums, whose 16 lanes are added at the end. Outside the image the reference pixel 0 is read
// (and does not count). The pose is read from a buffer, which icp_solve updates when the ICP loop
// runs on the device; stop[level] set (by icp_solve: the level converged or its solve failed)
// makes the launch a no-op, so the host can queue a level's every iteration up front.
// Work-item (or, with RUN_SPLIT, unit) gid of items of track_reduce: its steps' sums, written
// to partial[gid * REDUCTION_SIZE ..].
INLINE void track_item(__global float* partial, const int gid, const int items, const uint2 size,
                       __global const float* in_vertex, __global const float* in_normal, const uint2 ref_size,
                       __global const float* ref_vertex, __global const float* ref_normal, const Mat4 pose,
                       const Mat4 view) {
  const int n = size.x * size.y;
  const int16 lane = (int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const float max_u = (float)(ref_size.x - 1), max_v = (float)(ref_size.y - 1);
  float16 s[REDUCTION_SIZE];
  for (int i = 0; i < REDUCTION_SIZE; ++i) s[i] = 0;
  float16 terms[7][TRACK_CHUNK];  // J and e of the chunk's steps
  int t = 0;
  // Which steps of 16 pixels the work-item takes: on GPUs every items-th (neighbouring
  // work-items read neighbouring pixels at once); with TRACK_CONTIGUOUS (the host's choice on
  // CPU devices, which run a work-item's steps one after another on one core) a run of
  // consecutive steps, so the maps are read in order (the strided form jumped items * 192
  // bytes per step, past what the hardware prefetchers follow).
  const int steps = (n + 15) / 16;
#ifdef TRACK_CONTIGUOUS
  const int per_item = (steps + items - 1) / items;
  const int first_step = gid * per_item, end_step = min(steps, first_step + per_item), step_stride = 1;
#else
  const int first_step = gid, end_step = steps, step_stride = items;
#endif
  for (int st = first_step; st < end_step; st += step_stride) {
    const int p0 = st * 16;
    const int16 p = p0 + lane;
    const int16 valid = p < n;
    const int16 pc = select((int16)(n - 1), p, valid);  // lanes past the end read the last pixel
    float16 nx, ny, nz, vx, vy, vz;
    if (p0 + 16 <= n) {
      load3_run(in_normal, p0, &nx, &ny, &nz);
      load3_run(in_vertex, p0, &vx, &vy, &vz);
    } else {
      load3_lanes(in_normal, pc, &nx, &ny, &nz);
      load3_lanes(in_vertex, pc, &vx, &vy, &vz);
    }
    // pv = pose * v, pp = view * pv (xform's arithmetic)
    const float16 pvx = pose.r[0].x * vx + pose.r[0].y * vy + pose.r[0].z * vz + pose.r[0].w;
    const float16 pvy = pose.r[1].x * vx + pose.r[1].y * vy + pose.r[1].z * vz + pose.r[1].w;
    const float16 pvz = pose.r[2].x * vx + pose.r[2].y * vy + pose.r[2].z * vz + pose.r[2].w;
    const float16 ppx = view.r[0].x * pvx + view.r[0].y * pvy + view.r[0].z * pvz + view.r[0].w;
    const float16 ppy = view.r[1].x * pvx + view.r[1].y * pvy + view.r[1].z * pvz + view.r[1].w;
    const float16 ppz = view.r[2].x * pvx + view.r[2].y * pvy + view.r[2].z * pvz + view.r[2].w;
    const float16 u = ppx / ppz, v = ppy / ppz;
    const int16 has_normal = valid & (nx != INVALID_NORMAL);
    // Written so that NaN coordinates fail the check.
    const int16 in_image = has_normal & (ppz > 0) & (u >= 0) & (u <= max_u) & (v >= 0) & (v <= max_v);
    const float16 cu = select((float16)0.0f, u, in_image), cv = select((float16)0.0f, v, in_image);
    const int16 q = convert_int16(cu + 0.5f) + convert_int16(cv + 0.5f) * (int)ref_size.x;
    float16 rnx, rny, rnz, rvx, rvy, rvz;
    if (all16(q == q.s0 + lane)) {  // small motion: often a run of consecutive reference pixels
      load3_run(ref_normal, q.s0, &rnx, &rny, &rnz);
      load3_run(ref_vertex, q.s0, &rvx, &rvy, &rvz);
    } else {
      load3_lanes(ref_normal, q, &rnx, &rny, &rnz);
      load3_lanes(ref_vertex, q, &rvx, &rvy, &rvz);
    }
    const float16 dx = rvx - pvx, dy = rvy - pvy, dz = rvz - pvz;
    const int16 associated = in_image & (rnx != INVALID_NORMAL);
    const int16 near = associated & (sqrt(dx * dx + dy * dy + dz * dz) <= DIST_THRESHOLD);
    const float16 pnx = pose.r[0].x * nx + pose.r[0].y * ny + pose.r[0].z * nz;
    const float16 pny = pose.r[1].x * nx + pose.r[1].y * ny + pose.r[1].z * nz;
    const float16 pnz = pose.r[2].x * nx + pose.r[2].y * ny + pose.r[2].z * nz;
    const int16 inlier = near & (pnx * rnx + pny * rny + pnz * rnz >= NORMAL_THRESHOLD);
    const float16 zero = 0.0f, one = 1.0f;
    const float16 e = select(zero, rnx * dx + rny * dy + rnz * dz, inlier);
    const float16 J[6] = {select(zero, rnx, inlier), select(zero, rny, inlier), select(zero, rnz, inlier),
                          select(zero, pvy * rnz - pvz * rny, inlier), select(zero, pvz * rnx - pvx * rnz, inlier),
                          select(zero, pvx * rny - pvy * rnx, inlier)};
    for (int i = 0; i < 6; ++i) terms[i][t] = J[i];
    terms[6][t] = e;
    if (++t == TRACK_CHUNK) {
      add_products(s, terms);
      t = 0;
    }
    s[28] += select(zero, one, inlier);
    s[29] += select(zero, one, associated & ~near);
    s[30] += select(zero, one, near & ~inlier);
    s[31] += select(zero, one, valid & ~associated);
  }
  if (t > 0) {  // the last chunk, its unused steps made to add 0
    for (; t < TRACK_CHUNK; ++t)
      for (int i = 0; i < 7; ++i) terms[i][t] = 0;
    add_products(s, terms);
  }
  for (int i = 0; i < REDUCTION_SIZE; ++i) {
    const float16 a = s[i];
    const float8 b = a.lo + a.hi;
    const float4 c = b.lo + b.hi;
    const float2 d = c.lo + c.hi;
    partial[gid * REDUCTION_SIZE + i] = d.lo + d.hi;
  }
}

// GPUs: one launch per ICP iteration, a work-item per item of the strided form; icp_solve
// follows it (OpenCL 1.2 does not promise one work-group sees another's writes within a launch).
// CPU devices (RUN_SPLIT): one launch per pyramid level runs up to `iterations` iterations (1
// where the host solves). Each iteration's `units` items are shared out among the launch's few
// work-items (split_take), each unit's sums written to its own slot, so the sums are the same
// whichever work-item takes a unit; the work-item that finishes an iteration's last unit solves
// (ICP_SOLVE_IN_TRACK: icp_update, which sets the level's stop flag where the host loop breaks),
// then opens the next iteration's units (none after the level's last). A work-item that finds
// none left waits for that: every unit taken is in the hands of a work-item running on another
// core (a core runs one work-item at a time, and a work-item waits only once it has none), so
// the wait ends; after a long wait (more threads than cores) it leaves, and the holders go on,
// the last unit's finishing the level. CPU devices' caches
// are coherent, so the sums and the pose, written before a fence and an atomic, are seen after
// it. (With a launch per iteration, the 19 short launches of a frame each waited on PoCL's
// threads to wake and find it; the coarse levels' two groups ran on one thread.)
// done_items on CPU devices: [0] the iteration's units done, [1] the iterations done as the
// work-items go by it (raised with atomic_max, so it only grows), [2] the iterations completed;
// the last work-item to leave (split_done) sets them back to 0 for the next launch.
__kernel void track_reduce(__global float* partial, const uint2 size, __global const float* in_vertex,
                           __global const float* in_normal, const uint2 ref_size,
                           __global const float* ref_vertex, __global const float* ref_normal,
                           __global Mat4* pose_buffer, const Mat4 view, __global int* stop, const int level,
                           const int solve, __global int* done_items, __global uchar* icp_state,
                           __global int* claim, const int units, const int iterations) {
#ifdef RUN_SPLIT
  // (No early return on the stop flag: every work-item must count itself out below. The host
  // launches a level once, before its flag can be set.)
  __global int* ctl = done_items;
  const int home = split_home(claim);
  for (;;) {
    const int done = atomic_add(&ctl[1], 0);
    if (done >= iterations) break;
    const int u = split_take(claim, home, units);
    if (u < 0) {
      // The iteration's units all taken: wait for its last one to be done. A wait of over
      // about 100 us means the cores are shared with other threads (their holders descheduled):
      // this work-item leaves, and the others, one of which holds a unit, go on.
      if (!wait_while(&ctl[1], done, 4096)) break;
      continue;
    }
    mem_fence(CLK_GLOBAL_MEM_FENCE);
    const Mat4 pose = *pose_buffer;  // the last solve's
    track_item(partial, u, units, size, in_vertex, in_normal, ref_size, ref_vertex, ref_normal, pose, view);
    mem_fence(CLK_GLOBAL_MEM_FENCE);
    if (atomic_inc(&ctl[0]) == units - 1) {  // the iteration's last unit
      mem_fence(CLK_GLOBAL_MEM_FENCE);
      bool last = false;
#if defined(ICP_ON_DEVICE) && defined(ICP_SOLVE_IN_TRACK)
      if (solve) {
        icp_update(partial, units, (__global IcpState*)icp_state, pose_buffer, stop, level);
        last = stop[level] != 0;
      }
#endif
      // Iterations completed, counted by their finishers alone (a work-item's `done` may be an
      // iteration old: it can take and finish the next iteration's last unit before this
      // iteration's finisher gets here).
      const int completed = atomic_inc(&ctl[2]) + 1;
      last = last || completed >= iterations;
      if (!last) {  // the next iteration's runs, unset (after the level's last, none: no more units)
        ctl[0] = 0;
        mem_fence(CLK_GLOBAL_MEM_FENCE);  // the count cleared before any unit can be taken
        split_unset(claim);
      }
      mem_fence(CLK_GLOBAL_MEM_FENCE);
      atomic_max(&ctl[1], last ? iterations : completed);
    }
  }
  if (split_done(claim)) {  // the last to leave: the counts too back to the start
    ctl[0] = 0;
    ctl[1] = 0;
    ctl[2] = 0;
  }
#else
  (void)claim, (void)units, (void)iterations, (void)solve, (void)done_items, (void)icp_state;
  if (stop[level]) return;  // the level's remaining iterations are no-ops
  track_item(partial, get_global_id(0), get_global_size(0), size, in_vertex, in_normal, ref_size, ref_vertex,
             ref_normal, *pose_buffer, view);
#endif
}

// Narrows [lo, hi] to the t where c0 + c1 t >= 0 (the CPU's LineClipper in tsdf_sampling.h, which divides once per integration).
inline void clip_linear(const float c0, const float c1, float* lo, float* hi) {
  if (c1 > 0) *lo = fmax(*lo, -c0 / c1);
  else if (c1 < 0) *hi = fmin(*hi, -c0 / c1);
  else if (!(c0 >= 0)) { *hi = -1; *lo = 1; }
}

// The voxels [first, last] of the line a + t b (camera frame, t in [0, count)) that can
// project into the image at a depth in [1e-4, zfar], with one voxel of margin (the per-voxel
// tests decide); false when none.
inline bool line_range(const float3 a, const float3 b, const float4 k, const uint2 size, const float zfar,
                       const int count, int* first, int* last) {
  const float W = (float)size.x, H = (float)size.y;
  float lo = 0, hi = (float)(count - 1);
  clip_linear(a.z - 1e-4f, b.z, &lo, &hi);
  clip_linear(zfar - a.z, -b.z, &lo, &hi);
  clip_linear(k.x * a.x + (k.z + 0.5f) * a.z, k.x * b.x + (k.z + 0.5f) * b.z, &lo, &hi);
  clip_linear((W - k.z - 0.5f) * a.z - k.x * a.x, (W - k.z - 0.5f) * b.z - k.x * b.x, &lo, &hi);
  clip_linear(k.y * a.y + (k.w + 0.5f) * a.z, k.y * b.y + (k.w + 0.5f) * b.z, &lo, &hi);
  clip_linear((H - k.w - 0.5f) * a.z - k.y * a.y, (H - k.w - 0.5f) * b.z - k.y * b.y, &lo, &hi);
  if (!(lo <= hi)) return false;
  *first = max(0, (int)floor(lo) - 1);
  *last = min(count - 1, (int)ceil(hi) + 1);
  return *first <= *last;
}

// Marks block bx of the voxel lines (y, z) and its superblock occupied (bytes only ever set to 1,
// so racing work-items agree).
inline void mark_block(__global uchar* occupied, const uint4 blocks, const uint4 supers, const int bx, const uint y,
                       const uint z) {
  occupied[bx + blocks.x * ((y >> BLOCK_SHIFT) + blocks.y * (z >> BLOCK_SHIFT))] = 1;
  occupied[blocks.w + ((uint)bx >> (SUPER_SHIFT - BLOCK_SHIFT)) + supers.x * ((y >> SUPER_SHIFT) + supers.y * (z >> SUPER_SHIFT))] = 1;
}

// A line of voxel centres a + t b (camera coordinates) in the image's homogeneous coordinates,
// as kfusion-cpp's row kernels project it (cpu/tsdf_integration.h, LineProjection): hu, hv and
// z linear in t, fu = hu / z and fv = hv / z (the pixel centre's +0.5 folded in), and
// q = |a + t b|^2 / mu^2, so that sqrt(q) / z is SLAMBench's sqrt(1 + (x/z)^2 + (y/z)^2) / mu.
typedef struct { float u0, u1, v0, v1, z0, z1, q0, q1, q2; } LineProjection;

INLINE LineProjection line_projection(const float3 a, const float3 b, const float4 k, const float inv_mu) {
  const float su = k.z + 0.5f, sv = k.w + 0.5f, m2 = inv_mu * inv_mu;
  LineProjection l;
  l.u0 = k.x * a.x + su * a.z;
  l.u1 = k.x * b.x + su * b.z;
  l.v0 = k.y * a.y + sv * a.z;
  l.v1 = k.y * b.y + sv * b.z;
  l.z0 = a.z;
  l.z1 = b.z;
  l.q0 = dot(a, a) * m2;
  l.q1 = 2 * dot(a, b) * m2;
  l.q2 = dot(b, b) * m2;
  return l;
}

// One work-item per (x, y) column of voxels, marching z; the column is clipped to the camera
// frustum analytically so voxels that cannot project into the image are never read.
__kernel void integrate(__global short2* volume, const uint4 res, const float4 dim,
                        __global const float* depth, const uint2 size, const Mat4 inv_pose,
                        const float4 k, const float mu, const float zfar,
                        __global uchar* occupied, const uint4 blocks, const uint4 supers, __global short* plane) {
  const uint x = get_global_id(0), y = get_global_id(1);
  if (x >= res.x || y >= res.y) return;
  const float vx = dim.x / res.x, vy = dim.y / res.y, vz = dim.z / res.z;
  const float3 a = xform(inv_pose, (float3)(((float)x + 0.5f) * vx, ((float)y + 0.5f) * vy, 0.5f * vz));
  const float3 b = rot(inv_pose, (float3)(0, 0, vz));
  const float W = (float)size.x, H = (float)size.y;
  int first, last;
  if (!line_range(a, b, k, size, zfar, (int)res.z, &first, &last)) return;
  const LineProjection l = line_projection(a, b, k, 1.0f / mu);
  // This column's blocks: (x >> 3, y >> 3, z >> 3); the byte is written once per block.
  int marked_bz = -1;
  for (int z = first; z <= last; ++z) {
    const float s = (float)z;
    const float pz = l.z0 + l.z1 * s;
    if (!(pz >= 1e-4f)) continue;
    const float iz = 1.0f / pz;
    const float fu = (l.u0 + l.u1 * s) * iz, fv = (l.v0 + l.v1 * s) * iz;
    if (!(fu >= 0 && fu < W && fv >= 0 && fv < H)) continue;
    const float d = depth[(uint)fu + (uint)fv * size.x];
    if (!(d > 0)) continue;
    const float scaled = (d - pz) * (sqrt((l.q2 * s + l.q1) * s + l.q0) * iz);  // SLAMBench's diff / mu
    if (!(scaled > -1.0f)) continue;
    const float sdf = fmin(1.0f, scaled);
    const uint idx = x + res.x * (y + res.y * (uint)z);
    const short2 v = volume[idx];
    const float w = (float)v.y;
    const float tsdf = clamp((w * ((float)v.x * (1.0f / TSDF_SCALE)) + sdf) / (w + 1), -1.0f, 1.0f);
    const short t = (short)(tsdf * TSDF_SCALE);
    volume[idx] = (short2)(t, (short)min((int)v.y + 1, MAX_WEIGHT));
#ifdef TSDF_PLANE
    plane[idx] = t;
#endif
    const int bz = z >> BLOCK_SHIFT;
    if (t != (short)TSDF_SCALE && bz != marked_bz) {
      mark_block(occupied, blocks, supers, x >> BLOCK_SHIFT, y, (uint)z);
      marked_bz = bz;
    }
  }
}

// integrate_rows' projection of the 16 voxels of the window at x (x0 = min(x, res.x - 16): the
// window stays inside the row; lanes outside [x, last] are not updated): which lanes are updated,
// and their sdf. Lane for lane the operations of integrate() above.
INLINE void project16(const int x, const int last, const int resx, const int16 lanes, const LineProjection l,
                      const uint2 size, __global const float* depth, int16* update, float16* sdf) {
  const float W = (float)size.x, H = (float)size.y;
  const int x0 = min(x, resx - 16);
  const int16 xi = x0 + lanes;
  const int16 live = (xi >= x) & (xi <= last);
  const float16 t = convert_float16(xi);
  const float16 pz = l.z0 + l.z1 * t;
  const float16 iz = 1.0f / pz;
  const float16 fu = (l.u0 + l.u1 * t) * iz, fv = (l.v0 + l.v1 * t) * iz;
  const int16 inside = live & (pz >= 1e-4f) & (fu >= 0) & (fu < W) & (fv >= 0) & (fv < H);
#ifdef KFUSION_GATHER
  // Only the lanes inside the image read (a masked gather; the others' depth is 0, as the
  // clamped read's is unused there): their pixel is (int)fu, (int)fv.
  const int16 pix = convert_int16(fu) + convert_int16(fv) * (int)size.x;
  const float16 d = as_float16(GATHER32_MASKED(depth, pix, 4, inside));
#else
  const float16 cu = select((float16)0.0f, select((float16)(W - 1), fu, fu < W - 1), fu > 0.0f);
  const float16 cv = select((float16)0.0f, select((float16)(H - 1), fv, fv < H - 1), fv > 0.0f);
  // Signed 32-bit indices: LLVM then reads with one 16-lane gather, not two 8-lane ones.
  const int16 pix = convert_int16(cu) + convert_int16(cv) * (int)size.x;
  const float16 d = (float16)(depth[pix.s0], depth[pix.s1], depth[pix.s2], depth[pix.s3], depth[pix.s4],
                              depth[pix.s5], depth[pix.s6], depth[pix.s7], depth[pix.s8], depth[pix.s9],
                              depth[pix.sa], depth[pix.sb], depth[pix.sc], depth[pix.sd], depth[pix.se],
                              depth[pix.sf]);
#endif
  const float16 scaled = (d - pz) * (sqrt((l.q2 * t + l.q1) * t + l.q0) * iz);  // SLAMBench's diff / mu
  *update = inside & (d > 0) & (scaled > -1.0f);
  *sdf = select((float16)1.0f, scaled, scaled < 1.0f);
}

// The same update for CPU devices (PoCL): one work-item per (y, z) line of voxels marching x,
// so a work-item walks contiguous memory, in explicit vectors (cpu/tsdf_integration.cpp's
// update, lane for lane, with the AVX-512 kernel's shortcuts). Same results as `integrate`.

// Line (y, z) of integrate_rows.
INLINE void integrate_line(__global short2* volume, const uint4 res, const float4 dim, __global const float* depth,
                           const uint2 size, const Mat4 inv_pose, const float4 k, const float mu, const float zfar,
                           __global uchar* occupied, const uint4 blocks, const uint4 supers, __global short* plane,
                           const uint y, const uint z) {
  const float vx = dim.x / res.x, vy = dim.y / res.y, vz = dim.z / res.z;
  const float3 a = xform(inv_pose, (float3)(0.5f * vx, ((float)y + 0.5f) * vy, ((float)z + 0.5f) * vz));
  const float3 b = rot(inv_pose, (float3)(vx, 0, 0));
  int first, last;
  if (!line_range(a, b, k, size, zfar, (int)res.x, &first, &last)) return;
  const LineProjection l = line_projection(a, b, k, 1.0f / mu);
  // A voxel as one word: tsdf in the low half.
  __global uint* words = (__global uint*)(volume + res.x * (y + res.y * z));
  // Sixteen voxels at a time in explicit vectors (PoCL does not vectorise a work-item's loop;
  // 16 float lanes fill an AVX-512 register), the line's last ones too: the window x0 .. x0 + 15
  // stays inside the row (res.x >= 16), and lanes outside [x, last] are not updated (they are
  // written back as read: this work-item owns the line). Lane for lane the operations of
  // integrate() above.
  const int16 lanes = (int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  // The same window of the line 4 ahead in the slice, requested while this one is computed:
  // PoCL runs a group's work-items line after line, each range a volume row (1 KiB) from the
  // last, a stride the hardware prefetchers do not pick up in time (as kfusion-cpp's slices).
  __global const uint* ahead = y + 4 < res.y ? words + 4 * res.x : words;
  // Each vector's depths are gathered one step ahead, so the branch on a vector's update mask
  // does not wait for its own gather (a mispredicted branch there made every vector wait;
  // kfusion-cpp's kernel computes a line's masks in a first pass instead, which on PoCL was
  // slower).
  int16 next_update;
  float16 next_sdf;
  project16(first, last, (int)res.x, lanes, l, size, depth, &next_update, &next_sdf);
  for (int x = first; x <= last; x += 16) {
    const int16 update = next_update;
    const float16 sdf = next_sdf;
    if (x + 16 <= last)
      project16(x + 16, last, (int)res.x, lanes, l, size, depth, &next_update, &next_sdf);
    const int x0 = min(x, (int)res.x - 16);
    KFUSION_PREFETCH_WRITE(ahead + x0);
    if (!any16(update)) continue;  // outside the image, behind the surface, or no depth
    const int16 xi = x0 + lanes;
    const uint16 v = vload16(0, words + x0);
    const int16 old_tsdf = as_int16(v << 16) >> 16, old_weight = as_int16(v) >> 16;
    const uint16 next_weight = as_uint16(min(old_weight + 1, MAX_WEIGHT)) << 16;
    // Free space seen again (sdf 1 onto an empty voxel): the mean is exactly 1, the voxel
    // stays empty and only its weight moves (as in cpu/tsdf_integration_avx512.cpp).
    const int16 free_space = (sdf == 1.0f) & (old_tsdf == (int)TSDF_SCALE);
    uint16 out;
    if (all16(free_space | ~update)) {
      out = select(v, (v & 0xffffu) | next_weight, update);
    } else {
      const float16 w = convert_float16(old_weight);
      const float16 mean = (w * (convert_float16(old_tsdf) * (1.0f / TSDF_SCALE)) + sdf) / (w + 1);
      const float16 tsdf = select(select(mean, (float16)1.0f, 1.0f < mean), (float16)-1.0f, mean < -1.0f);
      out = select(v, (as_uint16(convert_int16(tsdf * TSDF_SCALE)) & 0xffffu) | next_weight, update);
#ifdef TSDF_PLANE
      // The window's tsdf (lanes not updated: as read), where free space seen again left them.
      store_short16(convert_short16(as_int16(out << 16) >> 16), plane + res.x * (y + res.y * z) + x0);
#endif
    }
    store_uint16(out, words + x0);
    // Blocks given a non-empty value (a block with an older one is marked already): the 16
    // lanes span blocks x0 >> 3 and the next one or two.
    const int16 nonempty = update & ((out & 0xffffu) != (uint)TSDF_SCALE);
    if (any16(nonempty)) {
      const int16 block = (xi >> BLOCK_SHIFT) - (x0 >> BLOCK_SHIFT);
      for (int i = 0; i < 3; ++i)
        if (any16(nonempty & (block == i))) mark_block(occupied, blocks, supers, (x0 >> BLOCK_SHIFT) + i, y, z);
    }
  }
}

// A work-item per (y, z) line along x; on CPU devices (RUN_SPLIT) the frustum box's slices
// shared out (split_take), box = (first line, last line, first slice, last slice).
__kernel void integrate_rows(__global short2* volume, const uint4 res, const float4 dim,
                             __global const float* depth, const uint2 size, const Mat4 inv_pose,
                             const float4 k, const float mu, const float zfar,
                             __global uchar* occupied, const uint4 blocks, const uint4 supers,
                             __global const int2* slice_lines, __global short* plane, __global int* claim,
                             const int4 box) {
#ifdef RUN_SPLIT
  const int home = split_home(claim);
  for (int u; (u = split_take(claim, home, box.w - box.z + 1)) >= 0;) {
    const int z = box.z + u;
    // Only the lines of this slice that can cross the frustum's pyramid (host-computed).
    const int2 lines = slice_lines[z];
    for (int y = max(lines.x, box.x); y <= min(lines.y, box.y); ++y)
      integrate_line(volume, res, dim, depth, size, inv_pose, k, mu, zfar, occupied, blocks, supers, plane, y, z);
  }
  split_done(claim);
#else
  (void)claim, (void)box;
  const uint y = get_global_id(0), z = get_global_id(1);
  if (y >= res.y || z >= res.z) return;
  // Only the lines of this slice that can cross the frustum's pyramid (host-computed).
  const int2 lines = slice_lines[z];
  if ((int)y < lines.x || (int)y > lines.y) return;
  integrate_line(volume, res, dim, depth, size, inv_pose, k, mu, zfar, occupied, blocks, supers, plane, y, z);
#endif
}

// ---- The raycast, 16 rays (consecutive pixels of a row) per work-item in vector lanes. PoCL
// runs one work-item's march at a time, a chain of dependent reads and branches; in lanes, 16
// of those chains advance together. Each lane takes exactly the steps of march_ray() in
// cpu/tsdf_sampling.h (large steps while the nearest voxel is empty, through an empty superblock
// without reads, one voxel near the surface, a step back after an overshoot; the same float sums
// for t), and the samples are trilinear() and gradient() of that file, lane by lane.

// Per-lane reads (OpenCL C has no gather): 16 loads at computed indices, built into the vector
// lane by lane (through a private array, as load3_lanes does, each read paid a failed
// store-to-load forward).
#define LANES16(E) (E(0), E(1), E(2), E(3), E(4), E(5), E(6), E(7), E(8), E(9), E(a), E(b), E(c), E(d), E(e), E(f))
// What the raycast reads the tsdf from: the plane where the host keeps one, else the voxels.
#ifdef TSDF_PLANE
typedef __global const short* TsdfSource;
#define TSDF_OF(cell) (cell)
#else
typedef __global const short2* TsdfSource;
#define TSDF_OF(cell) (cell).x
#endif
// With AVX-512 the reads are gathers (KFUSION_GATHER, at the top). A gather reads 32 bits where
// the lane wants 8 or 16: the tsdf plane has a spare entry and the reach 3 spare bytes at the
// end (OpenclBackend).
INLINE float16 tsdf_lanes(TsdfSource v, const int16 q) {
#ifdef KFUSION_GATHER
  const uint16 w = GATHER32(v, q, sizeof(*v));  // the entry's tsdf in the low 16 bits
  return convert_float16(as_int16(w << 16) >> 16);
#else
#define TSDF_LANE(i) (float)TSDF_OF(v[q.s##i])
  return (float16)LANES16(TSDF_LANE);
#undef TSDF_LANE
#endif
}
INLINE int16 byte_lanes(__global const uchar* a, const int16 q) {
#ifdef KFUSION_GATHER
  return as_int16(GATHER32(a, q, 1) & 0xffu);
#else
#define BYTE_LANE(i) (int)a[q.s##i]
  return (int16)LANES16(BYTE_LANE);
#undef BYTE_LANE
#endif
}

// Axis of tsdf_sampling.h, 16 lanes: the two clamped voxel indices around `pos` (metres;
// `scale` = voxels per metre) and the weight of the upper one.
typedef struct { int16 i0, i1; float16 f; } Axis16;
INLINE Axis16 make_axis16(const float16 pos, const float scale, const int res) {
  const float16 s = pos * scale - 0.5f;
  const float16 b = KFUSION_FLOOR(s);
  Axis16 a;
  a.f = s - b;
  a.i0 = clamp(convert_int16(b), 0, res - 1);
  a.i1 = clamp(convert_int16(b) + 1, 0, res - 1);
  return a;
}
// x + nx * (y + ny * z): the index of (x, y, z) in a grid of nx by ny cells per slice (the
// volume, the blocks, the superblocks).
INLINE int16 linear16(const int16 x, const int16 y, const int16 z, const uint nx, const uint ny) {
  return x + (int)nx * (y + (int)ny * z);
}
INLINE float16 vox16(TsdfSource v, const uint4 res, const int16 x, const int16 y, const int16 z) {
  return tsdf_lanes(v, linear16(x, y, z, res.x, res.y)) * (1.0f / TSDF_SCALE);
}
// The trilinear arithmetic on given corners: aAB/bAB the pair along x at (y.iA, z.iB).
INLINE float16 trilinear_of(const float16 a00, const float16 b00, const float16 a10, const float16 b10,
                            const float16 a01, const float16 b01, const float16 a11, const float16 b11,
                            const float16 fx, const float16 fy, const float16 fz) {
  const float16 c00 = a00 * (1 - fx) + b00 * fx;
  const float16 c10 = a10 * (1 - fx) + b10 * fx;
  const float16 c01 = a01 * (1 - fx) + b01 * fx;
  const float16 c11 = a11 * (1 - fx) + b11 * fx;
  const float16 c0 = c00 * (1 - fy) + c10 * fy;
  const float16 c1 = c01 * (1 - fy) + c11 * fy;
  return c0 * (1 - fz) + c1 * fz;
}
#ifdef TSDF_PLANE
// vox16() at (x.i0, y, z) and (x.i1, y, z): the plane's pair (p, p + 1), p = min(x.i0, res.x - 2),
// as one 32-bit read per lane (i0 and i1 are consecutive, or equal where clamped at a face).
INLINE void vox_pair16(TsdfSource v, const uint4 res, const Axis16 x, const int16 y, const int16 z, float16* c0,
                       float16* c1) {
  const int16 pair = min(x.i0, (int)res.x - 2);
  const int16 q = linear16(pair, y, z, res.x, res.y);
#ifdef KFUSION_GATHER
  const uint16 w = GATHER32(v, q, 2);
#else
#define PAIR_LANE(i) as_uint(vload2(0, v + q.s##i))
  const uint16 w = (uint16)LANES16(PAIR_LANE);
#undef PAIR_LANE
#endif
  const float16 first = convert_float16(as_int16(w << 16) >> 16) * (1.0f / TSDF_SCALE);
  const float16 second = convert_float16(as_int16(w) >> 16) * (1.0f / TSDF_SCALE);
  *c0 = select(first, second, x.i0 != pair);
  *c1 = select(first, second, x.i1 != pair);
}
INLINE float16 trilinear16(TsdfSource v, const uint4 res, const Axis16 x, const Axis16 y, const Axis16 z) {
  float16 a00, b00, a10, b10, a01, b01, a11, b11;
  vox_pair16(v, res, x, y.i0, z.i0, &a00, &b00);
  vox_pair16(v, res, x, y.i1, z.i0, &a10, &b10);
  vox_pair16(v, res, x, y.i0, z.i1, &a01, &b01);
  vox_pair16(v, res, x, y.i1, z.i1, &a11, &b11);
  return trilinear_of(a00, b00, a10, b10, a01, b01, a11, b11, x.f, y.f, z.f);
}
#else
INLINE float16 trilinear16(TsdfSource v, const uint4 res, const Axis16 x, const Axis16 y, const Axis16 z) {
  return trilinear_of(vox16(v, res, x.i0, y.i0, z.i0), vox16(v, res, x.i1, y.i0, z.i0),
                      vox16(v, res, x.i0, y.i1, z.i0), vox16(v, res, x.i1, y.i1, z.i0),
                      vox16(v, res, x.i0, y.i0, z.i1), vox16(v, res, x.i1, y.i0, z.i1),
                      vox16(v, res, x.i0, y.i1, z.i1), vox16(v, res, x.i1, y.i1, z.i1), x.f, y.f, z.f);
}
#endif
#ifdef TSDF_PLANE
// The gradient's six samples from 12 reads instead of 24 where they take the voxels next to the
// hit's (kfusion-cpp's gradient16 in cpu/raycast_packets_avx512.cpp does the same): per lane, the
// plane's entries q .. q + 3 of one voxel row as one 64-bit read.
INLINE void quad16(TsdfSource v, const uint4 res, const int16 q, const int16 y, const int16 z, float16* out) {
  const int16 i = linear16(q, y, z, res.x, res.y);
#ifdef KFUSION_GATHER
  const ulong16 w = GATHER64(v, i, 2);
#else
#define QUAD_LANE(l) as_ulong(vload4(0, v + i.s##l))
  const ulong16 w = (ulong16)LANES16(QUAD_LANE);
#undef QUAD_LANE
#endif
  const uint16 lo = convert_uint16(w), hi = convert_uint16(w >> 32);  // unsigned: modulo 2^32
  out[0] = convert_float16(as_int16(lo << 16) >> 16) * (1.0f / TSDF_SCALE);
  out[1] = convert_float16(as_int16(lo) >> 16) * (1.0f / TSDF_SCALE);
  out[2] = convert_float16(as_int16(hi << 16) >> 16) * (1.0f / TSDF_SCALE);
  out[3] = convert_float16(as_int16(hi) >> 16) * (1.0f / TSDF_SCALE);
}
// Whether the samples at pos -+ one voxel (m, p) take the indices just below and above pos's (c),
// none of the three clamped: i0 - 1, i0 | i0, i0 + 1 | i0 + 1, i0 + 2.
INLINE int16 neighbours16(const Axis16 m, const Axis16 c, const Axis16 p) {
  return (m.i0 == c.i0 - 1) & (m.i1 == c.i0) & (c.i1 == c.i0 + 1) & (p.i0 == c.i0 + 1) & (p.i1 == c.i0 + 2);
}
#endif
INLINE float16 interp16(TsdfSource v, const uint4 res, const float4 scale, const float16 px,
                        const float16 py, const float16 pz) {
  return trilinear16(v, res, make_axis16(px, scale.x, res.x), make_axis16(py, scale.y, res.y),
                     make_axis16(pz, scale.z, res.z));
}

// Where each ray leaves the cube of blocks b - (r - 1) .. b + (r - 1) around its block b (r its
// block's reach), less 1/100 voxel. With 1 / d (inv_d, taken once per ray) instead of a
// division per axis and step: the exit may differ from the exact one by an ulp or so, far
// inside the margin, and where within the margin the skip stops does not change the march (the
// samples it skips are empty either way, and the next one is checked).
INLINE float16 cube_exit16(const float4 voxel, const float3 o, const float16* d, const float16* inv_d,
                           const int16 bx, const int16 by, const int16 bz, const int16 r) {
  float16 t = INFINITY;
  const int16 idx[3] = {bx, by, bz};
  const float oo[3] = {o.x, o.y, o.z}, vs[3] = {voxel.x, voxel.y, voxel.z};
#pragma unroll
  for (int a = 0; a < 3; ++a) {
    // The face the ray leaves by: block b + r's lower face going up the axis, block
    // b - (r - 1)'s going down.
    const int16 face = select(idx[a] - (r - 1), idx[a] + r, d[a] > 0);
    const float16 c = (convert_float16(face << BLOCK_SHIFT) * vs[a] - oo[a]) * inv_d[a];
    t = select(t, fmin(t, c), d[a] != 0);
  }
  return t - 0.01f * fmin(vs[0], fmin(vs[1], vs[2]));
}

// The reach of the empty space around each block (core/block_reach.h): the Chebyshev distance
// in blocks to the nearest occupied block, capped at MAX_BLOCK_REACH (the host passes
// kMaxBlockReach); one axis per launch, the distance being separable: along x, the distance to
// the nearest occupied block of the line (`in` = the occupancy bytes); then along y and along z,
// the least max(|i|, in[block + i steps]) over the line (`in` = the previous axis's result). A
// work-item per block.
#ifndef MAX_BLOCK_REACH
#error "MAX_BLOCK_REACH: set by the host (OpenclBackend, from core/block_reach.h)"
#endif
__kernel void block_reach(__global uchar* out, __global const uchar* in, const uint4 blocks, const int axis) {
  const int nx = blocks.x, ny = blocks.y, nz = blocks.z;
  const int x = get_global_id(0), yz = get_global_id(1);  // a work-item per block
  if (x >= nx || yz >= ny * nz) return;
  const int y = yz % ny, z = yz / ny;
  const int n = axis == 0 ? nx : axis == 1 ? ny : nz;
  const int c = axis == 0 ? x : axis == 1 ? y : z;
  const int stride = axis == 0 ? 1 : axis == 1 ? nx : nx * ny;
  const int b = x + nx * yz;
  int best = MAX_BLOCK_REACH;
  for (int i = 1 - MAX_BLOCK_REACH; i < MAX_BLOCK_REACH; ++i) {
    const int q = clamp(c + i, 0, n - 1);  // past the grid's edge: the edge block again (no nearer)
    const int v = in[b + (q - c) * stride], di = i < 0 ? -i : i;
    best = min(best, axis == 0 ? (v ? di : MAX_BLOCK_REACH) : max(di, v));
  }
  out[b] = (uchar)best;
}

// One packet's march: 16 rays through consecutive pixels of a row, their directions and the
// state march_ray() keeps (t, the last sample, the step, whether the last sample was exact).
typedef struct {
  float16 d[3], inv_d[3];
  float16 tmax, t, f_t, stepsize, t_prev, result;
  int16 valid, active, prev_exact;
} RayPacket16;

// The packet's rays (pixels x0 .. x0 + 15 of row y; none past the row's end) and the march's
// first sample, at the volume's entry.
INLINE void packet_start(RayPacket16* m, TsdfSource tsdf, const int x0, const int y, const int W, const uint4 res,
                         const float4 dim, const float4 scale, const Mat4 pose, const float4 k, const float largestep) {
  const int16 lane = (int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const int16 px = x0 + lane;
  m->valid = px < W;
  // dir = normalize(rot(pose, ((x - cx) / fx, (y - cy) / fy, 1))), as in the scalar kernel.
  const float16 rx = (convert_float16(px) - k.z) / k.x;
  const float ry = ((float)y - k.w) / k.y;
  float16 dx = pose.r[0].x * rx + pose.r[0].y * ry + pose.r[0].z * 1.0f;
  float16 dy = pose.r[1].x * rx + pose.r[1].y * ry + pose.r[1].z * 1.0f;
  float16 dz = pose.r[2].x * rx + pose.r[2].y * ry + pose.r[2].z * 1.0f;
  const float16 inv_len = 1.0f / sqrt(dx * dx + dy * dy + dz * dz);
  m->d[0] = dx = dx * inv_len;
  m->d[1] = dy = dy * inv_len;
  m->d[2] = dz = dz * inv_len;
  const float3 o = (float3)(pose.r[0].w, pose.r[1].w, pose.r[2].w);
  // Ray-box intersection, clipped to the near and far planes.
  float16 tmin = NEAR_PLANE, tmax = FAR_PLANE;
  {
    const float oo[3] = {o.x, o.y, o.z}, D[3] = {dim.x, dim.y, dim.z};
#pragma unroll
    for (int a = 0; a < 3; ++a) {
      const float16 inv = m->inv_d[a] = 1.0f / m->d[a];
      const float16 t0 = (0 - oo[a]) * inv, t1 = (D[a] - oo[a]) * inv;
      tmin = fmax(tmin, fmin(t0, t1));
      tmax = fmin(tmax, fmax(t0, t1));
    }
  }
  m->tmax = tmax;
  m->result = -1.0f;
  int16 active = m->valid & (tmin < tmax);
  float16 t = tmin;
  const float16 f_t = interp16(tsdf, res, scale, o.x + dx * t, o.y + dy * t, o.z + dz * t);
  active &= f_t > 0;
  m->f_t = f_t;
  m->stepsize = largestep;
  m->t_prev = t;
  m->prev_exact = -1;
  t = select(t, t + largestep, active);
  m->active = active & (t < tmax);
  m->t = t;
}

// One step of the packet's lanes still marching (m->active, which must not be 0).
INLINE void packet_step(RayPacket16* m, TsdfSource tsdf, const uint4 res, const float4 scale, const float4 voxel,
                        const float3 o, const float step, const float largestep, __global const uchar* reach,
                        const uint4 blocks) {
  const int R0 = res.x - 1, R1 = res.y - 1, R2 = res.z - 1;
  const float16 dx = m->d[0], dy = m->d[1], dz = m->d[2], tmax = m->tmax;
  float16 t = m->t, f_t = m->f_t, stepsize = m->stepsize, t_prev = m->t_prev, result = m->result;
  int16 active = m->active, prev_exact = m->prev_exact;
  const float16 qx = o.x + dx * t, qy = o.y + dy * t, qz = o.z + dz * t;
  const int16 large = active & (stepsize == largestep);
  const int16 ix = clamp(convert_int16(qx * scale.x), 0, R0);
  const int16 iy = clamp(convert_int16(qy * scale.y), 0, R1);
  const int16 iz = clamp(convert_int16(qz * scale.z), 0, R2);
  int16 empty = 0;
  if (any16(large)) {
    // In an empty block (reach r >= 1): the sample is empty, and so are the following ones
    // up to the far face of the empty cube of blocks b - (r - 1) .. b + (r - 1) around it:
    // the same steps, nothing read (what march_ray() finds one block or superblock at a time).
    const int16 bx = ix >> BLOCK_SHIFT, by = iy >> BLOCK_SHIFT, bz = iz >> BLOCK_SHIFT;
    const int16 r = byte_lanes(reach, select((int16)0, linear16(bx, by, bz, blocks.x, blocks.y), large));
    const int16 in_empty = large & (r != 0);
    if (any16(in_empty)) {
      const float16 limit = fmin(cube_exit16(voxel, o, m->d, m->inv_d, bx, by, bz, r), tmax);
      // The same steps, eight to a test of the mask: a lane whose next step would pass the
      // limit stays where it is (t only grows, so it would pass at every later one).
      for (int16 go = in_empty; any16(go);) {
        float16 tn = t;
#pragma unroll
        for (int s = 0; s < 8; ++s) {
          tn = tn + stepsize;
          go &= tn < limit;
          t = select(t, tn, go);
        }
      }
    }
    // The others are in occupied blocks: the voxel's value.
    const int16 read = large & ~in_empty;
    const float16 value = tsdf_lanes(tsdf, select((int16)0, linear16(ix, iy, iz, res.x, res.y), read));
    empty = in_empty | (read & (value == TSDF_SCALE));
    t_prev = select(t_prev, t, empty);
    prev_exact &= ~empty;
  }
  const int16 need = active & ~empty;
  if (any16(need)) {
    const float16 f_tt = interp16(tsdf, res, scale, qx, qy, qz);
    const int16 crossed = need & (f_tt < 0);
    const int16 hit = crossed & prev_exact;
    result = select(result, t + stepsize * f_tt / (f_t - f_tt), hit);
    active &= ~hit;
    const int16 backup = crossed & ~prev_exact;  // overshot past skipped samples: resume finely
    if (any16(backup)) {
      t = select(t, t_prev, backup);
      const float16 fb = interp16(tsdf, res, scale, o.x + dx * t, o.y + dy * t, o.z + dz * t);
      const int16 stop = backup & ~(fb > 0);
      result = select(result, t, stop);
      active &= ~stop;
      const int16 resume = backup & (fb > 0);
      f_t = select(f_t, fb, resume);
      prev_exact |= resume;
      stepsize = select(stepsize, (float16)step, resume);
    }
    const int16 ahead = need & ~crossed;
    stepsize = select(stepsize, select((float16)largestep, (float16)step, f_tt < 0.8f), ahead);
    f_t = select(f_t, f_tt, ahead);
    t_prev = select(t_prev, t, ahead);
    prev_exact |= ahead;
  }
  t = select(t, t + stepsize, active);
  m->active = active & (t < tmax);
  m->t = t;
  m->f_t = f_t;
  m->stepsize = stepsize;
  m->t_prev = t_prev;
  m->result = result;
  m->prev_exact = prev_exact;
}

// The packet's hit points and normals, written for pixels x0 .. of row y.
INLINE void packet_finish(const RayPacket16* m, __global float* ref_vertex, __global float* ref_normal, TsdfSource tsdf,
                          const int x0, const int y, const int W, const uint4 res, const float4 scale,
                          const float4 voxel, const float3 o) {
  const float16 dx = m->d[0], dy = m->d[1], dz = m->d[2], result = m->result;
  const int16 valid = m->valid;
  // Hit points and normals (gradient() of tsdf_sampling.h, 16 lanes).
  const int16 found = valid & (result > 0);
  const float16 hx = o.x + dx * result, hy = o.y + dy * result, hz = o.z + dz * result;
  float16 gx = 0, gy = 0, gz = 0;
  if (any16(found)) {
    const float sx = voxel.x, sy = voxel.y, sz = voxel.z;
    const Axis16 ax = make_axis16(hx, scale.x, res.x), ay = make_axis16(hy, scale.y, res.y),
                 az = make_axis16(hz, scale.z, res.z);
    const Axis16 xp = make_axis16(hx + sx, scale.x, res.x), xm = make_axis16(hx - sx, scale.x, res.x);
    const Axis16 yp = make_axis16(hy + sy, scale.y, res.y), ym = make_axis16(hy - sy, scale.y, res.y);
    const Axis16 zp = make_axis16(hz + sz, scale.z, res.z), zm = make_axis16(hz - sz, scale.z, res.z);
#ifdef TSDF_PLANE
    // Where every hit's samples take the voxels next to its own (all but hits near a face), the
    // 48 voxel reads overlap in 32: the x samples' four 4-voxel runs along x (their middle pairs
    // are the y and z samples' reads at the hit's own rows) and the y and z samples' outer rows.
    const int16 inner = neighbours16(xm, ax, xp) & neighbours16(ym, ay, yp) & neighbours16(zm, az, zp);
    if (all16(inner | ~found)) {
      const int16 q = ax.i0 - 1;
      float16 r00[4], r10[4], r01[4], r11[4];  // voxels ax.i0 - 1 .. + 2 of row (ay.iA, az.iB)
      quad16(tsdf, res, q, ay.i0, az.i0, r00);
      quad16(tsdf, res, q, ay.i1, az.i0, r10);
      quad16(tsdf, res, q, ay.i0, az.i1, r01);
      quad16(tsdf, res, q, ay.i1, az.i1, r11);
      gx = trilinear_of(r00[2], r00[3], r10[2], r10[3], r01[2], r01[3], r11[2], r11[3], xp.f, ay.f, az.f) -
           trilinear_of(r00[0], r00[1], r10[0], r10[1], r01[0], r01[1], r11[0], r11[1], xm.f, ay.f, az.f);
      // The outer rows: ym.i0 and yp.i1 at az.i0, az.i1; zm.i0 and zp.i1 at ay.i0, ay.i1.
      float16 ylo0a, ylo0b, ylo1a, ylo1b, yhi0a, yhi0b, yhi1a, yhi1b;
      vox_pair16(tsdf, res, ax, ym.i0, az.i0, &ylo0a, &ylo0b);
      vox_pair16(tsdf, res, ax, ym.i0, az.i1, &ylo1a, &ylo1b);
      vox_pair16(tsdf, res, ax, yp.i1, az.i0, &yhi0a, &yhi0b);
      vox_pair16(tsdf, res, ax, yp.i1, az.i1, &yhi1a, &yhi1b);
      gy = trilinear_of(r10[1], r10[2], yhi0a, yhi0b, r11[1], r11[2], yhi1a, yhi1b, ax.f, yp.f, az.f) -
           trilinear_of(ylo0a, ylo0b, r00[1], r00[2], ylo1a, ylo1b, r01[1], r01[2], ax.f, ym.f, az.f);
      float16 zlo0a, zlo0b, zlo1a, zlo1b, zhi0a, zhi0b, zhi1a, zhi1b;
      vox_pair16(tsdf, res, ax, ay.i0, zm.i0, &zlo0a, &zlo0b);
      vox_pair16(tsdf, res, ax, ay.i1, zm.i0, &zlo1a, &zlo1b);
      vox_pair16(tsdf, res, ax, ay.i0, zp.i1, &zhi0a, &zhi0b);
      vox_pair16(tsdf, res, ax, ay.i1, zp.i1, &zhi1a, &zhi1b);
      gz = trilinear_of(r01[1], r01[2], r11[1], r11[2], zhi0a, zhi0b, zhi1a, zhi1b, ax.f, ay.f, zp.f) -
           trilinear_of(zlo0a, zlo0b, zlo1a, zlo1b, r00[1], r00[2], r10[1], r10[2], ax.f, ay.f, zm.f);
    } else
#endif
    {
      gx = trilinear16(tsdf, res, xp, ay, az) - trilinear16(tsdf, res, xm, ay, az);
      gy = trilinear16(tsdf, res, ax, yp, az) - trilinear16(tsdf, res, ax, ym, az);
      gz = trilinear16(tsdf, res, ax, ay, zp) - trilinear16(tsdf, res, ax, ay, zm);
    }
  }
  const float16 len = sqrt(gx * gx + gy * gy + gz * gz);
  const int16 has_normal = found & (len > 0);
  const float16 inv = 1.0f / len;
  if (x0 + 16 <= W) {  // the whole packet in the row: three vector stores per map
    store3_run(ref_vertex, x0 + y * W, select((float16)0.0f, hx, found), select((float16)0.0f, hy, found),
               select((float16)0.0f, hz, found));
    store3_run(ref_normal, x0 + y * W, select((float16)INVALID_NORMAL, gx * inv, has_normal),
               select((float16)0.0f, gy * inv, has_normal), select((float16)0.0f, gz * inv, has_normal));
    return;
  }
  float vx[16], vy[16], vz[16], nx[16], ny[16], nz[16];
  vstore16(select((float16)0.0f, hx, found), 0, vx);
  vstore16(select((float16)0.0f, hy, found), 0, vy);
  vstore16(select((float16)0.0f, hz, found), 0, vz);
  vstore16(select((float16)INVALID_NORMAL, gx * inv, has_normal), 0, nx);
  vstore16(select((float16)0.0f, gy * inv, has_normal), 0, ny);
  vstore16(select((float16)0.0f, gz * inv, has_normal), 0, nz);
  for (int i = 0; i < 16 && x0 + i < W; ++i) {
    const uint p = x0 + i + y * W;
    vstore3((float3)(vx[i], vy[i], vz[i]), p, ref_vertex);
    vstore3((float3)(nx[i], ny[i], nz[i]), p, ref_normal);
  }
}

// RAYCAST_PACKETS packets of a row per work-item, a step of each in turn while any lane of any
// is marching (a finished packet's turn is skipped; each packet takes exactly its own steps).
// A march is a chain of dependent reads (each step's position comes from the last step's
// samples), and PoCL runs a work-group's work-items one after another: with one packet, the
// core waits on each gather. The host sets 4 on CPU devices; GPUs keep 1 (their threads hide the
// latency).
#ifndef RAYCAST_PACKETS
#define RAYCAST_PACKETS 1
#endif
// Pixels x0 .. x0 + 16 RAYCAST_PACKETS - 1 of row y (those inside the row).
INLINE void raycast_packets(__global float* ref_vertex, __global float* ref_normal, TsdfSource tsdf, const int x0,
                            const int y, const int W, const uint4 res, const float4 dim, const Mat4 pose,
                            const float4 k, const float step, const float largestep, __global const uchar* reach,
                            const uint4 blocks) {
  const float4 scale = (float4)((float)res.x / dim.x, (float)res.y / dim.y, (float)res.z / dim.z, 0);
  const float4 voxel = (float4)(dim.x / (float)res.x, dim.y / (float)res.y, dim.z / (float)res.z, 0);
  const float3 o = (float3)(pose.r[0].w, pose.r[1].w, pose.r[2].w);
  RayPacket16 m[RAYCAST_PACKETS];
#pragma unroll
  for (int i = 0; i < RAYCAST_PACKETS; ++i)
    packet_start(&m[i], tsdf, x0 + 16 * i, y, W, res, dim, scale, pose, k, largestep);
  for (;;) {
    int16 any = 0;
#pragma unroll
    for (int i = 0; i < RAYCAST_PACKETS; ++i) any |= m[i].active;
    if (!any16(any)) break;
#pragma unroll
    for (int i = 0; i < RAYCAST_PACKETS; ++i)
      if (any16(m[i].active)) packet_step(&m[i], tsdf, res, scale, voxel, o, step, largestep, reach, blocks);
  }
#pragma unroll
  for (int i = 0; i < RAYCAST_PACKETS; ++i)
    if (x0 + 16 * i < W) packet_finish(&m[i], ref_vertex, ref_normal, tsdf, x0 + 16 * i, y, W, res, scale, voxel, o);
}

// GPUs: a work-item per RAYCAST_PACKETS packets, (x0, y) from its id. CPU devices (RUN_SPLIT):
// bands of RAYCAST_BAND rows shared out (split_take); the host runs a few work-items per compute
// unit.
__kernel void raycast(__global float* ref_vertex, __global float* ref_normal, const uint2 size,
                      __global const short2* volume, const uint4 res, const float4 dim,
                      const Mat4 pose, const float4 k, const float step, const float largestep,
                      __global const uchar* reach, const uint4 blocks, __global const short* plane,
                      __global int* claim) {
#ifdef TSDF_PLANE
  const TsdfSource tsdf = plane;
#else
  const TsdfSource tsdf = volume;
#endif
  const int W = size.x, H = size.y;
#ifdef RUN_SPLIT
  const int bands = (H + RAYCAST_BAND - 1) / RAYCAST_BAND, home = split_home(claim);
  for (int band; (band = split_take(claim, home, bands)) >= 0;)
    for (int y = band * RAYCAST_BAND; y < min(H, (band + 1) * RAYCAST_BAND); ++y)
      for (int x0 = 0; x0 < W; x0 += 16 * RAYCAST_PACKETS)
        raycast_packets(ref_vertex, ref_normal, tsdf, x0, y, W, res, dim, pose, k, step, largestep, reach, blocks);
  split_done(claim);
#else
  (void)claim;
  const int x0 = get_global_id(0) * 16 * RAYCAST_PACKETS, y = get_global_id(1);
  if (x0 >= W || y >= H) return;
  raycast_packets(ref_vertex, ref_normal, tsdf, x0, y, W, res, dim, pose, k, step, largestep, reach, blocks);
#endif
}

__kernel void render_shaded(__global uchar* rgb, const uint count, __global const float* ref_vertex,
                            __global const float* ref_normal) {
  const uint p = get_global_id(0);
  if (p >= count) return;
  const float3 n = vload3(p, ref_normal);
  uchar c = 0;
  if (n.x != INVALID_NORMAL) {
    float3 l = (float3)(1, 1, -1) - vload3(p, ref_vertex);
    l = l * (1.0f / sqrt(l.x * l.x + l.y * l.y + l.z * l.z));
    const float diffuse = fmax(n.x * l.x + n.y * l.y + n.z * l.z, 0.0f);
    c = (uchar)(clamp(diffuse + 0.1f, 0.0f, 1.0f) * 255.0f);
  }
  rgb[3 * p] = c;
  rgb[3 * p + 1] = c;
  rgb[3 * p + 2] = c;
}

