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
#include <cstring>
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

  // The sRGB code of a linear value: the number of thresholds below it
  // (a binary search; the GLSL mirror runs exactly this loop).
  std::uint8_t EncodeBySearch(float linear) const {
    int idx = 0;
    for (int step = 128; step > 0; step >>= 1) {
      if (thresholds[idx + step - 1] < linear) idx += step;
    }
    return static_cast<std::uint8_t>(idx);
  }
  // The same function, faster: the float's top bits pick a bucket that
  // holds at most one threshold (buckets are 2^-8 wide relative, thresholds
  // at least 0.8% apart), so one comparison finishes it. Equal to
  // EncodeBySearch for every float (checked exhaustively in a test).
  std::uint8_t Encode(float linear) const {
    if (!(linear > 0.0f)) return 0;
    if (linear >= 1.0f) return 255;
    std::uint32_t bits;
    std::memcpy(&bits, &linear, sizeof bits);
    const std::uint8_t lo = bucket_code[bits >> kBucketShift];
    return lo == 255 ? lo : static_cast<std::uint8_t>(lo + (thresholds[lo] < linear ? 1 : 0));
  }

  static constexpr int kBucketShift = 15;
  // Code of the smallest float of each bucket of [0, 1).
  std::vector<std::uint8_t> bucket_code;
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
    std::int32_t mask_u = -1;   // width - 1 for a power-of-two width, else -1
    std::int32_t mask_v = -1;   // height - 1 for a power-of-two height, else -1
  };
  std::vector<Entry> entries;           // one per World::materials
  std::vector<std::uint8_t> rgba;       // 4 bytes per texel
  // Throws InputError for an empty texture or a non-positive tile size.
  static TextureAtlas Build(const std::vector<Material>& materials);
};

// floor(x), exactly, without a libm call on baseline x86-64 (floats of
// magnitude >= 2^23 are integers already; NaN passes through).
inline float FloorExact(float x) {
  if (!(std::abs(x) < 8388608.0f)) return x;
  const float t = static_cast<float>(static_cast<int>(x));
  return t > x ? t - 1.0f : t;
}

// The four texels of a bilinear lookup whose lower corner is texel
// (s0, t0) (already floored), repeat-wrapped, as pointers to RGBA8 texels:
// c00 at (x0, y0), c10 at (x1, y0), c01 at (x0, y1), c11 at (x1, y1).
struct BilinearTexels {
  const std::uint8_t* c00;
  const std::uint8_t* c10;
  const std::uint8_t* c01;
  const std::uint8_t* c11;
};

inline BilinearTexels FetchBilinearTexels(const TextureAtlas& atlas, const TextureAtlas::Entry& e, float s0, float t0) {
  // Repeat wrapping: |s0|, |t0| <= 2^24 after clamping, so adding a
  // positive multiple of the size >= 2^24 makes the remainder well defined.
  const int xi = static_cast<int>(std::clamp(s0, -16777216.0f, 16777216.0f)) + e.wrap_u;
  const int yi = static_cast<int>(std::clamp(t0, -16777216.0f, 16777216.0f)) + e.wrap_v;
  // Non-negative here, so a mask equals % for power-of-two sizes.
  const int x0 = e.mask_u >= 0 ? (xi & e.mask_u) : xi % e.width;
  const int y0 = e.mask_v >= 0 ? (yi & e.mask_v) : yi % e.height;
  const int x1 = x0 + 1 == e.width ? 0 : x0 + 1;
  const int y1 = y0 + 1 == e.height ? 0 : y0 + 1;
  const std::uint8_t* base = atlas.rgba.data() + static_cast<std::size_t>(e.offset) * 4;
  return {base + (static_cast<std::size_t>(y0) * e.width + x0) * 4, base + (static_cast<std::size_t>(y0) * e.width + x1) * 4,
          base + (static_cast<std::size_t>(y1) * e.width + x0) * 4, base + (static_cast<std::size_t>(y1) * e.width + x1) * 4};
}

// Linear albedo of material `m` at surface coordinates uv.
inline Eigen::Vector3f SampleAlbedo(const TextureAtlas& atlas, const SrgbTables& srgb, int m, float u, float v) {
  const TextureAtlas::Entry& e = atlas.entries[m];
  // Texel coordinates with texel centres at integers.
  const float s = u * e.texels_per_u - 0.5f;
  const float t = v * e.texels_per_v - 0.5f;
  const float s0 = FloorExact(s);
  const float t0 = FloorExact(t);
  const float fs = s - s0;
  const float ft = t - t0;
  const auto [c00, c10, c01, c11] = FetchBilinearTexels(atlas, e, s0, t0);
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const float a = srgb.decode[c00[c]];
    const float b = srgb.decode[c10[c]];
    const float cc = srgb.decode[c01[c]];
    const float d = srgb.decode[c11[c]];
    const float top = a + (b - a) * fs;
    const float bottom = cc + (d - cc) * fs;
    out[c] = top + (bottom - top) * ft;
  }
  return out;
}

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
