// What a frame sees (ray casting on the map) and the knowledge Psm
// accumulated from it, with endpoint types, on hand-made worlds.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/knowledge.h"
#include "sim/sim_testing.h"
#include "sim/trajectory.h"
#include "tests/testing/model_checks.h"

namespace hallway {
namespace {

using simtest::CorridorWorld;
using simtest::SmallCamera;
using simtest::TWorld;

Isometry3 Camera(double x, double y, double theta) { return CameraPoseOnRobot({x, y, theta}, CameraMount{}); }

// The observed intervals of wall `id`, as x (or y) ranges of its segments.
const Wall* Find(const Psm& psm, int id) { return psm.FindWall(id); }

TEST(SimVisibility, StraightCorridorSeesBothSideWallsFromTheFirstVisibleGroundToTheRange) {
  const World w = CorridorWorld(30.0, 2.0);
  const PinholeIntrinsics K = SmallCamera();
  VisibilityOptions vis;
  vis.max_range = 10.0;
  KnowledgeAccumulator acc(w.truth);
  acc.Observe(K, Camera(5, 0, 0), vis);
  const Psm psm = acc.KnowledgePsm();
  // The ground-wall boundary of a side wall at forward distance x projects
  // to row cy + fy * 1 / x: inside the image from x = fy / (height - cy).
  const double x_near = K.fy * 1.0 / (K.height - K.cy);
  const double x_far = std::sqrt(vis.max_range * vis.max_range - 1.0);
  EXPECT_NEAR(x_near, 2.79, 0.01);
  ASSERT_EQ(psm.walls.size(), 2u) << "only the two side walls; nothing behind, the far end out of range";
  for (int id : {0, 1}) {
    const Wall* wall = Find(psm, id);
    ASSERT_NE(wall, nullptr);
    ASSERT_EQ(wall->segments.size(), 1u);
    const WallSegment& s = wall->segments[0];
    const double lo = std::min(s.first.p.x(), s.second.p.x()), hi = std::max(s.first.p.x(), s.second.p.x());
    EXPECT_NEAR(lo, 5 + x_near, 1e-4) << "wall " << id;
    EXPECT_NEAR(hi, 5 + x_far, 1e-4) << "wall " << id;
    EXPECT_EQ(s.first.type, EndpointType::kIndefinite);
    EXPECT_EQ(s.second.type, EndpointType::kIndefinite);
  }
  testing::ExpectValidPsm(psm);
}

TEST(SimVisibility, AfterAUTurnBothDirectionsAreKnown) {
  const World w = CorridorWorld(30.0, 2.0);
  const PinholeIntrinsics K = SmallCamera();
  VisibilityOptions vis;
  KnowledgeAccumulator acc(w.truth);
  for (int k = 0; k <= 10; ++k) acc.Observe(K, Camera(15, 0, k * std::numbers::pi / 10), vis);
  const Psm psm = acc.KnowledgePsm();
  for (int id : {0, 1}) {
    const Wall* wall = Find(psm, id);
    ASSERT_NE(wall, nullptr);
    // Seen ahead (x > 15) and behind (x < 15), each from 2.79 m on; the
    // piece beside the robot stays unseen.
    ASSERT_EQ(wall->segments.size(), 2u) << "wall " << id;
    double lo = 1e9, hi = -1e9;
    for (const WallSegment& s : wall->segments) {
      lo = std::min({lo, s.first.p.x(), s.second.p.x()});
      hi = std::max({hi, s.first.p.x(), s.second.p.x()});
    }
    EXPECT_NEAR(lo, 15 - std::sqrt(99.0), 1e-3);
    EXPECT_NEAR(hi, 15 + std::sqrt(99.0), 1e-3);
  }
}

TEST(SimVisibility, ConcaveCornerWithBothWallsSeenIsDihedral) {
  const World w = CorridorWorld(12.0, 2.0);
  VisibilityOptions vis;
  vis.max_range = 15.0;
  KnowledgeAccumulator acc(w.truth);
  acc.Observe(SmallCamera(), Camera(2, 0, 0), vis);
  const Psm psm = acc.KnowledgePsm();
  const Wall* end = Find(psm, 3);
  ASSERT_NE(end, nullptr);
  ASSERT_EQ(end->segments.size(), 1u);
  EXPECT_EQ(end->segments[0].first.type, EndpointType::kDihedral);
  EXPECT_EQ(end->segments[0].second.type, EndpointType::kDihedral);
  EXPECT_NEAR((end->segments[0].first.p - Vec2(12, 1)).norm(), 0.0, 1e-9);
  const Wall* left = Find(psm, 1);
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->segments.back().second.type, EndpointType::kDihedral);
  EXPECT_EQ(left->segments.back().first.type, EndpointType::kIndefinite) << "starts where the image's lower edge cuts it";
}

TEST(SimVisibility, SideOpeningSeenFromTheMainCorridorHasAnOccludingEdge) {
  const World w = TWorld();
  KnowledgeAccumulator acc(w.truth);
  acc.Observe(SmallCamera(), Camera(-6, 0, 0), VisibilityOptions{});
  const Psm psm = acc.KnowledgePsm();
  const Wall* top = Find(psm, 1);
  ASSERT_NE(top, nullptr);
  ASSERT_EQ(top->segments.size(), 2u) << "the two sides of the opening";
  // Near side: ends at the convex corner (-1, 1), seen against the side corridor behind it.
  EXPECT_NEAR((top->segments[0].second.p - Vec2(-1, 1)).norm(), 0.0, 1e-9);
  EXPECT_EQ(top->segments[0].second.type, EndpointType::kOccluding);
  // Far side: starts at the concave corner (1, 1), where the side corridor's wall 5 is seen too.
  EXPECT_NEAR((top->segments[1].first.p - Vec2(1, 1)).norm(), 0.0, 1e-9);
  EXPECT_EQ(top->segments[1].first.type, EndpointType::kDihedral);
  const Wall* side = Find(psm, 5);
  ASSERT_NE(side, nullptr);
  EXPECT_EQ(side->segments.back().second.type, EndpointType::kDihedral);
  EXPECT_EQ(Find(psm, 4), nullptr) << "wall 4 faces away from the main corridor";
}

TEST(SimVisibility, WallRunningOutOfTheImageIsIndefinite) {
  // An 8 m wide hall: the side wall leaves through the image's left border
  // before its bottom would leave through the lower edge.
  const World w = CorridorWorld(30.0, 8.0);
  const PinholeIntrinsics K = SmallCamera();
  VisibilityOptions vis;
  vis.max_range = 12.0;
  KnowledgeAccumulator acc(w.truth);
  acc.Observe(K, Camera(5, 0, 0), vis);
  const Psm psm = acc.KnowledgePsm();
  const Wall* left = Find(psm, 1);
  ASSERT_NE(left, nullptr);
  ASSERT_EQ(left->segments.size(), 1u);
  const double x_edge = 5 + 4.0 * K.fx / K.cx;  // the column u = 0 meets y = 4
  EXPECT_NEAR(left->segments[0].first.p.x(), x_edge, 1e-4);
  EXPECT_EQ(left->segments[0].first.type, EndpointType::kIndefinite);
}

TEST(SimKnowledge, OnlyGrowsAlongASequenceAndAFullTourOfATIsCompleteKnowledge) {
  const World w = TWorld();
  VisibilityOptions vis;
  vis.max_range = 25.0;  // long enough that whatever the camera looks at, it sees
  KnowledgeAccumulator acc(w.truth);
  const Route route = ParseRoute("1,0,2,0,3,0,1", w.spec.graph);
  const Trajectory traj = PlanTrajectory(w.spec.graph, route, {});
  Psm previous;
  auto rank = [](EndpointType t) { return t == EndpointType::kIndefinite ? 0 : t == EndpointType::kOccluding ? 1 : 2; };
  int frame = 0;
  for (const TimedPose& f : traj.frames()) {
    acc.Observe(SmallCamera(), CameraPoseOnRobot(f.pose, {}), vis);
    const Psm now = acc.KnowledgePsm();
    ASSERT_FALSE(ValidatePsm(now).has_value()) << *ValidatePsm(now);
    // Every earlier segment lies inside a segment of the same wall now.
    for (const Wall& old_wall : previous.walls) {
      const Wall* wall = now.FindWall(old_wall.id);
      ASSERT_NE(wall, nullptr) << "frame " << frame << " lost wall " << old_wall.id;
      for (const WallSegment& s : old_wall.segments) {
        const double a = wall->line.Coordinate(s.first.p), b = wall->line.Coordinate(s.second.p);
        bool inside = false;
        for (const WallSegment& t : wall->segments) {
          const double c = wall->line.Coordinate(t.first.p), d = wall->line.Coordinate(t.second.p);
          const double lo = std::min(c, d) - 1e-9, hi = std::max(c, d) + 1e-9;
          if (std::min(a, b) >= lo && std::max(a, b) <= hi) {
            inside = true;
            // Where both ends coincide, knowledge of the end only improves.
            if ((t.first.p - s.first.p).norm() < 1e-9) {
              EXPECT_GE(rank(t.first.type), rank(s.first.type));
            }
            if ((t.second.p - s.second.p).norm() < 1e-9) {
              EXPECT_GE(rank(t.second.type), rank(s.second.type));
            }
          }
        }
        EXPECT_TRUE(inside) << "frame " << frame << " wall " << old_wall.id << " shrank";
      }
    }
    previous = now;
    ++frame;
  }
  testing::ExpectPsmNear(acc.KnowledgePsm(), w.truth, 1e-9);
}

}  // namespace
}  // namespace hallway
