// Both backends on generated worlds of every layout kind
// (GenerateWorld(SampleSpec(kind, seed))): parity, labels against the truth
// ray caster, determinism.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <numbers>

#include "renderer/box_world_testing.h"
#include "renderer/image_compare.h"
#include "renderer/renderer.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

using render_testing::TraceTruth;

// See renderer_parity_test.cpp for the reasoning behind the bounds.
constexpr double kMinLabelAgreement = 0.995;
constexpr double kMaxDepthDiff = 0.005;
constexpr double kMaxMeanRgbDiff = 0.25;
constexpr double kMaxRgbP99 = 2.0;

const World& CachedWorld(const std::string& kind, std::uint64_t seed) {
  static std::map<std::pair<std::string, std::uint64_t>, World> cache;  // test-local memo, not library state
  auto it = cache.find({kind, seed});
  if (it == cache.end()) it = cache.emplace(std::make_pair(kind, seed), GenerateWorld(SampleSpec(kind, seed))).first;
  return it->second;
}

class RendererWorlds : public ::testing::TestWithParam<std::string> {};

TEST_P(RendererWorlds, BackendsAgree) {
  const World& world = CachedWorld(GetParam(), 3);
  auto embree = MakeRenderer(Backend::kEmbree, world, {.threads = 2});
  auto osmesa = MakeRenderer(Backend::kOsmesa, world, {.threads = 2});
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 82.0 * std::numbers::pi / 180.0);
  const auto poses = SampleCameraPoses(world, 6, 17);
  ASSERT_EQ(poses.size(), 6u);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const RenderAgreement a = CompareRenders(embree->Render(K, poses[i]), osmesa->Render(K, poses[i]));
    EXPECT_GE(a.label_agreement, kMinLabelAgreement) << "pose " << i;
    EXPECT_LE(a.max_depth_diff, kMaxDepthDiff) << "pose " << i;
    EXPECT_LE(a.mean_rgb_diff, kMaxMeanRgbDiff) << "pose " << i;
    EXPECT_LE(a.rgb_diff_p99, kMaxRgbP99) << "pose " << i;
    std::printf("  %s pose %zu: labels %.5f, max depth diff %.2e m, rgb mean %.3f p99 %.0f max %d exact %.4f\n", GetParam().c_str(), i,
                a.label_agreement, a.max_depth_diff, a.mean_rgb_diff, a.rgb_diff_p99, a.max_rgb_diff, a.rgb_exact);
  }
}

TEST_P(RendererWorlds, EmbreeLabelsMatchTruth) {
  const World& world = CachedWorld(GetParam(), 3);
  auto embree = MakeRenderer(Backend::kEmbree, world, {.threads = 2});
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 82.0 * std::numbers::pi / 180.0);
  for (const Isometry3& T : SampleCameraPoses(world, 3, 23)) {
    const RenderedImage img = embree->Render(K, T);
    int mismatches = 0, ambiguous = 0;
    for (int r = 0; r < K.height; ++r)
      for (int c = 0; c < K.width; ++c) {
        const auto truth = TraceTruth(world.truth, world.spec.ceiling_height, K, T, c, r);
        if (truth.ambiguous) {
          ++ambiguous;
        } else if (img.labels.at<std::uint16_t>(r, c) != truth.label) {
          ++mismatches;
        } else if (truth.label != kLabelNothing) {
          EXPECT_NEAR(img.depth.at<float>(r, c), truth.depth, 1e-4 * truth.depth) << c << "," << r;
        }
      }
    EXPECT_EQ(mismatches, 0);
    EXPECT_LT(ambiguous, K.width * K.height / 20);
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, RendererWorlds, ::testing::Values("corridor", "L", "T", "plus", "Y", "deadend", "network"));

TEST(RendererWorldsDeterminism, GeneratedWorldSameBytesForOneAndTwoThreads) {
  const World& world = CachedWorld("T", 1);
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 1.43);
  const Isometry3 T = SampleCameraPoses(world, 1, 5).at(0);
  for (Backend b : {Backend::kEmbree, Backend::kOsmesa}) {
    const RenderedImage a = MakeRenderer(b, world, {.threads = 1})->Render(K, T);
    const RenderedImage c = MakeRenderer(b, world, {.threads = 2})->Render(K, T);
    EXPECT_TRUE(IdenticalRenders(a, c)) << ToString(b);
    // A rebuilt world renders the same bytes too.
    EXPECT_TRUE(IdenticalRenders(a, MakeRenderer(b, GenerateWorld(SampleSpec("T", 1)), {.threads = 2})->Render(K, T))) << ToString(b);
  }
}

}  // namespace
}  // namespace hallway
