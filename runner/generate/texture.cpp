#include "runner/generate/texture.h"

#include <cmath>

#include "runner/generate/hash_random.h"

namespace slamperf::generate {
namespace {

uint32_t lattice_hash(int32_t ix, int32_t iy, uint32_t salt) {
  return hash32(static_cast<uint32_t>(ix) * 0x8da6b343u ^ static_cast<uint32_t>(iy) * 0xd8163841u ^
                salt);
}

// Value noise in [0, 1]: bilinear interpolation of lattice values with a smoothstep fade.
float value_noise(float x, float y, uint32_t salt) {
  const float fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<int32_t>(fx), iy = static_cast<int32_t>(fy);
  float tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  const float v00 = to_unit_f(lattice_hash(ix, iy, salt));
  const float v10 = to_unit_f(lattice_hash(ix + 1, iy, salt));
  const float v01 = to_unit_f(lattice_hash(ix, iy + 1, salt));
  const float v11 = to_unit_f(lattice_hash(ix + 1, iy + 1, salt));
  const float a = v00 + (v10 - v00) * tx, b = v01 + (v11 - v01) * tx;
  return a + (b - a) * ty;
}

// Fractal sum of 5 octaves, wavelengths 0.4 m down to 2.5 cm; result in [0, 1].
float fbm(float u, float v, uint32_t salt) {
  float sum = 0, amplitude = 0.5f, frequency = 2.5f, norm = 0;
  for (int octave = 0; octave < 5; ++octave) {
    sum += amplitude * value_noise(u * frequency, v * frequency, salt + 0x9e37u * octave);
    norm += amplitude;
    amplitude *= 0.55f;
    frequency *= 2.0f;
  }
  return sum / norm;
}

Rgb scale(Rgb c, float s) { return {c.r * s, c.g * s, c.b * s}; }

Rgb random_colour(uint64_t key, float lo, float hi) {
  auto channel = [&](uint64_t k) { return lo + (hi - lo) * static_cast<float>(to_unit(mix64(k))); };
  return {channel(key * 3 + 0), channel(key * 3 + 1), channel(key * 3 + 2)};
}

// One layer of shapes on a square grid of `cell` metres: each cell holds, with probability
// `density`, a rectangle or a disc of a palette colour. Returns the palette index or -1.
int shape_at(float u, float v, float cell, float density, uint32_t salt) {
  const float gu = u / cell, gv = v / cell;
  const float cu = std::floor(gu), cv = std::floor(gv);
  const uint32_t h = lattice_hash(static_cast<int32_t>(cu), static_cast<int32_t>(cv), salt);
  if (to_unit_f(h) >= density) return -1;
  const uint32_t h2 = hash32(h ^ 0x68e31da4u), h3 = hash32(h2 ^ 0xb5297a4du);
  // Shape centre within the cell, half-sizes 15-45 % of the cell.
  const float centre_u = 0.3f + 0.4f * to_unit_f(h2), centre_v = 0.3f + 0.4f * to_unit_f(h3);
  const float half_u = 0.15f + 0.3f * to_unit_f(hash32(h3 ^ 0x1b873593u));
  const float half_v = 0.15f + 0.3f * to_unit_f(hash32(h2 ^ 0xcc9e2d51u));
  const float du = gu - cu - centre_u, dv = gv - cv - centre_v;
  const bool disc = (h & 0x100u) != 0;
  const bool inside = disc ? (du * du + dv * dv < half_u * half_u)
                           : (std::fabs(du) < half_u && std::fabs(dv) < half_v);
  return inside ? static_cast<int>((h >> 12) & 3u) : -1;
}

}  // namespace

TextureSet::TextureSet(uint64_t seed, const std::vector<MaterialKind>& materials) {
  for (size_t i = 0; i < materials.size(); ++i) {
    const uint64_t key = hash_combine(seed, 0x7e47u + i);
    Material m;
    m.kind = materials[i];
    m.salt = static_cast<uint32_t>(mix64(key));
    m.base = random_colour(key, 0.35f, 0.85f);
    for (int p = 0; p < 4; ++p) {
      // Alternate dark and light palette entries so shapes contrast with any base colour.
      const bool dark = (p % 2) == 0;
      m.palette[p] = random_colour(hash_combine(key, 17 + p), dark ? 0.02f : 0.6f, dark ? 0.3f : 1.0f);
    }
    materials_.push_back(m);
  }
}

Rgb TextureSet::albedo(int material, float u, float v) const {
  const Material& m = materials_[static_cast<size_t>(material)];
  const float n = fbm(u, v, m.salt);
  Rgb c = scale(m.base, 0.45f + 0.9f * n * n);
  if (m.kind == MaterialKind::Floor) {
    // 50 cm tiles with 1 cm grout and a per-tile brightness.
    const float tu = u / 0.5f, tv = v / 0.5f;
    const float fu = tu - std::floor(tu), fv = tv - std::floor(tv);
    if (fu < 0.02f || fv < 0.02f) return scale(m.base, 0.15f);
    const uint32_t th = lattice_hash(static_cast<int32_t>(std::floor(tu)),
                                     static_cast<int32_t>(std::floor(tv)), m.salt ^ 0xa511e9b3u);
    c = scale(c, 0.7f + 0.5f * to_unit_f(th));
  }
  const float coarse_density = m.kind == MaterialKind::Ceiling ? 0.35f : 0.55f;
  if (int p = shape_at(u, v, 0.3f, coarse_density, m.salt ^ 0x3c6ef372u); p >= 0)
    c = scale(m.palette[p], 0.8f + 0.4f * n);
  if (int p = shape_at(u, v, 0.09f, 0.3f, m.salt ^ 0xa54ff53au); p >= 0)
    c = scale(m.palette[(p + 1) & 3], 0.8f + 0.4f * n);
  return c;
}

}  // namespace slamperf::generate
