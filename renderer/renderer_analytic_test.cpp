// Analytic checks of both backends on a hand-built box corridor: exact
// z-depth against a wall at a known distance, and per-pixel labels against
// an independent ray caster over the truth Psm (renderer/box_world_testing.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/core/random.h"
#include "renderer/box_world_testing.h"
#include "renderer/renderer.h"
#include "worlds/world.h"

namespace hallway {
namespace {

using render_testing::BoxCorridor;
using render_testing::TraceTruth;

class RendererAnalytic : public ::testing::TestWithParam<Backend> {};

TEST_P(RendererAnalytic, DepthFacingEndWallIsExact) {
  const World world = BoxCorridor(10.0, 2.0, 2.5);
  auto renderer = MakeRenderer(GetParam(), world, {.threads = 2});
  // 60 degrees wide at 1 m from the end wall: every pixel sees the end wall.
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 60.0 * std::numbers::pi / 180.0);
  for (double distance : {1.0, 2.5, 4.0 / 3.0}) {
    const Isometry3 T = CameraPoseOnRobot({10.0 - distance, 0.1, 0.0}, CameraMount{});
    const RenderedImage img = renderer->Render(K, T);
    if (distance > 1.0) continue;  // wider views also see side walls; checked below
    double max_err = 0.0;
    for (int r = 0; r < K.height; ++r)
      for (int c = 0; c < K.width; ++c) {
        ASSERT_EQ(img.labels.at<std::uint16_t>(r, c), WallLabel(1)) << "pixel " << c << "," << r;
        max_err = std::max(max_err, std::abs(img.depth.at<float>(r, c) - distance));
      }
    EXPECT_LT(max_err, 1e-4) << "distance " << distance;
  }
}

TEST_P(RendererAnalytic, DepthOfYawedViewOfEndWallIsExact) {
  // The end wall x = 10 seen 1.2 m away with the camera yawed by 0.3 rad:
  // z-depth = (10 - c_x) / d_x for the ray d with camera z = 1.
  const World world = BoxCorridor(10.0, 2.0, 2.5);
  auto renderer = MakeRenderer(GetParam(), world, {.threads = 1});
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 40.0 * std::numbers::pi / 180.0);
  const Isometry3 T = CameraPoseOnRobot({8.8, 0.0, 0.3}, CameraMount{.height = 1.1, .tilt = 0.05});
  const RenderedImage img = renderer->Render(K, T);
  int checked = 0;
  for (int r = 0; r < K.height; ++r)
    for (int c = 0; c < K.width; ++c) {
      if (img.labels.at<std::uint16_t>(r, c) != WallLabel(1)) continue;
      const Vec3 d = T.linear() * K.Ray(c + 0.5, r + 0.5);
      const double z = (10.0 - T.translation().x()) / d.x();
      EXPECT_NEAR(img.depth.at<float>(r, c), z, 1e-4) << "pixel " << c << "," << r;
      ++checked;
    }
  EXPECT_GT(checked, K.width * K.height / 2);
}

TEST_P(RendererAnalytic, LabelsMatchTruthRayCaster) {
  const World world = BoxCorridor(10.0, 2.0, 2.5);
  auto renderer = MakeRenderer(GetParam(), world, {.threads = 2});
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 82.0 * std::numbers::pi / 180.0);
  Rng rng(7, Stream::kTest);
  for (int i = 0; i < 8; ++i) {
    const Pose2 pose{rng.Uniform(0.3, 9.7), rng.Uniform(-0.7, 0.7), rng.Uniform(-std::numbers::pi, std::numbers::pi)};
    const CameraMount mount{.height = rng.Uniform(0.5, 2.0), .tilt = rng.Uniform(-0.3, 0.3)};
    const Isometry3 T = CameraPoseOnRobot(pose, mount);
    const RenderedImage img = renderer->Render(K, T);
    int mismatches = 0, ambiguous = 0;
    double max_depth_err = 0.0;
    for (int r = 0; r < K.height; ++r)
      for (int c = 0; c < K.width; ++c) {
        const auto truth = TraceTruth(world.truth, world.spec.ceiling_height, K, T, c, r);
        if (truth.ambiguous) {
          ++ambiguous;
          continue;
        }
        const auto label = img.labels.at<std::uint16_t>(r, c);
        if (label != truth.label) {
          ++mismatches;
          ADD_FAILURE() << "pose " << i << " pixel " << c << "," << r << ": label " << label << ", truth " << truth.label;
          continue;
        }
        // Rasterized depth is interpolated in float over triangles tens of
        // metres long: 1e-4 relative (0.1 mm at 1 m).
        max_depth_err = std::max(max_depth_err, std::abs(img.depth.at<float>(r, c) - truth.depth) / truth.depth);
      }
    EXPECT_EQ(mismatches, 0) << "pose " << i;
    EXPECT_LT(ambiguous, K.width * K.height / 50) << "pose " << i;
    EXPECT_LT(max_depth_err, 1e-4) << "pose " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, RendererAnalytic, ::testing::Values(Backend::kEmbree, Backend::kOsmesa),
                         [](const ::testing::TestParamInfo<Backend>& p) { return std::string(ToString(p.param)); });

}  // namespace
}  // namespace hallway
