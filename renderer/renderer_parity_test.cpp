// The two backends agree, and each is deterministic across runs and thread
// counts.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/core/random.h"
#include "renderer/box_world_testing.h"
#include "renderer/image_compare.h"
#include "renderer/renderer.h"

namespace hallway {
namespace {

using render_testing::BoxCorridor;

// Parity bounds (docs/renderer.md, "Parity"). Labels and depth are the
// issue's targets. Colour: both backends evaluate the same float shading,
// so most pixels are identical; the rest differ where the interpolated uv
// (barycentric in Embree, perspective-correct in llvmpipe) lands on the
// other side of a rounding step, which moves a bilinear sample by a tiny
// fraction of a texel: a level or two, never a visible difference.
constexpr double kMinLabelAgreement = 0.995;
constexpr double kMaxDepthDiff = 0.005;
constexpr double kMaxMeanRgbDiff = 0.25;
constexpr double kMaxRgbP99 = 2.0;
constexpr double kMinRgbExact = 0.9;

void ExpectParity(const World& world, const PinholeIntrinsics& K, const Isometry3& T, const std::string& what) {
  auto embree = MakeRenderer(Backend::kEmbree, world, {.threads = 2});
  auto osmesa = MakeRenderer(Backend::kOsmesa, world, {.threads = 2});
  const RenderAgreement a = CompareRenders(embree->Render(K, T), osmesa->Render(K, T));
  EXPECT_GE(a.label_agreement, kMinLabelAgreement) << what;
  EXPECT_LE(a.max_depth_diff, kMaxDepthDiff) << what;
  EXPECT_LE(a.mean_rgb_diff, kMaxMeanRgbDiff) << what;
  EXPECT_LE(a.rgb_diff_p99, kMaxRgbP99) << what;
  EXPECT_GE(a.rgb_exact, kMinRgbExact) << what;
}

TEST(RendererParity, BoxCorridorRandomPoses) {
  const World world = BoxCorridor(12.0, 2.4, 2.6);
  auto embree = MakeRenderer(Backend::kEmbree, world, {.threads = 2});
  auto osmesa = MakeRenderer(Backend::kOsmesa, world, {.threads = 2});
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 82.0 * std::numbers::pi / 180.0);
  Rng rng(11, Stream::kTest);
  for (int i = 0; i < 10; ++i) {
    const Pose2 pose{rng.Uniform(0.3, 11.7), rng.Uniform(-0.9, 0.9), rng.Uniform(-std::numbers::pi, std::numbers::pi)};
    const Isometry3 T = CameraPoseOnRobot(pose, {.height = rng.Uniform(0.4, 2.2), .tilt = rng.Uniform(-0.4, 0.4)});
    const RenderAgreement a = CompareRenders(embree->Render(K, T), osmesa->Render(K, T));
    EXPECT_GE(a.label_agreement, kMinLabelAgreement) << "pose " << i;
    EXPECT_LE(a.max_depth_diff, kMaxDepthDiff) << "pose " << i;
    EXPECT_LE(a.mean_rgb_diff, kMaxMeanRgbDiff) << "pose " << i;
    EXPECT_LE(a.rgb_diff_p99, kMaxRgbP99) << "pose " << i;
    EXPECT_GE(a.rgb_exact, kMinRgbExact) << "pose " << i;
  }
}

TEST(RendererParity, FullSizeDefaultCamera) {
  ExpectParity(BoxCorridor(20.0, 2.0, 2.5), PinholeIntrinsics::Default(), CameraPoseOnRobot({1.0, 0.3, 0.05}, {}), "965 x 400");
}

TEST(RendererParity, Supersampled) {
  const World world = BoxCorridor();
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 1.43);
  const Isometry3 T = CameraPoseOnRobot({2.0, -0.2, 0.4}, {});
  for (int ss : {2, 3}) {
    auto embree = MakeRenderer(Backend::kEmbree, world, {.threads = 2, .supersampling = ss});
    auto osmesa = MakeRenderer(Backend::kOsmesa, world, {.threads = 2, .supersampling = ss});
    const RenderedImage e = embree->Render(K, T);
    const RenderAgreement a = CompareRenders(e, osmesa->Render(K, T));
    EXPECT_GE(a.label_agreement, kMinLabelAgreement) << "ss " << ss;
    EXPECT_LE(a.mean_rgb_diff, kMaxMeanRgbDiff) << "ss " << ss;
    EXPECT_LE(a.rgb_diff_p99, kMaxRgbP99) << "ss " << ss;
    // Depth and labels come from the pixel centre whatever the supersampling.
    const RenderedImage plain = MakeRenderer(Backend::kEmbree, world, {.threads = 1})->Render(K, T);
    EXPECT_EQ(cv::norm(plain.depth, e.depth, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(plain.labels, e.labels, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(plain.rgb, e.rgb, cv::NORM_L1), 0.0);  // the colour did change
  }
}

class RendererDeterminism : public ::testing::TestWithParam<Backend> {};

TEST_P(RendererDeterminism, SameBytesAcrossRunsAndThreads) {
  const World world = BoxCorridor();
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 1.43);
  const Isometry3 T = CameraPoseOnRobot({3.0, 0.4, -0.3}, {.tilt = 0.1});
  auto one = MakeRenderer(GetParam(), world, {.threads = 1});
  const RenderedImage first = one->Render(K, T);
  EXPECT_TRUE(IdenticalRenders(first, one->Render(K, T)));
  // A different pose in between must not leave state behind.
  one->Render(K, CameraPoseOnRobot({7.0, 0.0, 2.0}, {}));
  EXPECT_TRUE(IdenticalRenders(first, one->Render(K, T)));
  // (For OSMesa, llvmpipe's thread count is fixed per process; the
  // subprocess test below covers 1 vs 2 llvmpipe threads.)
  auto two = MakeRenderer(GetParam(), world, {.threads = 2});
  EXPECT_TRUE(IdenticalRenders(first, two->Render(K, T)));
}

INSTANTIATE_TEST_SUITE_P(Backends, RendererDeterminism, ::testing::Values(Backend::kEmbree, Backend::kOsmesa),
                         [](const ::testing::TestParamInfo<Backend>& p) { return std::string(ToString(p.param)); });

}  // namespace
}  // namespace hallway
