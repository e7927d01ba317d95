#include "worlds/mesh_builder.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "worlds/mesh_test_worlds.h"

namespace hallway {
namespace {

using testing::CorridorPlan;
using testing::HandWorld;
using testing::LoopPlan;
using testing::LPlan;

// The structural invariants every mesh must meet.
void ExpectMeshInvariants(const World& world) {
  const std::optional<std::string> violation = testing::MeshViolation(world);
  EXPECT_FALSE(violation.has_value()) << *violation;
}

TEST(WorldsMesh, CorridorMeetsInvariants) {
  World w = HandWorld(CorridorPlan());
  BuildMeshAndMaterials(w);
  ExpectMeshInvariants(w);
}

TEST(WorldsMesh, LMeetsInvariants) {
  World w = HandWorld(LPlan());
  BuildMeshAndMaterials(w);
  ExpectMeshInvariants(w);
}

TEST(WorldsMesh, LoopWithHoleMeetsInvariants) {
  World w = HandWorld(LoopPlan(), 11);
  BuildMeshAndMaterials(w);
  ExpectMeshInvariants(w);
}

TEST(WorldsMesh, BareWorldMeetsInvariantsAndHasNoDecorations) {
  World w = HandWorld(LoopPlan(), 11, /*richness=*/0.0);
  BuildMeshAndMaterials(w);
  ExpectMeshInvariants(w);
  // Each wall segment is one plain quad: two triangles.
  std::size_t wall_triangles = 0;
  for (std::uint16_t label : w.mesh.labels) wall_triangles += IsWallLabel(label) ? 1 : 0;
  EXPECT_EQ(wall_triangles, 2 * w.truth.SegmentCount());
}

TEST(WorldsMesh, RichWorldHasDecorations) {
  World w = HandWorld(LoopPlan(), 11, /*richness=*/1.0);
  BuildMeshAndMaterials(w);
  std::map<std::string, int> used;
  for (std::size_t t = 0; t < w.mesh.triangles.size(); ++t) {
    if (IsWallLabel(w.mesh.labels[t])) used[w.materials[w.mesh.materials[t]].name.substr(0, 4)]++;
  }
  EXPECT_GT(used["pain"], 0);
  EXPECT_GT(used["base"], 0);
  EXPECT_GT(used["door"] + used["post"], 0);
}

TEST(WorldsMesh, SameSpecGivesSameMesh) {
  World a = HandWorld(LoopPlan(), 3);
  World b = HandWorld(LoopPlan(), 3);
  BuildMeshAndMaterials(a);
  BuildMeshAndMaterials(b);
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.normals, b.mesh.normals);
  EXPECT_EQ(a.mesh.uvs, b.mesh.uvs);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(a.mesh.labels, b.mesh.labels);
  EXPECT_EQ(a.mesh.materials, b.mesh.materials);
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t k = 0; k < a.materials.size(); ++k) EXPECT_EQ(a.materials[k].albedo.rgb, b.materials[k].albedo.rgb);
}

TEST(WorldsMesh, DifferentSeedsGiveDifferentDecorations) {
  World a = HandWorld(LoopPlan(), 3);
  World b = HandWorld(LoopPlan(), 4);
  BuildMeshAndMaterials(a);
  BuildMeshAndMaterials(b);
  EXPECT_NE(a.mesh.positions, b.mesh.positions);
}

TEST(WorldsMesh, RebuildKeepsBakedMaterials) {
  World w = HandWorld(CorridorPlan(), 5);
  BuildMeshAndMaterials(w);
  const std::uint8_t* texels = w.materials[0].albedo.rgb.data();
  BuildMeshAndMaterials(w);
  EXPECT_EQ(w.materials[0].albedo.rgb.data(), texels);  // not re-baked
  w.spec.materials.richness = 0.5;
  BuildMeshAndMaterials(w);
  ExpectMeshInvariants(w);
}

TEST(WorldsMesh, WallUvsAreMetresAlongTheWallAndUp) {
  World w = HandWorld(CorridorPlan(), 5, /*richness=*/0.0);
  BuildMeshAndMaterials(w);
  for (std::size_t t = 0; t < w.mesh.triangles.size(); ++t) {
    if (!IsWallLabel(w.mesh.labels[t])) continue;
    const auto& tri = w.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      for (int l = k + 1; l < 3; ++l) {
        const Eigen::Vector3f dp = w.mesh.positions[tri[k]] - w.mesh.positions[tri[l]];
        const Eigen::Vector2f duv = w.mesh.uvs[tri[k]] - w.mesh.uvs[tri[l]];
        EXPECT_NEAR(std::abs(duv.x()), dp.head<2>().norm(), 1e-5);
        EXPECT_NEAR(duv.y(), dp.z(), 1e-5);
      }
    }
  }
}

TEST(WorldsMesh, TexelAtWrapsAndPicksNearest) {
  Material m;
  m.tile_size_m = {2.0f, 1.0f};
  m.albedo.width = 2;
  m.albedo.height = 2;
  m.albedo.rgb = {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3};
  EXPECT_EQ(TexelAt(m, {0.5f, 0.25f})[0], 0);
  EXPECT_EQ(TexelAt(m, {1.5f, 0.25f})[0], 1);
  EXPECT_EQ(TexelAt(m, {0.5f, 0.75f})[0], 2);
  EXPECT_EQ(TexelAt(m, {-0.5f, 1.75f})[0], 3);  // wraps both ways
  EXPECT_EQ(TexelAt(m, {4.5f, -0.25f})[0], 2);
}

}  // namespace
}  // namespace hallway
