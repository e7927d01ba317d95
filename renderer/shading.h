#pragma once
// The one shading model both backends evaluate, written once here in C++ and
// mirrored line by line in GLSL (osmesa_shaders.cpp). All arithmetic is in
// float, in the order written, so that the two agree to rounding.
//
//   albedo   bilinear sample of the material's baked sRGB8 texture, decoded
//            to linear through a 256-entry table, texel centres at
//            (i + 0.5) / size, repeat wrapping; uv are metres on the surface
//            and one texture covers Material::tile_size_m.
//   light    linear = albedo * (ambient + lamp + overhead), where
//              lamp     = kLampGain * max(0, n . l) / (1 + |L|^2 / kLampRange^2)
//                         a point light at the camera centre (a head lamp:
//                         walls at different angles to the view, corners and
//                         end walls get different brightness);
//              overhead = kOverheadGain * max(0, n_z)
//                         the corridor's ceiling lights as a uniform downward
//                         light: it reaches the ground but not the vertical
//                         walls, so every ground-wall boundary is an edge.
//   encode   sRGB 8-bit code = number of the 255 code thresholds below the
//            linear value (a binary search, exact in both backends).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "worlds/world.h"

namespace hallway::render_detail {

inline constexpr float kAmbient = 0.16f;
inline constexpr float kLampGain = 0.95f;
inline constexpr float kLampRange = 6.0f;  // metres: the lamp's brightness halves here
inline constexpr float kOverheadGain = 0.35f;

// Conversion tables shared by both backends.
struct SrgbTables {
  std::array<float, 256> decode;      // sRGB code -> linear
  std::array<float, 255> thresholds;  // linear value where code k becomes k + 1
  SrgbTables();
  std::uint8_t Encode(float linear) const {
    int idx = 0;
    for (int step = 128; step > 0; step >>= 1) {
      if (thresholds[idx + step - 1] < linear) idx += step;
    }
    return static_cast<std::uint8_t>(idx);
  }
};

// All material textures of a world packed one after the other (RGBA8, alpha
// unused) with each material's place in the pack.
struct TextureAtlas {
  struct Entry {
    std::uint32_t offset = 0;  // first texel
    std::int32_t width = 0;
    std::int32_t height = 0;
    float texels_per_u = 1.0f;  // width / tile_size_m[0]
    float texels_per_v = 1.0f;  // height / tile_size_m[1]
    std::int32_t wrap_u = 0;    // a multiple of width >= 2^24 (for repeat wrapping)
    std::int32_t wrap_v = 0;    // a multiple of height >= 2^24
  };
  std::vector<Entry> entries;           // one per World::materials
  std::vector<std::uint8_t> rgba;       // 4 bytes per texel
  // Throws InputError for an empty texture or a non-positive tile size.
  static TextureAtlas Build(const std::vector<Material>& materials);
};

// Linear albedo of material `m` at surface coordinates uv.
Eigen::Vector3f SampleAlbedo(const TextureAtlas& atlas, const SrgbTables& srgb, int m, float u, float v);

// Linear radiance of a surface point with unit normal n_world, seen by a
// camera (and lit by its lamp) at c_world.
inline Eigen::Vector3f ShadeLinear(const Eigen::Vector3f& albedo, const Eigen::Vector3f& p_world,
                                   const Eigen::Vector3f& n_world, const Eigen::Vector3f& c_world) {
  const float lx = c_world.x() - p_world.x();
  const float ly = c_world.y() - p_world.y();
  const float lz = c_world.z() - p_world.z();
  const float d2 = lx * lx + ly * ly + lz * lz;
  const float inv_d = 1.0f / std::sqrt(d2);
  const float cos_l = std::max(0.0f, (n_world.x() * lx + n_world.y() * ly + n_world.z() * lz) * inv_d);
  const float lamp = kLampGain * cos_l / (1.0f + d2 * (1.0f / (kLampRange * kLampRange)));
  const float overhead = kOverheadGain * std::max(0.0f, n_world.z());
  const float light = kAmbient + lamp + overhead;
  return albedo * light;
}

}  // namespace hallway::render_detail
