// Google Benchmarks of the mesh and materials on one thread, for the default
// 5-junction network: the mesh alone (triangulation, wall grids,
// decorations), material planning, texture baking (the costly part, per
// material kind and for the whole set), BuildMeshAndMaterials with and
// without baked textures already in the World, and the exports.
#include <filesystem>

#include <benchmark/benchmark.h>

#include "worlds/assimp_io.h"
#include "worlds/generate.h"
#include "worlds/materials.h"
#include "worlds/mesh_builder.h"
#include "worlds/triangulate.h"

namespace hallway {
namespace {

// The default world with the most junctions (the 5-junction network).
World NetworkLayout(double richness) {
  std::size_t best = 0;
  int most = -1;
  const std::vector<WorldSpec> specs = DefaultWorldSpecs();
  for (std::size_t k = 0; k < specs.size(); ++k) {
    int junctions = 0;
    for (const GraphNode& n : specs[k].graph.nodes) junctions += n.kind != NodeKind::kDeadEnd ? 1 : 0;
    if (junctions > most) {
      most = junctions;
      best = k;
    }
  }
  WorldSpec spec = specs[best];
  spec.materials.richness = richness;
  return GenerateLayout(spec);
}

double Richness(const benchmark::State& state) { return static_cast<double>(state.range(0)) / 100.0; }

void BM_MeshOnly(benchmark::State& state) {
  const World w = NetworkLayout(Richness(state));
  const MaterialPlan plan = PlanMaterials(w.spec.seed, w.spec.materials);
  std::size_t triangles = 0;
  for (auto _ : state) {
    const Mesh mesh = BuildMesh(w.spec, w.free_space, w.truth, plan);
    triangles = mesh.triangles.size();
    benchmark::DoNotOptimize(mesh.positions.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_MeshOnly)->Arg(0)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_TriangulateFloor(benchmark::State& state) {
  const World w = NetworkLayout(1.0);
  for (auto _ : state) {
    for (const Polygon2& region : w.free_space.regions) benchmark::DoNotOptimize(TriangulatePolygon(region));
  }
}
BENCHMARK(BM_TriangulateFloor)->Unit(benchmark::kMicrosecond);

void BM_PlanMaterials(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(PlanMaterials(7, MaterialSpec{1.0}));
}
BENCHMARK(BM_PlanMaterials)->Unit(benchmark::kMicrosecond);

void BM_BakeAllMaterials(benchmark::State& state) {
  const MaterialPlan plan = PlanMaterials(7, MaterialSpec{Richness(state)});
  for (auto _ : state) benchmark::DoNotOptimize(BakeMaterials(plan));
  state.counters["materials"] = static_cast<double>(plan.recipes.size());
}
BENCHMARK(BM_BakeAllMaterials)->Arg(0)->Arg(100)->Unit(benchmark::kMillisecond);

// One material of each kind: 0 floor, 1 ceiling, 2 paint, 5 baseboard,
// 6 door, 9 poster (indices in the rich plan).
void BM_BakeOneMaterial(benchmark::State& state) {
  const MaterialPlan plan = PlanMaterials(7, MaterialSpec{1.0});
  const MaterialRecipe& recipe = plan.recipes.at(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(BakeMaterial(recipe));
  state.SetLabel(recipe.name);
}
BENCHMARK(BM_BakeOneMaterial)->Arg(0)->Arg(1)->Arg(2)->Arg(5)->Arg(6)->Arg(9)->Unit(benchmark::kMicrosecond);

// The full mesh + materials step from scratch (bakes every texture).
void BM_BuildMeshAndMaterials(benchmark::State& state) {
  const World layout = NetworkLayout(1.0);
  for (auto _ : state) {
    World w = layout;
    BuildMeshAndMaterials(w);
    benchmark::DoNotOptimize(w.mesh.triangles.data());
  }
}
BENCHMARK(BM_BuildMeshAndMaterials)->Unit(benchmark::kMillisecond);

// Rebuilding a World that already holds its baked textures: mesh only.
void BM_RebuildMeshWithBakedMaterials(benchmark::State& state) {
  World w = NetworkLayout(1.0);
  BuildMeshAndMaterials(w);
  for (auto _ : state) {
    BuildMeshAndMaterials(w);
    benchmark::DoNotOptimize(w.mesh.triangles.data());
  }
}
BENCHMARK(BM_RebuildMeshWithBakedMaterials)->Unit(benchmark::kMicrosecond);

void BM_Export(benchmark::State& state) {
  World w = NetworkLayout(1.0);
  BuildMeshAndMaterials(w);
  const auto format = static_cast<MeshFormat>(state.range(0));
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hallway_mesh_bench";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (std::string("world.") + FileExtension(format));
  for (auto _ : state) ExportWorldMesh(w, file, format);
  state.SetLabel(FileExtension(format));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_Export)
    ->Arg(static_cast<int>(MeshFormat::kGlb))
    ->Arg(static_cast<int>(MeshFormat::kObj))
    ->Arg(static_cast<int>(MeshFormat::kPly))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hallway
