#include "worlds/materials.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace hallway {
namespace {

bool IsPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

bool Uniform(const Texture& t) {
  for (std::size_t k = 3; k < t.rgb.size(); k += 3) {
    if (!std::equal(t.rgb.begin() + k, t.rgb.begin() + k + 3, t.rgb.begin())) return false;
  }
  return true;
}

// Standard deviation of the luminance-ish channel sum over a texture.
double Spread(const Texture& t) {
  double sum = 0.0, sum2 = 0.0;
  const std::size_t n = t.rgb.size() / 3;
  for (std::size_t k = 0; k < n; ++k) {
    const double v = t.rgb[3 * k] + t.rgb[3 * k + 1] + t.rgb[3 * k + 2];
    sum += v;
    sum2 += v * v;
  }
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

std::vector<Material> Bake(std::uint64_t seed, double richness) {
  return BakeMaterials(PlanMaterials(seed, MaterialSpec{richness}));
}

TEST(WorldsMaterials, TexturesArePowersOfTwoAndComplete) {
  for (const Material& m : Bake(1, 1.0)) {
    EXPECT_TRUE(IsPowerOfTwo(m.albedo.width) && IsPowerOfTwo(m.albedo.height)) << m.name;
    EXPECT_EQ(m.albedo.rgb.size(), static_cast<std::size_t>(m.albedo.width) * m.albedo.height * 3) << m.name;
    EXPECT_GT(m.tile_size_m[0], 0.0f);
    EXPECT_GT(m.tile_size_m[1], 0.0f);
    EXPECT_NE(m.bake_key, 0u);
  }
}

TEST(WorldsMaterials, RichPlanHasEveryKind) {
  const MaterialPlan plan = PlanMaterials(1, {1.0});
  EXPECT_EQ(plan.paints.size(), 3u);
  EXPECT_GE(plan.baseboard, 0);
  EXPECT_FALSE(plan.doors.empty());
  EXPECT_FALSE(plan.posters.empty());
  std::set<std::string> names;
  for (const auto& r : plan.recipes) names.insert(r.name);
  EXPECT_EQ(names.size(), plan.recipes.size());  // unique names (file names on export)
}

TEST(WorldsMaterials, BareWallsAreExactlyUniform) {
  const MaterialPlan plan = PlanMaterials(9, {0.0});
  EXPECT_EQ(plan.baseboard, -1);
  EXPECT_TRUE(plan.doors.empty());
  EXPECT_TRUE(plan.posters.empty());
  const std::vector<Material> materials = BakeMaterials(plan);
  for (int paint : plan.paints) EXPECT_TRUE(Uniform(materials[paint].albedo)) << materials[paint].name;
  // The floor keeps its tiles.
  EXPECT_FALSE(Uniform(materials[plan.floor].albedo));
  for (int wall = 0; wall < 20; ++wall) {
    EXPECT_TRUE(PlaceDecorations(plan, 9, wall, 0, 30.0, 2.5).empty());
  }
}

TEST(WorldsMaterials, RichnessScalesPaintNoise) {
  const MaterialPlan low = PlanMaterials(4, {0.2});
  const MaterialPlan high = PlanMaterials(4, {1.0});
  const Texture a = BakeMaterial(low.recipes[low.paints[0]]).albedo;
  const Texture b = BakeMaterial(high.recipes[high.paints[0]]).albedo;
  EXPECT_FALSE(Uniform(a));
  EXPECT_GT(Spread(b), 2.0 * Spread(a));
}

TEST(WorldsMaterials, SameSeedSameTexelsOtherSeedOtherTexels) {
  const auto a = Bake(3, 0.7), b = Bake(3, 0.7), c = Bake(4, 0.7);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].albedo.rgb, b[k].albedo.rgb) << a[k].name;
    EXPECT_EQ(a[k].bake_key, b[k].bake_key);
  }
  EXPECT_NE(a[0].albedo.rgb, c[0].albedo.rgb);
  EXPECT_NE(a[0].bake_key, c[0].bake_key);
}

TEST(WorldsMaterials, PaintTexturesTileSeamlessly) {
  // Opposite edges of a tiling texture differ no more than neighbouring
  // interior columns do.
  const MaterialPlan plan = PlanMaterials(2, {1.0});
  const Texture t = BakeMaterial(plan.recipes[plan.paints[0]]).albedo;
  auto column_diff = [&](int c0, int c1) {
    double d = 0.0;
    for (int r = 0; r < t.height; ++r) {
      for (int ch = 0; ch < 3; ++ch) {
        d += std::abs(int(t.rgb[(r * t.width + c0) * 3 + ch]) - int(t.rgb[(r * t.width + c1) * 3 + ch]));
      }
    }
    return d;
  };
  EXPECT_LT(column_diff(t.width - 1, 0), 1.5 * column_diff(t.width / 2, t.width / 2 + 1) + 1.0);
}

TEST(WorldsMaterials, DecorationsAreDisjointSortedAndClearOfTheEnds) {
  const MaterialPlan plan = PlanMaterials(12, {1.0});
  int placed = 0;
  for (int wall = 0; wall < 40; ++wall) {
    const double length = 2.0 + wall * 0.7, height = 2.4 + 0.02 * wall;
    const auto decorations = PlaceDecorations(plan, 12, wall, wall % 3, length, height);
    double last = 0.0;
    for (const WallDecoration& d : decorations) {
      EXPECT_GE(d.u0, std::max(0.2, last) - 1e-12);
      EXPECT_LE(d.u1, length - 0.2 + 1e-12);
      EXPECT_LT(d.u0, d.u1);
      EXPECT_GE(d.v0, 0.0);
      EXPECT_LT(d.v0, d.v1);
      EXPECT_LE(d.v1, height);
      EXPECT_GE(d.material, 0);
      EXPECT_LT(d.material, static_cast<int>(plan.recipes.size()));
      last = d.u1;
      ++placed;
    }
    EXPECT_EQ(decorations.size(), PlaceDecorations(plan, 12, wall, wall % 3, length, height).size());
  }
  EXPECT_GT(placed, 20);
}

TEST(WorldsMaterials, MeanColourOfAUniformTexture) {
  Texture t;
  t.width = 2;
  t.height = 1;
  t.rgb = {10, 20, 30, 30, 40, 50};
  const auto mean = MeanColour(t);
  EXPECT_FLOAT_EQ(mean[0], 20.0f);
  EXPECT_FLOAT_EQ(mean[1], 30.0f);
  EXPECT_FLOAT_EQ(mean[2], 40.0f);
}

}  // namespace
}  // namespace hallway
