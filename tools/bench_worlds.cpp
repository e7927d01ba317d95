// `hallway bench worlds`: time to generate each default world on one thread,
// with its truth only (GenerateLayout: validation, Boost.Geometry union,
// DerivePsm), with its truth and mesh geometry (+ PlanMaterials, BuildMesh:
// the triangles, labels, uvs and material assignment), and with everything
// including the baked textures (GenerateWorld). Reports the median and the
// fastest of the repetitions; the target is a 5-junction network with
// its truth and mesh in under 1 ms.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_reader.h"
#include "tools/benches.h"
#include "worlds/generate.h"
#include "worlds/materials.h"
#include "worlds/mesh_builder.h"

namespace hallway::tools {
namespace {

template <typename F>
std::pair<double, double> TimeMs(int repetitions, F&& f) {
  std::vector<double> ms;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms.front()};
}

}  // namespace

int BenchWorlds(const BenchArgs& args) {
  const int reps = args.repetitions > 0 ? args.repetitions : 200;
  const int mesh_reps = std::max(3, reps / 20);
  Json results = Json::array();
  std::printf("bench worlds: one thread, %d repetitions (layout+truth, +mesh), %d (+textures); times in ms (median / min)\n",
              reps, mesh_reps);
  std::printf("%-9s %9s %6s %6s %18s %18s %18s\n", "layout", "junctions", "walls", "segs", "layout+truth", "+mesh geometry",
              "+baked textures");
  for (const WorldSpec& spec : DefaultWorldSpecs()) {
    int junctions = 0;
    for (const GraphNode& n : spec.graph.nodes) junctions += n.kind != NodeKind::kDeadEnd ? 1 : 0;
    std::size_t walls = 0, segments = 0;
    const auto layout = TimeMs(reps, [&] {
      const World w = GenerateLayout(spec);
      walls = w.truth.walls.size();
      segments = w.truth.SegmentCount();
    });
    std::size_t triangles = 0;
    const auto mesh = TimeMs(reps, [&] {
      const World w = GenerateLayout(spec);
      triangles = BuildMesh(w.spec, w.free_space, w.truth, PlanMaterials(spec.seed, spec.materials)).triangles.size();
    });
    const auto full = TimeMs(mesh_reps, [&] { triangles = GenerateWorld(spec).mesh.triangles.size(); });
    std::printf("%-9s %9d %6zu %6zu %8.3f / %7.3f %8.3f / %7.3f %8.3f / %7.3f\n", spec.layout.c_str(), junctions, walls, segments,
                layout.first, layout.second, mesh.first, mesh.second, full.first, full.second);
    results.push_back({{"layout", spec.layout}, {"seed", spec.seed}, {"junctions", junctions}, {"walls", walls},
                       {"segments", segments}, {"triangles", triangles}, {"layout_ms_median", layout.first},
                       {"layout_ms_min", layout.second}, {"mesh_ms_median", mesh.first}, {"mesh_ms_min", mesh.second},
                       {"world_ms_median", full.first}, {"world_ms_min", full.second}});
  }
  if (!args.json_out.empty()) WriteJsonFile(args.json_out, {{"benchmark", "worlds"}, {"results", results}});
  return 0;
}

}  // namespace hallway::tools
