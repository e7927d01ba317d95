// The shared shading model: sRGB tables, exact encoding, texture sampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/random.h"
#include "renderer/box_world_testing.h"
#include "renderer/shading.h"

namespace hallway::render_detail {
namespace {

TEST(RendererShading, EncodeEqualsSearchAtEveryThresholdAndRandomly) {
  const SrgbTables t;
  for (float x : t.thresholds) {
    float lo = x, hi = x;
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(t.Encode(lo), t.EncodeBySearch(lo)) << lo;
      EXPECT_EQ(t.Encode(hi), t.EncodeBySearch(hi)) << hi;
      lo = std::nextafter(lo, 0.0f);
      hi = std::nextafter(hi, 2.0f);
    }
  }
  Rng rng(3, Stream::kTest);
  for (int i = 0; i < 200000; ++i) {
    const float x = static_cast<float>(rng.Uniform(-0.1, 1.1));
    ASSERT_EQ(t.Encode(x), t.EncodeBySearch(x)) << x;
  }
  EXPECT_EQ(t.Encode(0.0f), 0);
  EXPECT_EQ(t.Encode(1.0f), 255);
  EXPECT_EQ(t.Encode(std::nanf("")), 0);
}

TEST(RendererShading, EncodeInvertsDecode) {
  const SrgbTables t;
  for (int k = 0; k < 256; ++k) EXPECT_EQ(t.Encode(t.decode[k]), k);
}

TEST(RendererShading, SamplingHitsTexelCentresAndRepeats) {
  World w = render_testing::BoxCorridor();
  Material& m = w.materials[0];
  m.tile_size_m = {2.0f, 1.0f};  // 64 texels over 2 m in u, over 1 m in v
  const SrgbTables srgb;
  const TextureAtlas atlas = TextureAtlas::Build(w.materials, srgb);
  // The point as a corner of a small triangle: its texel coordinates are
  // shifted by whole textures, which must not change the sample.
  const auto sample = [&](float u, float v) {
    const Eigen::Vector2f st = TriangleTexelCoords(atlas.entries[0], {Eigen::Vector2f(u, v), Eigen::Vector2f(u + 0.1f, v), Eigen::Vector2f(u, v + 0.1f)})[0];
    return SampleAlbedo(atlas, 0, st.x(), st.y());
  };
  const auto texel = [&](int x, int y, int c) { return srgb.texel[m.albedo.rgb[(static_cast<std::size_t>(y) * 64 + x) * 3 + c]]; };
  // The centre of texel (5, 7) is at u = (5 + 0.5) / 32, v = (7 + 0.5) / 64.
  const Eigen::Vector3f a = sample(5.5f / 32.0f, 7.5f / 64.0f);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(a[c], texel(5, 7, c));
  // Halfway between texels 63 and 0 (the wrap) is the mean of the two.
  const Eigen::Vector3f b = sample(0.0f, 7.5f / 64.0f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], 0.5f * (texel(63, 7, c) + texel(0, 7, c)), 1e-6);
  // Whole tiles away, including negative coordinates, gives the same value.
  const Eigen::Vector3f d = sample(5.5f / 32.0f - 6.0f, 7.5f / 64.0f + 3.0f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(d[c], a[c], 1e-5);
}

TEST(RendererShading, TriangleTexelCoordsArePositiveAndShiftedByWholeTextures) {
  TextureAtlas::Entry e;
  e.width = 64;
  e.height = 32;
  e.texels_per_u = 32.0f;  // 64 texels over 2 m
  e.texels_per_v = 8.0f;   // 32 texels over 4 m
  Rng rng(5, Stream::kTest);
  for (int n = 0; n < 2000; ++n) {
    std::array<Eigen::Vector2f, 3> uv;
    for (auto& p : uv) p = {static_cast<float>(rng.Uniform(-300, 300)), static_cast<float>(rng.Uniform(-300, 300))};
    const std::array<Eigen::Vector2f, 3> st = TriangleTexelCoords(e, uv);
    const float size[2] = {64.0f, 32.0f}, scale[2] = {32.0f, 8.0f};
    for (int c = 0; c < 2; ++c) {
      // Every corner above one texture size, the lowest at most two above.
      EXPECT_GT(std::min({st[0][c], st[1][c], st[2][c]}), size[c]);
      EXPECT_LE(std::min({st[0][c], st[1][c], st[2][c]}), 2 * size[c]);
      for (int i = 0; i < 3; ++i) {
        // The shift is a whole number of textures (to float rounding).
        const double shift = st[i][c] - (uv[i][c] * static_cast<double>(scale[c]) - 0.5);
        EXPECT_NEAR(shift / size[c], std::round(shift / size[c]), 1e-4) << n;
        // So the truncation the SIMD code takes is the floor.
        EXPECT_EQ(std::trunc(st[i][c]), std::floor(st[i][c]));
      }
    }
  }
  // Too far from the origin for a float to resolve a texel: refused.
  EXPECT_THROW(TriangleTexelCoords(e, {Eigen::Vector2f(2e5f, 0), Eigen::Vector2f(2e5f, 1), Eigen::Vector2f(2e5f + 1, 0)}), InputError);
}

TEST(RendererShading, LightingMakesEdges) {
  // Same albedo, ground vs wall at the same distance: the overhead term
  // makes the ground brighter; a wall facing the lamp beats one at grazing.
  const Eigen::Vector3f albedo(0.5f, 0.5f, 0.5f), cam(0, 0, 1);
  const float ground = ShadeLinear(albedo, {2, 0, 0}, {0, 0, 1}, cam).x();
  const float wall_facing = ShadeLinear(albedo, {2, 0, 0}, {-1, 0, 0}, cam).x();
  const float wall_grazing = ShadeLinear(albedo, {2, 0, 1}, {0, 1, 0}, cam).x();
  EXPECT_GT(ground, ShadeLinear(albedo, {2, 0, 0}, {0, 1, 0}, cam).x());
  EXPECT_GT(wall_facing, wall_grazing);
  EXPECT_NEAR(wall_grazing, 0.5f * kAmbient, 1e-6);
}

}  // namespace
}  // namespace hallway::render_detail
