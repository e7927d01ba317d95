// `hallway bench render`: at 965 x 400 on the default T world
// (SampleSpec("T", 1)), in one run:
//  - Embree rgb + depth + labels frames per second, and the fps of the bare
//    Embree primary-ray loop over the same scene with no shading (the
//    ceiling), timed in alternating blocks, and their ratio (target >= 0.6),
//    for each query kind
//    (rtcIntersect1, packets of 4, 8, 16), on 1 and 2 threads;
//  - OSMesa fps on 1 and 2 llvmpipe threads (target: at least Embree's).
// llvmpipe fixes its thread count once per process, so each OSMesa figure
// comes from a child process forked before this process starts any thread;
// its blocks alternate with those of Embree's default query on as many
// threads, and the render's with the ceiling's; each ratio is the median
// over blocks of the ratio of two blocks timed one right after the other,
// so a change in the load of the shared machine hits both sides of it.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_reader.h"
#include "renderer/camera_poses.h"
#include "renderer/embree_renderer.h"
#include "renderer/osmesa_renderer.h"
#include "tools/benches.h"
#include "worlds/generate.h"

namespace hallway::tools {
namespace {

// The fps of block `b` of `frames` frames of render, cycling through the
// poses from pose b * frames (so every render sees the same poses in its
// block b).
template <typename F>
double TimeBlock(int b, int frames, const std::vector<Isometry3>& poses, F&& render) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) render(poses[static_cast<std::size_t>(b * frames + i) % poses.size()]);
  return frames / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Frames per second of each of `runners` (runner(b) times block b and
// returns its fps) in each of `blocks` blocks: [runner][block]. The
// runners' blocks alternate (block 0 of each, then block 1 of each, ...).
template <typename... F>
std::vector<std::vector<double>> BlockFps(int blocks, F&&... runners) {
  std::vector<std::vector<double>> fps(sizeof...(runners));
  for (int b = 0; b < blocks; ++b) {
    std::size_t which = 0;
    ((fps[which++].push_back(runners(b))), ...);
  }
  return fps;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The median over blocks of a[b] / c[b]: each ratio compares two blocks
// timed one right after the other, so a change in the load of the shared
// machine between blocks moves both of its sides (a ratio of medians would
// compare blocks taken at different times).
double MedianRatio(const std::vector<double>& a, const std::vector<double>& c) {
  std::vector<double> r;
  for (std::size_t b = 0; b < a.size(); ++b) r.push_back(a[b] / c[b]);
  return Median(r);
}

// An OSMesa renderer with `threads` llvmpipe threads in a forked child
// (llvmpipe fixes its thread count once per process), timing one block per
// request, so its blocks can alternate with the Embree blocks of this
// process. Fork it before this process starts any thread.
class OsmesaChild {
 public:
  OsmesaChild(const World& world, const PinholeIntrinsics& K, const std::vector<Isometry3>& poses, int threads, int frames) {
    int to_child[2], from_child[2];
    if (pipe(to_child) != 0 || pipe(from_child) != 0) return;
    pid_ = fork();
    if (pid_ < 0) return;
    if (pid_ == 0) {
      close(to_child[1]);
      close(from_child[0]);
      Serve(world, K, poses, threads, frames, to_child[0], from_child[1]);
      _exit(0);
    }
    close(to_child[0]);
    close(from_child[1]);
    to_ = to_child[1];
    from_ = fdopen(from_child[0], "r");
    gl_version_ = ReadLine();
  }
  ~OsmesaChild() {
    // Block -1: the child exits (an end of input alone would not do: later
    // children hold copies of this pipe).
    if (to_ >= 0 && write(to_, "-1\n", 3) == 3) close(to_);
    if (from_) fclose(from_);
    if (pid_ > 0) waitpid(pid_, nullptr, 0);
  }
  OsmesaChild(const OsmesaChild&) = delete;
  OsmesaChild& operator=(const OsmesaChild&) = delete;

  const std::string& GlVersion() const { return gl_version_; }
  // The fps of block b (-1 on failure).
  double Block(int b) {
    const std::string request = std::to_string(b) + "\n";
    if (to_ < 0 || write(to_, request.data(), request.size()) != static_cast<ssize_t>(request.size())) return -1;
    const std::string reply = ReadLine();
    return reply.empty() ? -1 : std::stod(reply);
  }

 private:
  static void Serve(const World& world, const PinholeIntrinsics& K, const std::vector<Isometry3>& poses, int threads, int frames, int in, int out) {
    FILE* requests = fdopen(in, "r");
    const auto reply = [&](const std::string& line) {
      const std::string msg = line + "\n";
      const ssize_t written = write(out, msg.data(), msg.size());
      (void)written;
    };
    try {
      OsmesaRenderer r(world, {.threads = threads});
      reply(r.GlVersion());
      r.Render(K, poses[0]);  // warm-up
      for (int b; std::fscanf(requests, "%d", &b) == 1 && b >= 0;) reply(std::to_string(TimeBlock(b, frames, poses, [&](const Isometry3& T) { r.Render(K, T); })));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench render: osmesa child: %s\n", e.what());
      reply("");
    }
  }
  std::string ReadLine() {
    char buf[512];
    if (!from_ || !std::fgets(buf, sizeof buf, from_)) return "";
    std::string line = buf;
    if (!line.empty() && line.back() == '\n') line.pop_back();
    return line;
  }

  pid_t pid_ = -1;
  int to_ = -1;
  FILE* from_ = nullptr;
  std::string gl_version_;
};

}  // namespace

int BenchRender(const BenchArgs& args) {
  const int frames = args.repetitions > 0 ? args.repetitions : 10;
  const int blocks = 9;
  const WorldSpec spec = SampleSpec("T", 1);
  const World world = GenerateWorld(spec);
  const PinholeIntrinsics K = PinholeIntrinsics::Default();
  const std::vector<Isometry3> poses = SampleCameraPoses(world, 16, 2026);
  std::vector<int> thread_counts = {1, 2};
  if (args.threads > 2) thread_counts.push_back(args.threads);

  std::printf("bench render: %d x %d, world T seed 1 (%zu triangles, %zu materials), %zu poses, fps = median of %d blocks of %d frames, ratios = median of the blocks' ratios\n", K.width,
              K.height, world.mesh.triangles.size(), world.materials.size(), poses.size(), blocks, frames);
  // The OSMesa children first: they must be forked before this process has threads.
  std::vector<std::unique_ptr<OsmesaChild>> osmesa;
  for (int t : thread_counts) osmesa.push_back(std::make_unique<OsmesaChild>(world, K, poses, t, frames));
  std::printf("osmesa context: %s\n\n", osmesa.front()->GlVersion().c_str());

  Json results = Json::array();
  const std::vector<std::pair<EmbreeQuery, const char*>> queries = {
      {EmbreeQuery::kSingle, "rtcIntersect1"}, {EmbreeQuery::kPacket4, "rtcIntersect4"}, {EmbreeQuery::kPacket8, "rtcIntersect8"},
      {EmbreeQuery::kPacket16, "rtcIntersect16"}};
  std::printf("%-8s %-15s %12s %12s %8s\n", "threads", "embree query", "render fps", "ceiling fps", "ratio");
  std::vector<double> embree_default_fps, ceiling_default_fps, osmesa_fps, ratio, osmesa_vs_embree;
  for (std::size_t ti = 0; ti < thread_counts.size(); ++ti) {
    const int t = thread_counts[ti];
    for (const auto& [query, name] : queries) {
      EmbreeRenderer r(world, {.threads = t}, query);
      const auto render = [&](const Isometry3& T) { r.Render(K, T); };
      const auto ceiling = [&](const Isometry3& T) { r.CastPrimaryRays(K, T); };
      render(poses[0]);  // warm-up
      ceiling(poses[0]);
      const auto render_block = [&](int b) { return TimeBlock(b, frames, poses, render); };
      const auto ceiling_block = [&](int b) { return TimeBlock(b, frames, poses, ceiling); };
      // The default query's blocks alternate with OSMesa's on as many threads.
      const std::vector<std::vector<double>> fps = query == EmbreeQuery::kPacket16
                                                       ? BlockFps(blocks, render_block, ceiling_block, [&](int b) { return osmesa[ti]->Block(b); })
                                                       : BlockFps(blocks, render_block, ceiling_block);
      const double render_fps = Median(fps[0]), ceiling_fps = Median(fps[1]), render_ratio = MedianRatio(fps[0], fps[1]);
      std::printf("%-8d %-15s %12.1f %12.1f %8.3f%s\n", t, name, render_fps, ceiling_fps, render_ratio, query == EmbreeQuery::kPacket16 ? "   (the default)" : "");
      if (query == EmbreeQuery::kPacket16) {
        embree_default_fps.push_back(render_fps);
        ceiling_default_fps.push_back(ceiling_fps);
        ratio.push_back(render_ratio);
        osmesa_fps.push_back(Median(fps[2]));
        osmesa_vs_embree.push_back(MedianRatio(fps[2], fps[0]));
      }
      results.push_back({{"backend", "embree"}, {"threads", t}, {"query", name}, {"render_fps", render_fps}, {"ceiling_fps", ceiling_fps},
                         {"ratio", render_ratio}});
    }
  }
  std::printf("\n%-8s %12s %12s %12s\n", "threads", "osmesa fps", "embree fps", "osmesa/embree");
  for (std::size_t i = 0; i < thread_counts.size(); ++i) {
    std::printf("%-8d %12.1f %12.1f %12.3f\n", thread_counts[i], osmesa_fps[i], embree_default_fps[i], osmesa_vs_embree[i]);
    results.push_back({{"backend", "osmesa"}, {"threads", thread_counts[i]}, {"render_fps", osmesa_fps[i]}, {"osmesa_over_embree", osmesa_vs_embree[i]}});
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
  row("embree render fps", embree_default_fps, true);
  row("embree ceiling fps", ceiling_default_fps, true);
  row("render / ceiling (>= 0.6)", ratio, false);
  row("osmesa fps", osmesa_fps, true);
  row("osmesa / embree (>= 1)", osmesa_vs_embree, false);
  if (!args.json_out.empty())
    WriteJsonFile(args.json_out, {{"benchmark", "render"}, {"width", K.width}, {"height", K.height}, {"gl", osmesa.front()->GlVersion()}, {"results", results}});
  return 0;
}

}  // namespace hallway::tools
