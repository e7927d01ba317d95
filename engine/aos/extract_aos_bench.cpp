// Google Benchmark of ExtractAos on hand-built models (the engine links no
// world generator): a plus junction, and a comb network (a 40 m corridor
// crossed by three corridors: 12 walls), at a junction and mid-corridor.
// `hallway bench aos` times generated worlds (a 20-wall network).
#include <benchmark/benchmark.h>

#include "engine/aos/extract_aos.h"
#include "tests/testing/aos_checks.h"

namespace hallway {
namespace {

Psm Plus() {
  const double h = 1.0, L = 12.0;
  return testing::PsmFromPolygon({{h, -h}, {L, -h}, {L, h}, {h, h}, {h, L}, {-h, L}, {-h, h}, {-L, h}, {-L, -h}, {-h, -h}, {-h, -L}, {h, -L}});
}

// A corridor y in [-1, 1], x in [0, 40], crossed at x = 8, 20, 32 by
// corridors reaching 10 m up and down.
Psm Comb() {
  const double h = 1.0;
  std::vector<Vec2> bottom, top;
  for (double c : {8.0, 20.0, 32.0}) {
    bottom.insert(bottom.end(), {{c - h, -h}, {c - h, -10}, {c + h, -10}, {c + h, -h}});
  }
  std::vector<Vec2> poly = {{0, -h}};
  poly.insert(poly.end(), bottom.begin(), bottom.end());
  poly.push_back({40, -h});
  poly.push_back({40, h});
  for (double c : {32.0, 20.0, 8.0}) poly.insert(poly.end(), {{c + h, h}, {c + h, 10}, {c - h, 10}, {c - h, h}});
  poly.push_back({0, h});
  return testing::PsmFromPolygon(poly);
}

void BM_ExtractAosPlus(benchmark::State& state) {
  const Psm psm = Plus();
  for (auto _ : state) benchmark::DoNotOptimize(ExtractAos(psm, {0.1, 0.2, 0.0}));
}
BENCHMARK(BM_ExtractAosPlus);

void BM_ExtractAosCombJunction(benchmark::State& state) {
  const Psm psm = Comb();
  state.counters["walls"] = static_cast<double>(psm.walls.size());
  for (auto _ : state) benchmark::DoNotOptimize(ExtractAos(psm, {20.1, 0.2, 0.0}));
}
BENCHMARK(BM_ExtractAosCombJunction);

void BM_ExtractAosCombCorridor(benchmark::State& state) {
  const Psm psm = Comb();
  for (auto _ : state) benchmark::DoNotOptimize(ExtractAos(psm, {14.0, 0.2, 0.0}));
}
BENCHMARK(BM_ExtractAosCombCorridor);

}  // namespace
}  // namespace hallway
