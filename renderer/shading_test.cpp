// The shared shading model: sRGB tables, exact encoding, texture sampling.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(RendererShading, FloorExactIsFloor) {
  Rng rng(4, Stream::kTest);
  for (int i = 0; i < 100000; ++i) {
    const float x = static_cast<float>(rng.Uniform(-3e7, 3e7) * (i % 3 == 0 ? 1e-6 : 1.0));
    ASSERT_EQ(FloorExact(x), std::floor(x)) << x;
  }
  for (float x : {0.0f, -0.0f, -1.0f, 1.0f, -0.5f, 0.5f, 8388607.5f, -8388607.5f, 1e30f, -1e30f}) EXPECT_EQ(FloorExact(x), std::floor(x)) << x;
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
  const auto sample = [&](float u, float v) {
    const Eigen::Vector2f st = TexelCoords(atlas.entries[0], u, v);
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
