// What the sequence reader's checks cost per frame (issue 15): reading a
// truth file with and without them, and decoding a frame's PNG with
// OpenCV and with sim/png_reader. On HALLWAY_BENCH_SEQUENCES (folders
// separated by ':', e.g. the main job's out/demo/*/sequence), else on a
// 40-frame T sequence written at start-up with the fake renderer.
//   build/sim/hallway_sim_bench --benchmark_filter='Truth|Png'
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/json_reader.h"
#include "sim/png_reader.h"
#include "sim/sequence_format.h"
#include "sim/sequence_reader.h"
#include "sim/sequence_writer.h"
#include "sim/sim_testing.h"

namespace hallway {
namespace {

const std::vector<SequenceReader>& Sequences() {
  static const std::vector<SequenceReader> readers = [] {
    std::vector<SequenceReader> out;
    if (const char* dirs = std::getenv("HALLWAY_BENCH_SEQUENCES")) {
      std::string list = dirs;
      for (std::size_t b = 0; b <= list.size();) {
        std::size_t e = list.find(':', b);
        if (e == std::string::npos) e = list.size();
        if (e > b) out.push_back(SequenceReader::Open(list.substr(b, e - b)));
        b = e + 1;
      }
      return out;
    }
    const auto dir = std::filesystem::temp_directory_path() / ("hallway_truth_bench_" + std::to_string(::getpid()));
    const World world = simtest::TWorld();
    simtest::PsmRenderer renderer(world.truth, 2.5);
    SequenceRequest r;
    r.route = "1,0,3";
    r.rig.intrinsics = simtest::SmallCamera();
    r.trajectory.max_frames = 40;
    r.progress = false;
    std::filesystem::remove_all(dir);
    WriteSequence(world, r, renderer, dir);
    out.push_back(SequenceReader::Open(dir));
    return out;
  }();
  return readers;
}

// Runs read(reader, frame) over every frame of every sequence, one frame per iteration.
template <typename F>
void EveryFrame(benchmark::State& state, F&& read) {
  std::size_t s = 0;
  int i = 0;
  for (auto _ : state) {
    const SequenceReader& r = Sequences()[s];
    read(r, i);
    if (++i == r.size()) i = 0, s = (s + 1) % Sequences().size();
  }
}

// Before the checks: the file parsed and read (ReadFrameTruthFile).
void BM_TruthFileParsed(benchmark::State& state) {
  EveryFrame(state, [](const SequenceReader& r, int i) { benchmark::DoNotOptimize(ReadFrameTruthFile(r.TruthFile(i))); });
}
// With them: frame index, digest, the star recomputed from the PSM.
void BM_TruthChecked(benchmark::State& state) {
  EveryFrame(state, [](const SequenceReader& r, int i) { benchmark::DoNotOptimize(r.ReadTruth(i)); });
}
void BM_RgbPngOpenCv(benchmark::State& state) {
  EveryFrame(state, [](const SequenceReader& r, int i) {
    benchmark::DoNotOptimize(cv::imread((r.dir() / "rgb" / (FrameStem(i) + ".png")).string(), cv::IMREAD_COLOR));
  });
}
void BM_RgbPngOwn(benchmark::State& state) {
  EveryFrame(state, [](const SequenceReader& r, int i) { benchmark::DoNotOptimize(r.ReadRgb(i)); });
}
BENCHMARK(BM_TruthFileParsed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TruthChecked)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RgbPngOpenCv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RgbPngOwn)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hallway
