// Google Benchmark cases of the renderer at 965 x 400 on SampleSpec("T", 1):
// the full Embree render and its bare primary-ray loop per query kind, and
// the OSMesa render (`hallway bench render` gives the ratios).
#include <benchmark/benchmark.h>

#include "renderer/box_world_testing.h"
#include "renderer/embree_renderer.h"
#include "renderer/osmesa_renderer.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

const World& BenchWorld() {
  static const World world = GenerateWorld(SampleSpec("T", 1));  // built once per process for the benchmarks
  return world;
}

void Run(benchmark::State& state, bool bare) {
  const World& world = BenchWorld();
  EmbreeRenderer r(world, {.threads = 1}, static_cast<EmbreeQuery>(state.range(0)));
  const PinholeIntrinsics K = PinholeIntrinsics::Default();
  const auto poses = SampleCameraPoses(world, 16, 2026);
  std::size_t k = 0;
  for (auto _ : state) {
    const Isometry3& T = poses[k++ % poses.size()];
    if (bare) {
      benchmark::DoNotOptimize(r.CastPrimaryRays(K, T));
    } else {
      benchmark::DoNotOptimize(r.Render(K, T));
    }
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_EmbreeRender(benchmark::State& state) { Run(state, false); }
void BM_EmbreeCeiling(benchmark::State& state) { Run(state, true); }
// OSMesa with state.range(0) llvmpipe threads (1: rasterizing on the GL
// thread). llvmpipe fixes its thread count once per process: run one
// thread count per process (--benchmark_filter=BM_OsmesaRender/1).
void BM_OsmesaRender(benchmark::State& state) {
  const World& world = BenchWorld();
  OsmesaRenderer r(world, {.threads = static_cast<int>(state.range(0))});
  const PinholeIntrinsics K = PinholeIntrinsics::Default();
  const auto poses = SampleCameraPoses(world, 16, 2026);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(r.Render(K, poses[k++ % poses.size()]));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_EmbreeRender)->Arg(1)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EmbreeCeiling)->Arg(1)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OsmesaRender)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hallway
