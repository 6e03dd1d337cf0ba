// ORB extraction kernels (OpenCL C 1.2): pyramid, FAST scores and peaks, Gaussian blur,
// orientation and rotated BRIEF. Every level lives in one buffer at its own offset with a row
// step equal to its width; the per-pixel kernels run over all levels' rows in one launch, a
// row table giving each global row's (level offset, cols, rows, row in the level). The integer kernels (pyramid, FAST, blur) compute the CPU back-end's
// values exactly; orientation and descriptor use float where the CPU uses double.
#pragma OPENCL FP_CONTRACT OFF

// One pyramid level from the one above, OpenCV's INTER_LINEAR for 8-bit images in its fixed
// point: per destination column and row (o0, o1, c0, c1), source offsets and 11-bit weights;
// the rows' sums scaled down by 16, weighted by the high half of a 16-bit product, rounded.
__kernel void resize_level(__global const uchar* src_base, int src_offset, int src_cols,
                           __global uchar* dst_base, int dst_offset, int dst_cols, int dst_rows,
                           __global const int4* x_taps, __global const int4* y_taps) {
  const int x0 = get_global_id(0) * 16, y = get_global_id(1);
  if (x0 >= dst_cols || y >= dst_rows) return;
  const int4 ty = y_taps[y];
  __global const uchar* r0 = src_base + src_offset + ty.x * src_cols;
  __global const uchar* r1 = src_base + src_offset + ty.y * src_cols;
  __global uchar* out = dst_base + dst_offset + y * dst_cols;
  const int x1 = min(x0 + 16, dst_cols);
  for (int x = x0; x < x1; ++x) {
    const int4 tx = x_taps[x];
    const int h0 = r0[tx.x] * tx.z + r0[tx.y] * tx.w;
    const int h1 = r1[tx.x] * tx.z + r1[tx.y] * tx.w;
    const int v = (((h0 >> 4) * ty.z) >> 16) + (((h1 >> 4) * ty.w) >> 16);
    out[x] = convert_uchar_sat((v + 2) >> 2);
  }
}

// FAST's score (cv::FAST's corner score: the largest threshold at which 9 contiguous pixels of
// the radius-3 circle are all brighter, or all darker, by more than it), 0 below `min_t`.
#define ARC_BEST(T, x, best)                                                   \
  {                                                                            \
    T m2[16], m4[16];                                                          \
    _Pragma("unroll") for (int k = 0; k < 16; ++k) m2[k] = min(x[k], x[(k + 1) & 15]);           \
    for (int k = 0; k < 16; ++k) m4[k] = min(m2[k], m2[(k + 2) & 15]);         \
    best = (T)(0);                                                             \
    for (int k = 0; k < 16; ++k)                                               \
      best = max(best, min(min(m4[k], m4[(k + 4) & 15]), x[(k + 8) & 15]));    \
  }

__constant int2 kCircle[16] = {(int2)(0, 3),  (int2)(1, 3),   (int2)(2, 2),   (int2)(3, 1),
                               (int2)(3, 0),  (int2)(3, -1),  (int2)(2, -2),  (int2)(1, -3),
                               (int2)(0, -3), (int2)(-1, -3), (int2)(-2, -2), (int2)(-3, -1),
                               (int2)(-3, 0), (int2)(-3, 1),  (int2)(-2, 2),  (int2)(-1, 3)};

uchar16 score16(__global const uchar* c, int step, uchar min_t) {
  const uchar16 v = vload16(0, c);
  uchar16 b[16], d[16];
  for (int k = 0; k < 16; ++k) {
    const uchar16 p = vload16(0, c + kCircle[k].y * step + kCircle[k].x);
    b[k] = sub_sat(p, v);
    d[k] = sub_sat(v, p);
  }
  uchar16 bb, bd;
  ARC_BEST(uchar16, b, bb);
  ARC_BEST(uchar16, d, bd);
  const uchar16 a = max(bb, bd);
  return select((uchar16)(0), a - (uchar16)(1), a > (uchar16)(min_t));
}

uchar score1(__global const uchar* c, int step, uchar min_t) {
  const uchar v = c[0];
  uchar b[16], d[16];
  for (int k = 0; k < 16; ++k) {
    const uchar p = c[kCircle[k].y * step + kCircle[k].x];
    b[k] = sub_sat(p, v);
    d[k] = sub_sat(v, p);
  }
  uchar bb, bd;
  ARC_BEST(uchar, b, bb);
  ARC_BEST(uchar, d, bd);
  const uchar a = max(bb, bd);
  return a > min_t ? (uchar)(a - 1) : (uchar)(0);
}

// A work-item per 16 pixels of a row of the area [border, cols - border) x [border, rows -
// border) (the row's last block moved back to end at the area's edge); areas narrower than 16
// pixels one pixel at a time.
// The area row of this work-item's block (start: first pixel of the area's row in the level
// buffers, cols: the level's width, n: the area's width); false where the block has none.
bool area_block(__global const int4* row_table, int border, int* start, int* cols, int* n) {
  const int4 r = row_table[get_global_id(1)];
  *cols = r.y;
  *n = r.y - 2 * border;
  *start = r.x + r.w * r.y + border;
  return (int)get_global_id(0) * 16 < *n && r.w >= border && r.w < r.z - border;
}

__kernel void fast_scores(__global const uchar* base, __global const int4* row_table, int border, int min_t,
                          __global uchar* score_base) {
  int start, cols, n;
  if (!area_block(row_table, border, &start, &cols, &n)) return;
  const int block = get_global_id(0);
  __global const uchar* row = base + start;
  __global uchar* out = score_base + start;
  if (n < 16) {
    for (int x = 0; x < n; ++x) out[x] = score1(row + x, cols, (uchar)min_t);
    return;
  }
  const int x = min(block * 16, n - 16);
  vstore16(score16(row + x, cols, (uchar)min_t), 0, out + x);
}

// Peaks: the score where it is above all 8 neighbours' (outside the area the scores are 0).
__kernel void fast_peaks(__global const uchar* score_base, __global const int4* row_table, int border,
                         __global uchar* peak_base) {
  int start, cols, n;
  if (!area_block(row_table, border, &start, &cols, &n)) return;
  const int block = get_global_id(0);
  __global const uchar* s = score_base + start;
  __global uchar* out = peak_base + start;
  if (n >= 16) {
    __global const uchar* c = s + min(block * 16, n - 16);
    const uchar16 v = vload16(0, c);
    const uchar16 around =
        max(max(max(vload16(0, c - cols - 1), vload16(0, c - cols)), max(vload16(0, c - cols + 1), vload16(0, c - 1))),
            max(max(vload16(0, c + 1), vload16(0, c + cols - 1)), max(vload16(0, c + cols), vload16(0, c + cols + 1))));
    vstore16(select((uchar16)(0), v, v > around), 0, out + (c - s));
    return;
  }
  for (int x = 0; x < n; ++x) {
    __global const uchar* c = s + x;
    const uchar v = c[0];
    const uchar around = max(max(max(c[-cols - 1], c[-cols]), max(c[-cols + 1], c[-1])),
                             max(max(c[1], c[cols - 1]), max(c[cols], c[cols + 1])));
    out[x] = v > around ? v : (uchar)(0);
  }
}

// Reflect-101 index into [0, n).
int reflect101(int i, int n) {
  i = i < 0 ? -i : i;
  return i >= n ? 2 * n - 2 - i : i;
}

// The 7x7 Gaussian as OpenCV's 8-bit blur computes it: 8-bit fixed-point weights `w` (summing
// to 256), rows first into 16 bits, then columns, rounded.
// A work-item per 16 pixels of a row: vector loads where the taps stay inside the row, each
// pixel with reflected taps at the row's ends.
__kernel void blur_rows(__global const uchar* base, __global const int4* row_table, __constant int* w,
                        __global ushort* tmp) {
  const int4 r = row_table[get_global_id(1)];
  const int offset = r.x, cols = r.y, y = r.w;
  const int x0 = get_global_id(0) * 16;
  if (x0 >= cols) return;
  __global const uchar* row = base + offset + y * cols;
  __global ushort* out = tmp + offset + y * cols;
  if (x0 >= 3 && x0 + 16 + 3 <= cols) {
    uint16 sum = (uint16)(0);
#pragma unroll
    for (int i = 0; i < 7; ++i) sum += (uint)w[i] * convert_uint16(vload16(0, row + x0 + i - 3));
    vstore16(convert_ushort16(sum), 0, out + x0);
    return;
  }
  for (int x = x0; x < min(x0 + 16, cols); ++x) {
    uint sum = 0;
    for (int i = 0; i < 7; ++i) sum += (uint)w[i] * row[reflect101(x + i - 3, cols)];
    out[x] = (ushort)sum;
  }
}

__kernel void blur_columns(__global const ushort* tmp, __global const int4* row_table, __constant int* w,
                           __global uchar* out_base) {
  const int4 r = row_table[get_global_id(1)];
  const int offset = r.x, cols = r.y, rows = r.z, y = r.w;
  const int x0 = get_global_id(0) * 16;
  if (x0 >= cols) return;
  __global uchar* out = out_base + offset + y * cols;
  if (x0 + 16 <= cols) {
    uint16 sum = (uint16)(0);
#pragma unroll
    for (int j = 0; j < 7; ++j)
      sum += (uint)w[j] * convert_uint16(vload16(0, tmp + offset + reflect101(y + j - 3, rows) * cols + x0));
    vstore16(convert_uchar16_sat((sum + (uint16)(32768u)) >> 16), 0, out + x0);
    return;
  }
  for (int x = x0; x < cols; ++x) {
    uint sum = 0;
    for (int j = 0; j < 7; ++j) sum += (uint)w[j] * tmp[offset + reflect101(y + j - 3, rows) * cols + x];
    out[x] = convert_uchar_sat((sum + 32768u) >> 16);
  }
}

// Per keypoint (x, y, level): the intensity-centroid angle over the radius-15 disc of the level
// (row half-widths `extent`), and the 256 tests of the pattern (point pairs, `pattern`) rotated
// by it on the smoothed level. `levels` holds each level's (offset, cols).
__kernel void orient_describe(__global const uchar* pyramid, __global const uchar* smoothed,
                              __constant int2* levels, __global const int4* keys, int count,
                              __constant int* extent, __constant char2* pattern, __global float* angles,
                              __global uchar* descriptors) {
  const int i = get_global_id(0);
  if (i >= count) return;
  const int4 k = keys[i];
  const int2 level = levels[k.z];
  const int step = level.y;
  __global const uchar* centre = pyramid + level.x + k.y * step + k.x;
  int m10 = 0, m01 = 0;
  for (int u = -15; u <= 15; ++u) m10 += u * centre[u];
  for (int v = 1; v <= 15; ++v) {
    __global const uchar* below = centre + v * step;
    __global const uchar* above = centre - v * step;
    int row_diff = 0;
    const int d = extent[v];
    for (int u = -d; u <= d; ++u) {
      row_diff += below[u] - above[u];
      m10 += u * (below[u] + above[u]);
    }
    m01 += v * row_diff;
  }
  float deg = atan2((float)m01, (float)m10) * (180.f / M_PI_F);
  if (deg < 0) deg += 360.f;
  if (deg >= 360.f) deg -= 360.f;
  angles[i] = deg;

  const float a = deg * (M_PI_F / 180.f);
  const float c = cos(a), s = sin(a);
  __global const uchar* sc = smoothed + level.x + k.y * step + k.x;
  for (int byte = 0; byte < 32; ++byte) {
    uint bits = 0;
    for (int bit = 0; bit < 8; ++bit) {
      const int t = 2 * (byte * 8 + bit);
      const float x1 = pattern[t].x, y1 = pattern[t].y, x2 = pattern[t + 1].x, y2 = pattern[t + 1].y;
      const float r1 = s * x1 + c * y1, c1 = c * x1 - s * y1, r2 = s * x2 + c * y2, c2 = c * x2 - s * y2;
      const int o1 = (int)(r1 + (r1 >= 0 ? 0.5f : -0.5f)) * step + (int)(c1 + (c1 >= 0 ? 0.5f : -0.5f));
      const int o2 = (int)(r2 + (r2 >= 0 ? 0.5f : -0.5f)) * step + (int)(c2 + (c2 >= 0 ? 0.5f : -0.5f));
      bits |= (sc[o1] < sc[o2] ? 1u : 0u) << bit;
    }
    descriptors[i * 32 + byte] = (uchar)bits;
  }
}
