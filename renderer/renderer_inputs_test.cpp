// Bad input to either backend gives an InputError naming the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "renderer/box_world_testing.h"
#include "renderer/renderer.h"

namespace hallway {
namespace {

using render_testing::BoxCorridor;

template <typename Fn>
std::string InputErrorOf(Fn fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

class RendererInputs : public ::testing::TestWithParam<Backend> {
 protected:
  World world_ = BoxCorridor();
  PinholeIntrinsics K_ = PinholeIntrinsics::FromHorizontalFov(160, 66, 1.4);
};

TEST_P(RendererInputs, CameraOutsideTheWorld) {
  auto r = MakeRenderer(GetParam(), world_);
  EXPECT_NE(InputErrorOf([&] { r->Render(K_, CameraPoseOnRobot({-3.0, 0.0, 0.0}, {})); }).find("outside the world's free space"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { r->Render(K_, CameraPoseOnRobot({5.0, 4.0, 0.0}, {})); }).find("outside"), std::string::npos);
}

TEST_P(RendererInputs, CameraInsideAWall) {
  auto r = MakeRenderer(GetParam(), world_);
  // On the left wall (y = 1) and a hair inside it.
  EXPECT_NE(InputErrorOf([&] { r->Render(K_, CameraPoseOnRobot({5.0, 1.0, 0.0}, {})); }).find("wall"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { r->Render(K_, CameraPoseOnRobot({5.0, 0.995, 0.0}, {})); }).find("of a wall"), std::string::npos);
  // Below the ground and above the ceiling.
  EXPECT_NE(InputErrorOf([&] { r->Render(K_, CameraPoseOnRobot({5.0, 0.0, 0.0}, {.height = 2.6})); }).find("ceiling"), std::string::npos);
}

TEST_P(RendererInputs, NanInPose) {
  auto r = MakeRenderer(GetParam(), world_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(InputErrorOf([&] { r->Render(K_, CameraPoseOnRobot({5.0, nan, 0.0}, {})); }).find("NaN"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { r->Render(K_, CameraPoseOnRobot({5.0, 0.0, nan}, {})); }).find("NaN"), std::string::npos);
  Isometry3 skew = CameraPoseOnRobot({5.0, 0.0, 0.0}, {});
  skew.linear() *= 2.0;
  EXPECT_NE(InputErrorOf([&] { r->Render(K_, skew); }).find("rotation"), std::string::npos);
}

TEST_P(RendererInputs, ZeroSizeImage) {
  auto r = MakeRenderer(GetParam(), world_);
  PinholeIntrinsics K = K_;
  K.width = 0;
  EXPECT_NE(InputErrorOf([&] { r->Render(K, CameraPoseOnRobot({5.0, 0.0, 0.0}, {})); }).find("image size"), std::string::npos);
  K = K_;
  K.height = -3;
  EXPECT_NE(InputErrorOf([&] { r->Render(K, CameraPoseOnRobot({5.0, 0.0, 0.0}, {})); }).find("image size"), std::string::npos);
  K = K_;
  K.fx = 0.0;
  EXPECT_NE(InputErrorOf([&] { r->Render(K, CameraPoseOnRobot({5.0, 0.0, 0.0}, {})); }).find("fx"), std::string::npos);
}

TEST_P(RendererInputs, EmptyOrBrokenWorld) {
  EXPECT_NE(InputErrorOf([&] { MakeRenderer(GetParam(), World{}); }).find("empty world"), std::string::npos);
  World no_materials = world_;
  no_materials.materials.clear();
  EXPECT_NE(InputErrorOf([&] { MakeRenderer(GetParam(), no_materials); }).find("no materials"), std::string::npos);
  World bad_index = world_;
  bad_index.mesh.triangles[3][1] = 1000;
  EXPECT_NE(InputErrorOf([&] { MakeRenderer(GetParam(), bad_index); }).find("triangles[3]"), std::string::npos);
  World bad_texture = world_;
  bad_texture.materials[1].albedo.rgb.pop_back();
  EXPECT_NE(InputErrorOf([&] { MakeRenderer(GetParam(), bad_texture); }).find("materials[1]"), std::string::npos);
}

TEST_P(RendererInputs, BadOptions) {
  EXPECT_NE(InputErrorOf([&] { MakeRenderer(GetParam(), world_, {.threads = -1}); }).find("threads"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { MakeRenderer(GetParam(), world_, {.supersampling = 0}); }).find("supersampling"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Backends, RendererInputs, ::testing::Values(Backend::kEmbree, Backend::kOsmesa),
                         [](const ::testing::TestParamInfo<Backend>& p) { return std::string(ToString(p.param)); });

TEST(RendererNames, RoundTrip) {
  for (Backend b : {Backend::kEmbree, Backend::kOsmesa}) EXPECT_EQ(BackendFromString(ToString(b)), b);
  EXPECT_FALSE(BackendFromString("vulkan").has_value());
}

}  // namespace
}  // namespace hallway
