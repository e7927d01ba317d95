// `hallway bench sequence`: sequence generation (render with Embree, truth,
// PNG/TIFF/JSON writing) of the default T world at 965 x 400, first 100 and
// then 300 frames, with the time per stage and the process's peak resident
// memory (getrusage) after each run: flat memory means the two peaks agree.
// The target is at least 20 frames per second.
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/json_reader.h"
#include "sim/sequence_writer.h"
#include "tools/benches.h"
#include "worlds/generate.h"

namespace hallway::tools {
namespace {

double CpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kilobytes on Linux
}

}  // namespace

int BenchSequence(const BenchArgs& args) {
  WorldSpec spec;
  bool found = false;
  for (const WorldSpec& s : DefaultWorldSpecs())
    if (s.layout == "T" && !found) spec = s, found = true;
  if (!found) ThrowInputError("bench sequence", "no default T world");
  const World world = GenerateWorld(spec);
  const auto dir = std::filesystem::temp_directory_path() / ("hallway_bench_sequence_" + std::to_string(::getpid()));
  std::printf("bench sequence: default T world (seed %llu), 965 x 400, Embree, %s threads, route auto\n",
              static_cast<unsigned long long>(spec.seed), args.threads > 0 ? std::to_string(args.threads).c_str() : "all");
  std::printf("%7s %8s %8s %10s %9s %9s %9s %9s %11s\n", "frames", "seconds", "fps", "CPU/frame", "render", "truth", "encode*", "wait", "peak RSS");
  Json runs = Json::array();
  for (int frames : {100, 300}) {
    std::filesystem::remove_all(dir);
    SequenceRequest request;
    request.seed = spec.seed;
    request.render.threads = args.threads;
    request.trajectory.max_frames = frames;
    request.progress = false;
    const double cpu0 = CpuSeconds();
    const SequenceSummary s = WriteSequence(world, request, dir);
    const double cpu_ms = 1e3 * (CpuSeconds() - cpu0) / s.frames;
    const double rss = PeakRssMb();
    const double fps = s.frames / s.seconds_total;
    std::printf("%7d %8.2f %8.1f %8.1fms %7.1fms %7.1fms %7.1fms %7.1fms %8.1f MB\n", s.frames, s.seconds_total, fps, cpu_ms, 1e3 * s.seconds_render / s.frames,
                1e3 * s.seconds_truth / s.frames, 1e3 * s.seconds_encode / s.frames, 1e3 * s.seconds_wait / s.frames, rss);
    runs.push_back({{"frames", s.frames}, {"seconds", s.seconds_total}, {"fps", fps}, {"cpu_ms_per_frame", cpu_ms}, {"render_ms_per_frame", 1e3 * s.seconds_render / s.frames},
                    {"truth_ms_per_frame", 1e3 * s.seconds_truth / s.frames}, {"encode_ms_per_frame", 1e3 * s.seconds_encode / s.frames},
                    {"wait_ms_per_frame", 1e3 * s.seconds_wait / s.frames}, {"peak_rss_mb", rss}, {"summary", s.OneLine()}});
    if (s.frames < frames) std::printf("  (the route ends after %d frames)\n", s.frames);
  }
  std::filesystem::remove_all(dir);
  std::printf("Times are wall-clock per frame. render and truth run on the main thread; encode* (PNG, TIFF, JSON)\n"
              "runs on the writer thread beside them; wait is the main thread blocked on the writer's full queue.\n"
              "CPU/frame is the process's user+system time (all threads); with %ld cores free, CPU/frame / %ld bounds\n"
              "the achievable frame time. Target: >= 20 fps.\n", sysconf(_SC_NPROCESSORS_ONLN), sysconf(_SC_NPROCESSORS_ONLN));
  if (!args.json_out.empty()) WriteJsonFile(args.json_out, {{"benchmark", "sequence"}, {"runs", runs}});
  return 0;
}

}  // namespace hallway::tools
