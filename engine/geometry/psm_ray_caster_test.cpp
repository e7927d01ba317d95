#include "engine/geometry/psm_ray_caster.h"

#include <gtest/gtest.h>

namespace hallway {
namespace {

// A corridor 2 m wide along +x: the left wall y = 1 and the right wall
// y = -1 from x = -5 to x = 5, free space between them.
Psm Corridor() {
  Psm psm;
  WallSegment left{{{5, 1}, EndpointType::kOccluding}, {{-5, 1}, EndpointType::kOccluding}};
  WallSegment right{{{-5, -1}, EndpointType::kOccluding}, {{5, -1}, EndpointType::kOccluding}};
  psm.walls.push_back(MakeWall(0, {left}));
  psm.walls.push_back(MakeWall(1, {right}));
  return psm;
}

TEST(GeometryPsmRayCaster, FirstWallAlongAMapRay) {
  const PsmRayCaster caster(Corridor());
  const auto up = caster.Cast({0, 0}, {0, 2});
  ASSERT_TRUE(up.has_value());
  EXPECT_EQ(up->wall, 0);
  EXPECT_NEAR(up->t, 0.5, 1e-12);  // |dir| = 2: t in units of dir
  EXPECT_NEAR(up->p.y(), 1.0, 1e-12);
  EXPECT_NEAR(up->s, 5.0, 1e-12);  // 5 m from the segment's first endpoint (5, 1)
  const auto down = caster.Cast({3, 0}, {0, -1});
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->wall, 1);
  EXPECT_NEAR(down->s, 8.0, 1e-12);
  EXPECT_FALSE(caster.Cast({0, 0}, {1, 0}).has_value());  // along the corridor: nothing
  EXPECT_FALSE(caster.Cast({0, 0}, {0, 1}, 1e-9, 0.5).has_value());  // beyond max_t
}

TEST(GeometryPsmRayCaster, PixelSeesGroundWallOrNothing) {
  const PsmRayCaster caster(Corridor());
  const PinholeIntrinsics K = PinholeIntrinsics::Default();
  // Camera 1 m high at the origin looking along +x (camera z = world x,
  // camera x = world -y, camera y = world -z).
  Isometry3 T_world_camera = Isometry3::Identity();
  T_world_camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T_world_camera.translation() = Vec3(0, 0, 1);

  // Straight down the image centre column, 100 px below the centre: the
  // ground at x = fy / 100.
  const PixelSurface g = caster.SurfaceAt(K, T_world_camera, {K.cx, K.cy + 100});
  ASSERT_EQ(g.kind, PixelSurface::Kind::kGround);
  EXPECT_NEAR(g.p_world.x(), K.fy / 100.0, 1e-9);
  EXPECT_NEAR(g.p_world.z(), 0.0, 1e-12);
  EXPECT_NEAR(g.range, K.fy / 100.0, 1e-9);

  // A pixel far to the left at the horizon row meets the left wall (y = 1).
  const PixelSurface w = caster.SurfaceAt(K, T_world_camera, {K.cx - 400, K.cy});
  ASSERT_EQ(w.kind, PixelSurface::Kind::kWall);
  EXPECT_EQ(w.wall, 0);
  EXPECT_NEAR(w.p_world.y(), 1.0, 1e-9);
  EXPECT_NEAR(w.p_world.x(), K.fx / 400.0, 1e-9);
  EXPECT_NEAR(w.p_world.z(), 1.0, 1e-9);

  // Below the horizon but far to the left, the wall is met before the
  // ground: the ray reaches y = 1 at x = fx/400 while the ground is at fy/20.
  const PixelSurface w2 = caster.SurfaceAt(K, T_world_camera, {K.cx - 400, K.cy + 20});
  ASSERT_EQ(w2.kind, PixelSurface::Kind::kWall);
  EXPECT_LT(w2.p_world.z(), 1.0);

  // Up the centre column: nothing (no wall ahead within the model, no ground).
  EXPECT_EQ(caster.SurfaceAt(K, T_world_camera, {K.cx, K.cy - 50}).kind, PixelSurface::Kind::kNothing);
}

}  // namespace
}  // namespace hallway
