// Routes over the layout graph and the trajectories sampled along them.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "sim/route.h"
#include "sim/sim_testing.h"
#include "sim/trajectory.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

using simtest::TWorld;

TEST(SimRoute, ParsesIdsAndRejectsNonAdjacentNodes) {
  const World w = TWorld();
  EXPECT_EQ(ParseRoute("1,0,3", w.spec.graph).nodes, (std::vector<int>{1, 0, 3}));
  EXPECT_EQ(ParseRoute(" 1, 0 ,2", w.spec.graph).ToString(), "1,0,2");
  try {
    ParseRoute("1,2", w.spec.graph, "--route");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--route: nodes 1 and 2 are not joined by a corridor"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseRoute("1,9", w.spec.graph), InputError);
  EXPECT_THROW(ParseRoute("1", w.spec.graph), InputError);
  EXPECT_THROW(ParseRoute("1,x", w.spec.graph), InputError);
  EXPECT_THROW(ParseRoute("1,,0", w.spec.graph), InputError);
  EXPECT_THROW(ParseRoute("1,0,", w.spec.graph), InputError);  // a trailing comma, as --at refuses one
}

TEST(SimRoute, AutoRouteVisitsEveryNodeFromADeadEndAndIsSeeded) {
  const World w = TWorld();
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const Route r = AutoRoute(w.spec.graph, seed);
    EXPECT_NE(r.nodes.front(), 0) << "starts at a dead end";
    for (int id : {0, 1, 2, 3}) EXPECT_NE(std::find(r.nodes.begin(), r.nodes.end(), id), r.nodes.end()) << "seed " << seed << " misses " << id;
    EXPECT_NO_THROW(ValidateRoute(r, w.spec.graph));
    EXPECT_EQ(AutoRoute(w.spec.graph, seed).nodes, r.nodes) << "deterministic";
  }
}

TEST(SimTrajectory, RespectsSpeedAndTurnRateLimitsPerFrame) {
  const World w = TWorld();
  TrajectoryOptions o;
  const Trajectory t = PlanTrajectory(w.spec.graph, ParseRoute("1,0,3,0,2", w.spec.graph), o);
  ASSERT_GT(t.frames().size(), 100u);
  const double max_step = o.speed / o.fps, max_turn = o.turn_rate / o.fps;
  EXPECT_LE(max_step, 0.1);
  EXPECT_LE(max_turn, 0.07);
  for (std::size_t i = 1; i < t.frames().size(); ++i) {
    const Pose2& a = t.frames()[i - 1].pose;
    const Pose2& b = t.frames()[i].pose;
    EXPECT_LE((b.position() - a.position()).norm(), max_step + 1e-6) << "frame " << i;
    EXPECT_LE(std::abs(WrapAngle(b.theta - a.theta)), max_turn + 1e-6) << "frame " << i;
    EXPECT_NEAR(t.frames()[i].t - t.frames()[i - 1].t, 1.0 / o.fps, 1e-9);
  }
  // Starts 1 m in from the dead end, heading into the corridor; ends 1 m before the last one.
  EXPECT_NEAR(t.frames().front().pose.x, -9.0, 1e-9);
  EXPECT_NEAR(t.frames().front().pose.theta, 0.0, 1e-9);
  EXPECT_NEAR((t.frames().back().pose.position() - Vec2(9.0, 0.0)).norm(), 0.0, 0.05);
  EXPECT_NO_THROW(CheckInFreeSpace(t, w.free_space, ParseRoute("1,0,3,0,2", w.spec.graph), o.margin));
}

TEST(SimTrajectory, TurnsOnArcsAndTurnsAroundAtDeadEnds) {
  const World w = TWorld();
  const Trajectory t = PlanTrajectory(w.spec.graph, ParseRoute("1,0,3,0,2", w.spec.graph), {});
  // The left turn at the T passes inside the corner: off the centreline,
  // never through the junction centre itself.
  double closest = 1e9;
  for (const TimedPose& p : t.dense()) closest = std::min(closest, p.pose.position().norm());
  EXPECT_GT(closest, 0.3);
  EXPECT_LT(closest, 0.5);  // (sqrt(2) - 1) * 1 m radius
  // The U-turn at node 3 (dead end at y = 10): the robot stops 1 m short
  // and turns in place by pi.
  bool turned = false;
  for (std::size_t i = 1; i < t.dense().size(); ++i) {
    const Pose2& a = t.dense()[i - 1].pose;
    const Pose2& b = t.dense()[i].pose;
    if ((a.position() - Vec2(0, 9)).norm() < 1e-9 && (b.position() - a.position()).norm() < 1e-12 && std::abs(WrapAngle(b.theta - a.theta)) > 0) turned = true;
  }
  EXPECT_TRUE(turned);
}

TEST(SimTrajectory, LeavingFreeSpaceIsAClearInputError) {
  World w = TWorld();
  // Narrow the side corridor's free space so the route through it hugs a wall.
  w.free_space.regions[0].outer = {{-10, -1}, {10, -1}, {10, 1}, {0.2, 1}, {0.2, 10}, {-1, 10}, {-1, 1}, {-10, 1}};
  const Route r = ParseRoute("1,0,3", w.spec.graph);
  const Trajectory t = PlanTrajectory(w.spec.graph, r, {});
  try {
    CheckInFreeSpace(t, w.free_space, r, 0.25);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("route 1,0,3: leg 0 -> 3 leaves free space"), std::string::npos) << e.what();
  }
}

// An L of two 8 m arms of the given width meeting at `angle_deg`.
World NarrowL(double width, double angle_deg) {
  WorldSpec spec;
  spec.layout = "L";
  const double a = angle_deg * std::numbers::pi / 180;
  spec.graph.nodes = {{0, NodeKind::kL, {0, 0}}, {1, NodeKind::kDeadEnd, {8, 0}}, {2, NodeKind::kDeadEnd, {8 * std::cos(a), 8 * std::sin(a)}}};
  spec.graph.edges = {{0, 1, width}, {0, 2, width}};
  return GenerateLayout(spec);
}

TEST(SimTrajectory, TurnsInNarrowCorridorsAreFittedToKeepTheMargin) {
  for (const double angle : {60.0, 90.0, 120.0, 150.0}) {
    const World w = NarrowL(0.9, angle);
    const Route r = ParseRoute("1,0,2", w.spec.graph);
    TrajectoryOptions o;  // 1 m turn radius, 0.25 m margin
    const Trajectory t = PlanTrajectory(w.spec.graph, r, o);
    EXPECT_NO_THROW(CheckInFreeSpace(t, w.free_space, r, o.margin)) << angle;
    // Wide corridors keep the requested radius: the same poses as before.
    const World wide = NarrowL(3.0, angle);
    const Trajectory u = PlanTrajectory(wide.spec.graph, r, o);
    EXPECT_NO_THROW(CheckInFreeSpace(u, wide.free_space, r, o.margin)) << angle;
    EXPECT_GT(u.duration(), 0);
  }
}

TEST(SimTrajectory, WhereNoRouteKeepsTheMarginItSaysSoInOneLine) {
  const World w = NarrowL(0.4, 90);
  try {
    (void)PlanTrajectory(w.spec.graph, ParseRoute("1,0,2", w.spec.graph), {});
    FAIL() << "expected NoRouteError";
  } catch (const NoRouteError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("route 1,0,2: no route keeps the margin on leg 1 -> 0: the corridor is 0.40 m wide, its centreline 0.20 m from a wall (margin 0.25 m)"),
              std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  // A sharp turn in a corridor just wide enough to drive straight is fitted.
  const World sharp = NarrowL(0.55, 35);
  const Route r = ParseRoute("1,0,2", sharp.spec.graph);
  EXPECT_NO_THROW(CheckInFreeSpace(PlanTrajectory(sharp.spec.graph, r, {}), sharp.free_space, r, 0.25));
}

TEST(SimTrajectory, ClearanceAndMarginNeverPrintAsEqualWhenTheyDiffer) {
  EXPECT_EQ(ClearanceText(0.2, 0.25), "0.20 m from a wall (margin 0.25 m)");
  EXPECT_EQ(ClearanceText(0.2496, 0.25), "0.2496 m from a wall (margin 0.2500 m)");
  EXPECT_EQ(ClearanceText(0.249999, 0.25), "0.249999 m from a wall (margin 0.250000 m)");
}

TEST(SimTrajectory, RejectsInvalidOptions) {
  const World w = TWorld();
  TrajectoryOptions o;
  o.fps = 0;
  EXPECT_THROW(PlanTrajectory(w.spec.graph, ParseRoute("1,0", w.spec.graph), o), InputError);
  o = {};
  o.speed = std::nan("");
  EXPECT_THROW(PlanTrajectory(w.spec.graph, ParseRoute("1,0", w.spec.graph), o), InputError);
}

TEST(SimTrajectory, MaxFramesCapsTheSequence) {
  const World w = TWorld();
  TrajectoryOptions o;
  o.max_frames = 17;
  EXPECT_EQ(PlanTrajectory(w.spec.graph, ParseRoute("1,0,2", w.spec.graph), o).frames().size(), 17u);
}

}  // namespace
}  // namespace hallway
