#pragma once
// `hallway bench NAME`: whole-pipeline benchmarks that report ratios
// measured in one run (Google Benchmark binaries hallway_*_bench cover the
// micro level). Each returns an exit code.

#include <string>

namespace hallway::tools {

struct BenchArgs {
  int repetitions = 0;  // 0: the benchmark's own default
  int threads = 0;      // 0: every hardware thread
  std::string json_out; // optional: write the figures as JSON here
};

int BenchWorlds(const BenchArgs& args);    // bench_worlds.cpp
int BenchAos(const BenchArgs& args);       // bench_aos.cpp
int BenchRender(const BenchArgs& args);    // bench_render.cpp
int BenchSequence(const BenchArgs& args);  // bench_sequence.cpp
int BenchEngine(const BenchArgs& args);    // bench_engine.cpp

}  // namespace hallway::tools
