// Seeded procedural surface textures for the generator's scene.
//
// Each material is a base colour modulated by multi-scale value noise (wavelengths 2.5 cm to
// 40 cm) with two layers of sharp-edged shapes on top (rectangles and discs on 30 cm and 9 cm
// grids, random colours): the smooth noise gives photometric gradients, the edges and corners
// give ORB/FAST-style features at several scales. Floors also get 50 cm tiles with grout.
#pragma once

#include <cstdint>
#include <vector>

namespace slamperf::generate {

enum class MaterialKind : uint8_t { Floor, Wall, Ceiling, Object };

struct Rgb {
  float r = 0, g = 0, b = 0;  // linear, 0..1
};

class TextureSet {
 public:
  TextureSet(uint64_t seed, const std::vector<MaterialKind>& materials);

  // Albedo of `material` at surface coordinates (u, v) in metres.
  Rgb albedo(int material, float u, float v) const;

 private:
  struct Material {
    MaterialKind kind;
    uint32_t salt;
    Rgb base;
    Rgb palette[4];
  };
  std::vector<Material> materials_;
};

}  // namespace slamperf::generate
