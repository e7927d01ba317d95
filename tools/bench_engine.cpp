// `hallway bench engine`: the engine's accuracy and speed. Each default
// world's auto route is rendered at 965 x 400 (clean, textured, Embree) for
// at most `--repetitions` frames (default 300), the engine runs over it on
// one core (OpenCV held to one thread), and the run is scored against the
// truth: one line per world and one for all. Then, without a target, the T
// world with image noise, with motion blur and with the least textured
// materials. The time of each engine stage is the mean of Step()'s own
// clocks; image decoding is excluded. Peak memory is getrusage's.
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/core.hpp>

#include "engine/core/error.h"
#include "sim/sequence_writer.h"
#include "tools/benches.h"
#include "tools/run/engine_run.h"
#include "worlds/generate.h"

namespace hallway::tools {
namespace {

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

struct Variant {
  std::string name;
  WorldSpec spec;
  NoiseOptions noise;
};

EvalSummary RunVariant(const Variant& v, int frames, const std::filesystem::path& dir, Json* out) {
  const World world = GenerateWorld(v.spec);
  std::filesystem::remove_all(dir);
  SequenceRequest request;
  request.seed = v.spec.seed;
  request.trajectory.max_frames = frames;
  request.noise = v.noise;
  request.progress = false;
  WriteSequence(world, request, dir / "sequence");
  RunRequest run;
  run.progress = false;
  const RunSummary r = RunEngine(dir / "sequence", dir / "run", run);
  const EvalSummary e = EvaluateRun(dir / "sequence", dir / "run");
  std::printf("%-14s %s\n%-14s %s  peak RSS %.0f MB\n", v.name.c_str(), e.OneLine().c_str(), "", r.OneLine().c_str(), PeakRssMb());
  std::fflush(stdout);
  out->push_back({{"name", v.name}, {"frames", e.frames}, {"psm_correct", e.psm_correct}, {"aos_correct", e.aos_correct},
                  {"engine_ms_per_frame", r.engine_ms_per_frame}, {"tracking_ms", r.mean_times.tracking_ms}, {"lines_ms", r.mean_times.lines_ms},
                  {"boundaries_ms", r.mean_times.boundaries_ms}, {"filter_ms", r.mean_times.filter_ms}, {"aos_ms", r.mean_times.aos_ms}});
  return e;
}

}  // namespace

int BenchEngine(const BenchArgs& args) {
  const int frames = args.repetitions > 0 ? args.repetitions : 300;
  cv::setNumThreads(1);
  const auto dir = std::filesystem::temp_directory_path() / ("hallway_bench_engine_" + std::to_string(::getpid()));
  std::printf("bench engine: default worlds at 965 x 400, at most %d frames each, engine on one core (targets: PSM >= 95%%, AOS >= 97%%, >= 30 fps)\n",
              frames);
  Json results = Json::array();
  std::vector<EvalSummary> all;
  WorldSpec t_world;
  for (const WorldSpec& s : DefaultWorldSpecs()) {
    if (s.layout == "T") t_world = s;
    all.push_back(RunVariant({s.layout + "-" + std::to_string(s.seed), s, {}}, frames, dir, &results));
  }
  std::printf("%-14s %s\n", "all", Pool(all).OneLine().c_str());
  std::printf("without a target (T world):\n");
  Variant noisy{"T noise 8", t_world, {}};
  noisy.noise.image_sigma = 8.0;
  RunVariant(noisy, frames, dir, &results);
  Variant blurred{"T blur 4", t_world, {}};
  blurred.noise.blur_samples = 4;
  RunVariant(blurred, frames, dir, &results);
  Variant bare{"T bare walls", t_world, {}};
  bare.spec.materials.richness = 0.0;
  RunVariant(bare, frames, dir, &results);
  std::filesystem::remove_all(dir);
  if (!args.json_out.empty()) WriteJsonFile(args.json_out, Json{{"schema", "hallway.bench.engine/1"}, {"runs", results}});
  return 0;
}

}  // namespace hallway::tools
