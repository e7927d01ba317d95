#pragma once
// The one shading model both backends evaluate, written once here in C++ and
// mirrored line by line in GLSL (osmesa_shaders.cpp). All arithmetic is in
// float, in the order written, so that the two agree to rounding.
//
//   albedo   bilinear sample of the material's baked sRGB8 texture, decoded
//            to linear through a 256-entry table of half-precision values
//            (once, when the atlas is built), texel centres at (i + 0.5) / size, repeat wrapping; uv
//            are metres on the surface and one texture covers
//            Material::tile_size_m. Texel coordinates are computed at the
//            triangle corners (TriangleTexelCoords) and interpolated.
//   normal   one per triangle (TriangleNormal), not interpolated.
//   light    linear = albedo * (ambient + lamp + overhead), where
//              lamp     = kLampGain * max(0, n . L) / (|L| (1 + |L|^2 / kLampRange^2))
//                         (n . l for the unit vector l = L / |L|, in one division)
//                         a point light at the camera centre (a head lamp:
//                         walls at different angles to the view, corners and
//                         end walls get different brightness);
//              overhead = kOverheadGain * max(0, n_z)
//                         the corridor's ceiling lights as a uniform downward
//                         light: it reaches the ground but not the vertical
//                         walls, so every ground-wall boundary is an edge.
//   encode   sRGB 8-bit code = number of the 255 code thresholds below the
//            linear value (exact in both backends: SrgbTables::Encode).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.h"
#include "worlds/world.h"

namespace hallway::render_detail {

inline constexpr float kAmbient = 0.16f;
inline constexpr float kLampGain = 0.95f;
inline constexpr float kLampRange = 6.0f;  // metres: the lamp's brightness halves here
inline constexpr float kOverheadGain = 0.35f;

// Conversion tables shared by both backends.
struct SrgbTables {
  std::array<float, 256> decode;      // sRGB code -> linear
  // decode rounded to half precision (11 significant bits, 0.05% at most):
  // the texel values of the atlas. A GL RGBA16F texture holds them exactly,
  // so both backends read the same values and llvmpipe fetches half the
  // bytes; the rounding is far below an 8-bit output step.
  std::array<float, 256> texel;
  std::array<float, 255> thresholds;  // linear value where code k becomes k + 1
  SrgbTables();

  // The sRGB code of a linear value: the number of thresholds below it
  // (a binary search: the definition, which tests hold Encode to).
  std::uint8_t EncodeBySearch(float linear) const {
    int idx = 0;
    for (int step = 128; step > 0; step >>= 1) {
      if (thresholds[idx + step - 1] < linear) idx += step;
    }
    return static_cast<std::uint8_t>(idx);
  }
  // The same function, faster: the float's top bits pick a bucket that
  // holds at most one threshold (buckets are 2^-8 wide relative, thresholds
  // at least 0.8% apart), and one table entry holds both the bucket's code
  // and where in the bucket its threshold lies, so one lookup and one
  // integer comparison finish it (positive floats order as their bits).
  // Equal to EncodeBySearch for every float (checked in a test).
  std::uint8_t Encode(float linear) const {
    if (!(linear > 0.0f)) return 0;
    if (linear >= 1.0f) return 255;
    std::uint32_t bits;
    std::memcpy(&bits, &linear, sizeof bits);
    const std::uint32_t e = buckets[bits >> kBucketShift];
    return static_cast<std::uint8_t>((e >> 16) + ((bits & kLowMask) > (e & 0xFFFFu) ? 1 : 0));
  }

  static constexpr int kBucketShift = 15;
  static constexpr std::uint32_t kLowMask = (1u << kBucketShift) - 1;
  static constexpr std::uint32_t kBuckets = 1u << 15;  // [0, 2.0): bits of 2.0f >> kBucketShift
  // One entry per bucket of [0, 2) (a float's bits >> kBucketShift; 2^15
  // buckets, so an index saturated to 16 signed bits is always one): the
  // code of the bucket's smallest float << 16 | the low kBucketShift bits of
  // the threshold inside the bucket (kLowMask when it holds none: no float
  // of the bucket is above that). Buckets from 1.0 on have code 255.
  std::vector<std::uint32_t> buckets;
};

// All material textures of a world packed one after the other, already
// decoded to linear through SrgbTables::texel (floats, 4 per texel, alpha 0):
// both backends read these very values (the Embree backend with one SSE load
// per texel, GL from an RGBA16F texture buffer, which holds them exactly),
// so no decode happens per pixel.
// Each texture is stored with one extra column and one extra row, copies of
// its column 0 and row 0: the 2 x 2 footprint of a bilinear lookup at the
// wrapped texel (x0, y0) is then always (x0, y0), (x0 + 1, y0), (x0, y0 + 1),
// (x0 + 1, y0 + 1) of the padded texture, with no wrap for the second texel.
// Memory in 2 MB-aligned blocks the kernel is asked to back with huge
// pages (transparent huge pages in madvise mode): the texel fetches of a
// frame land all over a 20 MB atlas, and with 4 kB pages most of them would
// also miss the TLB.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(std::size_t n);
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

struct TextureAtlas {
  struct Entry {
    std::uint32_t offset = 0;  // first texel (of the padded texture)
    std::int32_t width = 0;    // texels, a power of two
    std::int32_t height = 0;   // texels, a power of two
    std::int32_t stride = 0;   // width + 1: texels per padded row
    float texels_per_u = 1.0f;  // width / tile_size_m[0]
    float texels_per_v = 1.0f;  // height / tile_size_m[1]
  };
  std::vector<Entry> entries;  // one per World::materials
  std::vector<float, HugePageAllocator<float>> linear;  // 4 floats per texel: r, g, b, 0
  // Throws InputError for an empty texture, a size that is not a power of
  // two, or a non-positive tile size.
  static TextureAtlas Build(const std::vector<Material>& materials, const SrgbTables& srgb);
};

// Texel coordinates (s, t) of the three corners of a triangle whose corners
// are at surface points uv[i] (metres) on material e, texel centres at
// integers: what both backends interpolate over the triangle (computed once
// per triangle, so no pixel pays for the scaling). Each of s and t is
// shifted by the same whole number of texture sizes at the three corners
// (repeat wrapping makes that the same texels) so that every corner is
// more than one texture size above 0: then every point of the triangle has
// s, t > 0 and its floor is its truncation, which is what the SIMD code
// computes. Throws InputError where a corner lies 2^22 texels or more from
// the origin (where floats no longer resolve a texel's fraction).
inline std::array<Eigen::Vector2f, 3> TriangleTexelCoords(const TextureAtlas::Entry& e, const std::array<Eigen::Vector2f, 3>& uv) {
  std::array<Eigen::Vector2d, 3> st;
  for (int i = 0; i < 3; ++i) st[i] = {uv[i].x() * static_cast<double>(e.texels_per_u) - 0.5, uv[i].y() * static_cast<double>(e.texels_per_v) - 0.5};
  const double size[2] = {static_cast<double>(e.width), static_cast<double>(e.height)};
  std::array<Eigen::Vector2f, 3> out;
  for (int c = 0; c < 2; ++c) {
    const double lowest = std::min({st[0][c], st[1][c], st[2][c]});
    const double shift = size[c] * (std::floor(-lowest / size[c]) + 2.0);  // lowest + shift in (size, 2 size]
    for (int i = 0; i < 3; ++i) {
      const double x = st[i][c] + shift;
      if (!(std::abs(st[i][c]) < 4194304.0 && x < 8388608.0))
        ThrowInputError("world.mesh", "texture coordinates of " + std::to_string(st[i][c]) + " texels: surfaces must lie within 2^22 texels of the origin");
      out[i][c] = static_cast<float>(x);
    }
  }
  return out;
}

// TriangleTexelCoords of triangle t of the mesh, on its material's texture.
inline std::array<Eigen::Vector2f, 3> TriangleTexelCoords(const TextureAtlas& atlas, const Mesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  return TriangleTexelCoords(atlas.entries[mesh.materials[t]], {mesh.uvs[tri[0]], mesh.uvs[tri[1]], mesh.uvs[tri[2]]});
}

// Index in TextureAtlas::linear (in texels) of the lower corner of the
// bilinear footprint whose texel is (xi, yi), repeat-wrapped; the other
// three are +1, +stride and +stride + 1. (The sizes are powers of two, so
// the mask is the remainder.)
inline std::size_t FootprintIndex(const TextureAtlas::Entry& e, int xi, int yi) {
  const int x0 = xi & (e.width - 1);
  const int y0 = yi & (e.height - 1);
  return e.offset + static_cast<std::size_t>(y0) * e.stride + x0;
}

// Linear albedo of material `m` at texel coordinates (s, t)
// (TriangleTexelCoords, interpolated): bilinear between texel centres,
// repeat wrapping. s, t > 0 and below 2^23, so the floor is the truncation,
// as both backends take it.
inline Eigen::Vector3f SampleAlbedo(const TextureAtlas& atlas, int m, float s, float t) {
  const TextureAtlas::Entry& e = atlas.entries[m];
  const int xi = static_cast<int>(s);
  const int yi = static_cast<int>(t);
  const float fs = s - static_cast<float>(xi);
  const float ft = t - static_cast<float>(yi);
  const float* c00 = atlas.linear.data() + 4 * FootprintIndex(e, xi, yi);
  const float* c10 = c00 + 4;
  const float* c01 = c00 + 4 * e.stride;
  const float* c11 = c01 + 4;
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const float top = c00[c] + (c10[c] - c00[c]) * fs;
    const float bottom = c01[c] + (c11[c] - c01[c]) * fs;
    out[c] = top + (bottom - top) * ft;
  }
  return out;
}

// The shading normal of triangle t: the normalised sum of its vertex
// normals (in double). The world meshes have one normal per face, so this
// is that normal; the same for every pixel of the triangle in both backends
// (no per-pixel interpolation or normalisation).
Eigen::Vector3f TriangleNormal(const Mesh& mesh, std::size_t t);

// Linear radiance of a surface point with unit normal n_world, seen by a
// camera (and lit by its lamp) at c_world.
inline Eigen::Vector3f ShadeLinear(const Eigen::Vector3f& albedo, const Eigen::Vector3f& p_world,
                                   const Eigen::Vector3f& n_world, const Eigen::Vector3f& c_world) {
  const float lx = c_world.x() - p_world.x();
  const float ly = c_world.y() - p_world.y();
  const float lz = c_world.z() - p_world.z();
  const float d2 = lx * lx + ly * ly + lz * lz;
  // n . l / |L| folded into the one division: kLampGain max(0, n . L) / (|L| (1 + |L|^2 / R^2)).
  const float n_dot_l = n_world.x() * lx + n_world.y() * ly + n_world.z() * lz;
  const float lamp = kLampGain * std::max(0.0f, n_dot_l) / (std::sqrt(d2) * (1.0f + d2 * (1.0f / (kLampRange * kLampRange))));
  const float overhead = kOverheadGain * std::max(0.0f, n_world.z());
  const float light = kAmbient + lamp + overhead;
  return albedo * light;
}

}  // namespace hallway::render_detail
