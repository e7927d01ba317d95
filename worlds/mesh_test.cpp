#include "worlds/mesh_builder.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "worlds/mesh_test_worlds.h"
#include "worlds/triangulate.h"

namespace hallway {
namespace {

// Signed area of a ring (shoelace; positive when counter-clockwise).
double RingArea(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) twice += Cross(ring[k], ring[(k + 1) % ring.size()]);
  return 0.5 * twice;
}

using testing::CorridorPlan;
using testing::HandWorld;
using testing::LoopPlan;
using testing::LPlan;

Eigen::Vector3d P(const Mesh& m, std::uint32_t i) { return m.positions[i].cast<double>(); }

Eigen::Vector3d FaceNormal(const Mesh& m, std::size_t t) {
  const auto& tri = m.triangles[t];
  return (P(m, tri[1]) - P(m, tri[0])).cross(P(m, tri[2]) - P(m, tri[0]));
}

double FreeSpaceArea(const FloorPlan& plan) {
  double area = 0.0;
  for (const auto& r : plan.regions) {
    area += std::abs(RingArea(r.outer));
    for (const auto& h : r.holes) area -= std::abs(RingArea(h));
  }
  return area;
}

// The structural invariants every mesh must meet.
void ExpectMeshInvariants(const World& world) {
  const Mesh& m = world.mesh;
  ASSERT_EQ(m.positions.size(), m.normals.size());
  ASSERT_EQ(m.positions.size(), m.uvs.size());
  ASSERT_EQ(m.triangles.size(), m.labels.size());
  ASSERT_EQ(m.triangles.size(), m.materials.size());
  const double h = world.spec.ceiling_height;
  double floor_area = 0.0, ceiling_area = 0.0;
  std::map<int, double> wall_area;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (std::uint32_t i : m.triangles[t]) ASSERT_LT(i, m.positions.size());
    ASSERT_LT(m.materials[t], world.materials.size());
    const Eigen::Vector3d n = FaceNormal(m, t);
    const double area = 0.5 * n.norm();
    ASSERT_GT(area, 0.0) << "degenerate triangle " << t;
    // Counter-clockwise seen from free space: the winding normal agrees
    // with the vertex normals, which face free space.
    for (std::uint32_t i : m.triangles[t]) {
      EXPECT_NEAR(m.normals[i].norm(), 1.0f, 1e-6f);
      EXPECT_GT(n.normalized().dot(m.normals[i].cast<double>()), 0.999) << "triangle " << t;
    }
    const std::uint16_t label = m.labels[t];
    if (label == kLabelGround) {
      for (std::uint32_t i : m.triangles[t]) EXPECT_EQ(m.positions[i].z(), 0.0f);
      EXPECT_GT(n.z(), 0.0);
      floor_area += area;
    } else if (label == kLabelCeiling) {
      for (std::uint32_t i : m.triangles[t]) EXPECT_NEAR(m.positions[i].z(), h, 1e-6);
      EXPECT_LT(n.z(), 0.0);
      ceiling_area += area;
    } else {
      ASSERT_TRUE(IsWallLabel(label));
      const Wall* wall = world.truth.FindWall(WallIdOfLabel(label));
      ASSERT_NE(wall, nullptr) << "label " << label;
      for (std::uint32_t i : m.triangles[t]) {
        const Eigen::Vector3d p = P(m, i);
        EXPECT_NEAR(wall->line.SignedDistance(p.head<2>()), 0.0, 1e-5) << "wall " << wall->id;
        EXPECT_GE(p.z(), -1e-6);
        EXPECT_LE(p.z(), h + 1e-5);
      }
      wall_area[wall->id] += area;
    }
  }
  const double free_area = FreeSpaceArea(world.free_space);
  EXPECT_NEAR(floor_area, free_area, 1e-5 * free_area);
  EXPECT_NEAR(ceiling_area, free_area, 1e-5 * free_area);
  // Each wall is covered exactly: its segments' total length times height.
  for (const Wall& wall : world.truth.walls) {
    double length = 0.0;
    for (const auto& s : wall.segments) length += s.length();
    EXPECT_NEAR(wall_area[wall.id], length * h, 1e-5 * length * h) << "wall " << wall.id;
  }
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
