#include "engine/hypotheses/wall_refiner.h"

#include <gtest/gtest.h>

namespace hallway {
namespace {

// One wall along y = 1 seen from below (free space at y < 1), x in [0, 4].
Psm OneWall() {
  Psm psm;
  Wall w;
  w.id = 7;
  w.line = Line2::Through({4, 1}, {0, 1});
  w.segments.push_back({{{0, 1}, EndpointType::kDihedral}, {{4, 1}, EndpointType::kIndefinite}});
  psm.walls.push_back(w);
  return psm;
}

TEST(EngineWallRefiner, MoveWallShiftsIntoFreeSpaceAndTurnsAboutTheMiddle) {
  const Psm psm = OneWall();
  ASSERT_GT(psm.walls[0].segments[0].free_normal().dot(Vec2(0, -1)), 0.99);
  const Psm shifted = MoveWall(psm, 0, 0.2, 0);
  EXPECT_NEAR(shifted.walls[0].segments[0].first.p.y(), 0.8, 1e-12) << "towards free space";
  EXPECT_NEAR(shifted.walls[0].segments[0].second.p.x(), 4.0, 1e-12);
  EXPECT_EQ(shifted.walls[0].segments[0].first.type, EndpointType::kDihedral) << "types are kept";
  const Psm turned = MoveWall(psm, 0, 0, 0.1);
  const Vec2 a = turned.walls[0].segments[0].first.p, b = turned.walls[0].segments[0].second.p;
  EXPECT_NEAR(0.5 * (a + b).y(), 1.0, 1e-9) << "the middle stays";
  EXPECT_NEAR(std::atan2(b.y() - a.y(), b.x() - a.x()), 0.1, 1e-9);
  EXPECT_FALSE(ValidatePsm(turned, {1e-9, 1e-9})) << "endpoints lie on the new line";
  const Psm back = MoveWall(shifted, 0, -0.2, 0);
  EXPECT_NEAR(back.walls[0].line.SignedDistance({2, 1}), 0, 1e-12);
}

TEST(EngineWallRefiner, WithoutTracksTheWallStays) {
  const RefinedWall r = RefineWall(OneWall(), 0, PinholeIntrinsics{}, {});
  EXPECT_EQ(r.shift, 0);
  EXPECT_EQ(r.turn, 0);
  EXPECT_EQ(r.gain, 0);
}

TEST(EngineWallRefiner, OptionsAreChecked) {
  RefinerOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.min_shift_step = 1.0;
  EXPECT_FALSE(o.IsValid(&why));
  o = {};
  o.shift_step = 0;
  EXPECT_FALSE(o.IsValid(&why));
}

}  // namespace
}  // namespace hallway
