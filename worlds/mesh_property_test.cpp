// Properties of the meshes of generated worlds of every layout kind: the
// invariants of MeshViolation (every wall triangle on its wall's plane,
// labels matching wall ids, floor area equal to the free-space area,
// normals facing free space) and determinism.
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "worlds/generate.h"
#include "worlds/mesh_builder.h"
#include "worlds/mesh_test_worlds.h"

namespace hallway {
namespace {

// A layout kind and seed drawn by RapidCheck.
WorldSpec ArbitrarySpec() {
  const auto kind = *rc::gen::elementOf(std::vector<std::string>(std::begin(kLayoutKinds), std::end(kLayoutKinds)));
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1u << 30);
  WorldSpec spec = SampleSpec(kind, seed);
  spec.materials.richness = *rc::gen::elementOf(std::vector<double>{0.0, 0.3, 1.0});
  return spec;
}

// Generated worlds carry materials baked once per (seed, richness); the
// mesh alone is what these properties need, so bake only on demand.
World MeshOnlyWorld(const WorldSpec& spec) {
  World world = GenerateLayout(spec);
  world.mesh = BuildMesh(world.spec, world.free_space, world.truth, PlanMaterials(spec.seed, spec.materials));
  // MeshViolation checks material indices against World::materials: give it
  // the right count without baking texels.
  world.materials.resize(PlanMaterials(spec.seed, spec.materials).recipes.size());
  return world;
}

RC_GTEST_PROP(WorldsMeshProperty, GeneratedMeshesMeetTheInvariants, ()) {
  const WorldSpec spec = ArbitrarySpec();
  const World world = MeshOnlyWorld(spec);
  const auto violation = testing::MeshViolation(world);
  if (violation) RC_FAIL(spec.layout + " seed " + std::to_string(spec.seed) + ": " + *violation);
}

RC_GTEST_PROP(WorldsMeshProperty, EveryTruthWallGetsTrianglesWithItsLabel, ()) {
  const World world = MeshOnlyWorld(ArbitrarySpec());
  std::set<int> labelled;
  for (std::uint16_t label : world.mesh.labels) {
    if (IsWallLabel(label)) labelled.insert(WallIdOfLabel(label));
  }
  for (const Wall& wall : world.truth.walls) RC_ASSERT(labelled.count(wall.id) == 1u);
  RC_ASSERT(labelled.size() == world.truth.walls.size());
}

RC_GTEST_PROP(WorldsMeshProperty, MeshIsAPureFunctionOfTheSpec, ()) {
  const WorldSpec spec = ArbitrarySpec();
  const World a = MeshOnlyWorld(spec);
  const World b = MeshOnlyWorld(spec);
  RC_ASSERT(a.mesh.positions == b.mesh.positions);
  RC_ASSERT(a.mesh.uvs == b.mesh.uvs);
  RC_ASSERT(a.mesh.triangles == b.mesh.triangles);
  RC_ASSERT(a.mesh.labels == b.mesh.labels);
  RC_ASSERT(a.mesh.materials == b.mesh.materials);
}

// The full pipeline (layout, truth, mesh, baked textures) on each kind once.
TEST(WorldsMeshProperty, GenerateWorldBakesEveryMaterialOfEveryKind) {
  for (std::string_view kind : kLayoutKinds) {
    const World world = GenerateWorld(SampleSpec(kind, 5));
    const auto violation = testing::MeshViolation(world);
    EXPECT_FALSE(violation.has_value()) << kind << ": " << *violation;
    for (const Material& m : world.materials) {
      EXPECT_EQ(m.albedo.rgb.size(), static_cast<std::size_t>(m.albedo.width) * m.albedo.height * 3) << m.name;
    }
  }
}

}  // namespace
}  // namespace hallway
