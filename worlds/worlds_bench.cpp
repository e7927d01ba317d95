// Google Benchmarks of world generation on one thread: the layout with its
// truth (GenerateLayout) and the full world with mesh and materials
// (GenerateWorld) for each default world, plus the stages of the layout.
#include <benchmark/benchmark.h>

#include "worlds/floorplan.h"
#include "worlds/generate.h"
#include "worlds/layout_geometry.h"
#include "worlds/truth.h"

namespace hallway {
namespace {

const WorldSpec& DefaultSpec(std::size_t index) {
  static const std::vector<WorldSpec> specs = DefaultWorldSpecs();
  return specs.at(index);
}

void SetLabel(benchmark::State& state, const WorldSpec& spec) {
  int junctions = 0;
  for (const GraphNode& n : spec.graph.nodes) junctions += n.kind != NodeKind::kDeadEnd;
  state.SetLabel(spec.layout + " (" + std::to_string(junctions) + " junctions)");
}

void BM_GenerateLayout(benchmark::State& state) {
  const WorldSpec& spec = DefaultSpec(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(GenerateLayout(spec));
  SetLabel(state, spec);
}
BENCHMARK(BM_GenerateLayout)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

void BM_GenerateWorld(benchmark::State& state) {
  const WorldSpec& spec = DefaultSpec(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(GenerateWorld(spec));
  SetLabel(state, spec);
}
BENCHMARK(BM_GenerateWorld)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

// The stages of GenerateLayout for the network.
void BM_NetworkGeometry(benchmark::State& state) {
  const WorldSpec& spec = DefaultSpec(6);
  for (auto _ : state) benchmark::DoNotOptimize(ComputeLayoutGeometry(spec));
}
BENCHMARK(BM_NetworkGeometry)->Unit(benchmark::kMicrosecond);

void BM_NetworkUnion(benchmark::State& state) {
  const WorldSpec& spec = DefaultSpec(6);
  const LayoutGeometry geometry = ComputeLayoutGeometry(spec);
  for (auto _ : state) benchmark::DoNotOptimize(BuildFloorPlan(spec, geometry));
}
BENCHMARK(BM_NetworkUnion)->Unit(benchmark::kMicrosecond);

void BM_NetworkDerivePsm(benchmark::State& state) {
  const WorldSpec& spec = DefaultSpec(6);
  const FloorPlan plan = BuildFloorPlan(spec, ComputeLayoutGeometry(spec));
  for (auto _ : state) benchmark::DoNotOptimize(DerivePsm(plan));
}
BENCHMARK(BM_NetworkDerivePsm)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hallway
