// `hallway bench render`: at 965 x 400 on the default T world
// (SampleSpec("T", 1)), in one run:
//  - Embree rgb + depth + labels frames per second, and the fps of the bare
//    Embree primary-ray loop over the same scene with no shading (the
//    ceiling), and their ratio (target >= 0.6), for each query kind
//    (rtcIntersect1, packets of 4, 8, 16), on 1 and 2 threads;
//  - OSMesa fps on 1 and 2 llvmpipe threads (target: at least Embree's).
// llvmpipe fixes its thread count once per process, so each OSMesa figure
// comes from a child process forked before this process starts any thread.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_reader.h"
#include "renderer/box_world_testing.h"
#include "renderer/embree_renderer.h"
#include "renderer/osmesa_renderer.h"
#include "tools/benches.h"
#include "worlds/generate.h"

namespace hallway::tools {
namespace {

// Frames per second: the median of `blocks` timed blocks of `frames` frames
// each (after one warm-up frame), cycling through the poses.
template <typename F>
double Fps(int blocks, int frames, const std::vector<Isometry3>& poses, F&& render) {
  render(poses[0]);
  std::vector<double> fps;
  std::size_t k = 0;
  for (int b = 0; b < blocks; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) render(poses[k++ % poses.size()]);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fps.push_back(frames / s);
  }
  std::sort(fps.begin(), fps.end());
  return fps[fps.size() / 2];
}

// OSMesa fps with `threads` llvmpipe threads, measured in a forked child
// (returns -1 on failure).
double OsmesaFpsInChild(const World& world, const PinholeIntrinsics& K, const std::vector<Isometry3>& poses, int threads, int blocks, int frames,
                        std::string* gl_version) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    close(fd[0]);
    double fps = -1;
    std::string version;
    try {
      OsmesaRenderer r(world, {.threads = threads});
      version = r.GlVersion();
      fps = Fps(blocks, frames, poses, [&](const Isometry3& T) { r.Render(K, T); });
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench render: osmesa child: %s\n", e.what());
    }
    const std::string msg = std::to_string(fps) + "\n" + version;
    const ssize_t written = write(fd[1], msg.data(), msg.size());
    (void)written;
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::string msg;
  char buf[512];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) msg.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  const auto nl = msg.find('\n');
  if (nl == std::string::npos) return -1;
  if (gl_version) *gl_version = msg.substr(nl + 1);
  return std::stod(msg.substr(0, nl));
}

}  // namespace

int BenchRender(const BenchArgs& args) {
  const int frames = args.repetitions > 0 ? args.repetitions : 20;
  const int blocks = 3;
  const WorldSpec spec = SampleSpec("T", 1);
  const World world = GenerateWorld(spec);
  const PinholeIntrinsics K = PinholeIntrinsics::Default();
  const std::vector<Isometry3> poses = render_testing::SampleCameraPoses(world, 16, 2026);
  std::vector<int> thread_counts = {1, 2};
  if (args.threads > 2) thread_counts.push_back(args.threads);

  std::printf("bench render: %d x %d, world T seed 1 (%zu triangles, %zu materials), %zu poses, fps = median of %d blocks of %d frames\n", K.width,
              K.height, world.mesh.triangles.size(), world.materials.size(), poses.size(), blocks, frames);
  // OSMesa first: the children must be forked before this process has threads.
  std::vector<double> osmesa_fps;
  std::string gl_version;
  for (int t : thread_counts) osmesa_fps.push_back(OsmesaFpsInChild(world, K, poses, t, blocks, frames, &gl_version));
  std::printf("osmesa context: %s\n\n", gl_version.c_str());

  Json results = Json::array();
  const std::vector<std::pair<EmbreeQuery, const char*>> queries = {
      {EmbreeQuery::kSingle, "rtcIntersect1"}, {EmbreeQuery::kPacket4, "rtcIntersect4"}, {EmbreeQuery::kPacket8, "rtcIntersect8"},
      {EmbreeQuery::kPacket16, "rtcIntersect16"}};
  std::printf("%-8s %-15s %12s %12s %8s\n", "threads", "embree query", "render fps", "ceiling fps", "ratio");
  std::vector<double> embree_default_fps, ceiling_default_fps;
  for (int t : thread_counts) {
    for (const auto& [query, name] : queries) {
      EmbreeRenderer r(world, {.threads = t}, query);
      const double render = Fps(blocks, frames, poses, [&](const Isometry3& T) { r.Render(K, T); });
      const double ceiling = Fps(blocks, frames, poses, [&](const Isometry3& T) { r.CastPrimaryRays(K, T); });
      std::printf("%-8d %-15s %12.1f %12.1f %8.3f%s\n", t, name, render, ceiling, render / ceiling,
                  query == EmbreeQuery::kPacket16 ? "   (the default)" : "");
      if (query == EmbreeQuery::kPacket16) {
        embree_default_fps.push_back(render);
        ceiling_default_fps.push_back(ceiling);
      }
      results.push_back({{"backend", "embree"}, {"threads", t}, {"query", name}, {"render_fps", render}, {"ceiling_fps", ceiling},
                         {"ratio", render / ceiling}});
    }
  }
  std::printf("\n%-8s %12s %12s %12s\n", "threads", "osmesa fps", "embree fps", "osmesa/embree");
  for (std::size_t i = 0; i < thread_counts.size(); ++i) {
    std::printf("%-8d %12.1f %12.1f %12.3f\n", thread_counts[i], osmesa_fps[i], embree_default_fps[i], osmesa_fps[i] / embree_default_fps[i]);
    results.push_back({{"backend", "osmesa"}, {"threads", thread_counts[i]}, {"render_fps", osmesa_fps[i]}});
  }
  // The summary: the default query (rtcIntersect16) against its ceiling,
  // OSMesa against Embree, and each one's scaling over thread counts.
  std::printf("\nsummary (embree = rtcIntersect16, the default; same world, poses, frames and thread counts for both backends)\n");
  std::printf("%-26s", "");
  for (int t : thread_counts) std::printf(" %9d thr", t);
  std::printf("   scaling 1 -> %d threads\n", thread_counts.back());
  const auto row = [&](const char* what, const std::vector<double>& v, bool scaling) {
    std::printf("%-26s", what);
    for (double x : v) std::printf(" %13.3f", x);
    if (scaling) std::printf("   %.2fx", v.back() / v.front());
    std::printf("\n");
  };
  std::vector<double> ratio, osmesa_vs_embree;
  for (std::size_t i = 0; i < thread_counts.size(); ++i) {
    ratio.push_back(embree_default_fps[i] / ceiling_default_fps[i]);
    osmesa_vs_embree.push_back(osmesa_fps[i] / embree_default_fps[i]);
  }
  row("embree render fps", embree_default_fps, true);
  row("embree ceiling fps", ceiling_default_fps, true);
  row("render / ceiling (>= 0.6)", ratio, false);
  row("osmesa fps", osmesa_fps, true);
  row("osmesa / embree (>= 1)", osmesa_vs_embree, false);
  if (!args.json_out.empty())
    WriteJsonFile(args.json_out, {{"benchmark", "render"}, {"width", K.width}, {"height", K.height}, {"gl", gl_version}, {"results", results}});
  return 0;
}

}  // namespace hallway::tools
