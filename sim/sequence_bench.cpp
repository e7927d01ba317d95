// Micro benchmarks of sequence generation's stages on the default T world
// at 965 x 400: Embree rendering, the truth step (visibility, knowledge,
// AOS, region) and the encoding of each image (PNG levels and strategies,
// float TIFF). `hallway bench sequence` measures the whole pipeline.
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>

#include "renderer/renderer.h"
#include "sim/frame_truth.h"
#include "sim/png_writer.h"
#include "sim/sequence_format.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

World& TWorld() {
  static World w = [] {
    for (const WorldSpec& s : DefaultWorldSpecs())
      if (s.layout == "T") return GenerateWorld(s);
    return World{};
  }();
  return w;
}

Pose2 ViewPose() {
  const World& w = TWorld();
  const GraphNode& a = w.spec.graph.nodes[1];
  const GraphNode& j = w.spec.graph.nodes[0];
  const Vec2 d = (j.p - a.p).normalized();
  const Vec2 p = a.p + 3.0 * d;
  return {p.x(), p.y(), std::atan2(d.y(), d.x())};
}

RenderedImage& Frame() {
  static RenderedImage img = MakeRenderer(Backend::kEmbree, TWorld())->Render(PinholeIntrinsics::Default(), CameraPoseOnRobot(ViewPose(), {}));
  return img;
}

void BM_RenderEmbree(benchmark::State& state) {
  auto r = MakeRenderer(Backend::kEmbree, TWorld(), RenderOptions{.threads = static_cast<int>(state.range(0))});
  const Isometry3 T = CameraPoseOnRobot(ViewPose(), {});
  for (auto _ : state) benchmark::DoNotOptimize(r->Render(PinholeIntrinsics::Default(), T));
}
BENCHMARK(BM_RenderEmbree)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TruthStep(benchmark::State& state) {
  TruthTracker tracker(TWorld().truth, PinholeIntrinsics::Default());
  const Pose2 p = ViewPose();
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(tracker.Step(i++, p, CameraPoseOnRobot(p, {})));
}
BENCHMARK(BM_TruthStep)->Unit(benchmark::kMillisecond);

void Encode(benchmark::State& state, const cv::Mat& m, const std::vector<int>& params, const char* ext) {
  std::vector<std::uint8_t> buf;
  for (auto _ : state) {
    cv::imencode(ext, m, buf, params);
    benchmark::DoNotOptimize(buf.data());
  }
  state.counters["kB"] = buf.size() / 1024.0;
}

void BM_EncodeRgbPng(benchmark::State& state) {
  Encode(state, Frame().rgb, {cv::IMWRITE_PNG_COMPRESSION, static_cast<int>(state.range(0)), cv::IMWRITE_PNG_STRATEGY, static_cast<int>(state.range(1))}, ".png");
}
void BM_EncodeDepthPng(benchmark::State& state) {
  const cv::Mat d = DepthToTum16(Frame().depth);
  Encode(state, d, {cv::IMWRITE_PNG_COMPRESSION, static_cast<int>(state.range(0)), cv::IMWRITE_PNG_STRATEGY, static_cast<int>(state.range(1))}, ".png");
}
void BM_EncodeLabelsPng(benchmark::State& state) {
  Encode(state, Frame().labels, {cv::IMWRITE_PNG_COMPRESSION, static_cast<int>(state.range(0)), cv::IMWRITE_PNG_STRATEGY, static_cast<int>(state.range(1))}, ".png");
}
void BM_EncodeDepthTiff(benchmark::State& state) { Encode(state, Frame().depth, {}, ".tiff"); }
void BM_DepthToTum16(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(DepthToTum16(Frame().depth));
}

// (level, strategy): strategy 0 default, 2 Huffman only, 3 RLE.
#define PNG_ARGS ->Args({1, 0})->Args({1, 2})->Args({1, 3})->Args({3, 0})->Unit(benchmark::kMillisecond)
BENCHMARK(BM_EncodeRgbPng) PNG_ARGS;
BENCHMARK(BM_EncodeDepthPng) PNG_ARGS;
BENCHMARK(BM_EncodeLabelsPng) PNG_ARGS;
BENCHMARK(BM_EncodeDepthTiff)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthToTum16)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hallway

namespace hallway {
namespace {

void EncodeOwn(benchmark::State& state, const cv::Mat& m) {
  std::vector<std::uint8_t> buf;
  const PngOptions o{1, static_cast<PngFilter>(state.range(0) % 10), state.range(0) >= 10};
  for (auto _ : state) {
    EncodePng(m, o, &buf);
    benchmark::DoNotOptimize(buf.data());
  }
  state.counters["kB"] = buf.size() / 1024.0;
}
void BM_OwnPngRgb(benchmark::State& state) { EncodeOwn(state, Frame().rgb); }
void BM_OwnPngDepth(benchmark::State& state) { EncodeOwn(state, DepthToTum16(Frame().depth)); }
void BM_OwnPngLabels(benchmark::State& state) { EncodeOwn(state, Frame().labels); }
// Filters: 0 none, 1 sub, 2 up, 3 average, 4 paeth, 5 adaptive (all five).
// 10 + filter: the same with zlib's Huffman-only strategy.
BENCHMARK(BM_OwnPngRgb)->DenseRange(0, 5)->Arg(11)->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OwnPngDepth)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OwnPngLabels)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hallway
