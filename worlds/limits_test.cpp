// Validation limits hold with their stated tolerance (issue 11): a Y at
// exactly the smallest branch angle and a turn at exactly the smallest turn
// are accepted, and two junctions whose mouths meet (a jog) generate.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "worlds/floorplan.h"
#include "worlds/generate.h"
#include "worlds/layout_test_util.h"

namespace hallway {
namespace {

using testing::MakeSpec;
constexpr double kPi = std::numbers::pi;
constexpr NodeKind kDE = NodeKind::kDeadEnd;

Vec2 At(double deg, double r) { return r * Vec2(std::cos(deg * kPi / 180), std::sin(deg * kPi / 180)); }

std::string ErrorOf(const WorldSpec& spec) {
  try {
    GenerateLayout(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldsLimits, YAtExactlyThirtyDegreesIsAccepted) {
  // Arms at 0, 30 and 195 degrees: the 30-degree gap computes a hair under 30.
  const Vec2 a = At(0, 10), b = At(30, 10), c = At(195, 10);
  const WorldSpec spec = MakeSpec("Y", {{0, NodeKind::kY, 0, 0}, {1, kDE, a.x(), a.y()}, {2, kDE, b.x(), b.y()}, {3, kDE, c.x(), c.y()}},
                                  {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}});
  EXPECT_EQ(ErrorOf(spec), "");
  const Vec2 b2 = At(29.9, 10);
  WorldSpec narrow = spec;
  narrow.graph.nodes[2].p = b2;
  EXPECT_NE(ErrorOf(narrow).find("(branch angle 29.9 deg; at least 30 deg allowed)"), std::string::npos) << ErrorOf(narrow);
}

TEST(WorldsLimits, TurnOfExactlyTenDegreesIsAccepted) {
  // An L whose arms are 170 degrees apart: 10 degrees from straight.
  for (double heading : {0.0, 17.0, 33.0, 61.0}) {
    const Vec2 a = At(heading, 10), b = At(heading + 170, 10);
    const WorldSpec spec = MakeSpec("L", {{0, NodeKind::kL, 0, 0}, {1, kDE, a.x(), a.y()}, {2, kDE, b.x(), b.y()}}, {{0, 1, 2.0}, {0, 2, 2.0}});
    EXPECT_EQ(ErrorOf(spec), "") << heading;
  }
}

// Two T junctions 2 m apart on opposite sides of a 2 m corridor: their mouths
// meet at x = 1.
WorldSpec Jog(double gap) {
  return MakeSpec("network",
                  {{0, NodeKind::kT, 0, 0}, {1, NodeKind::kT, gap, 0}, {2, kDE, -8, 0}, {3, kDE, 0, 8}, {4, kDE, 10, 0}, {5, kDE, gap, -8}},
                  {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}, {1, 4, 2.0}, {1, 5, 2.0}});
}

TEST(WorldsLimits, JunctionsWhoseMouthsMeetGenerate) {
  const World w = GenerateLayout(Jog(2.0));
  ASSERT_EQ(w.free_space.regions.size(), 1u);
  EXPECT_NEAR(Area(w.free_space), 18 * 2 + 7 * 2 + 7 * 2, 1e-9);
  // Top and bottom walls of two segments each, two walls per stem and its
  // end wall, the two end walls of the through corridor.
  EXPECT_EQ(w.truth.walls.size(), 10u);
}

TEST(WorldsLimits, JunctionsWhoseMouthsOverlapAreRefused) {
  EXPECT_NE(ErrorOf(Jog(1.5)).find("too short for its junctions"), std::string::npos) << ErrorOf(Jog(1.5));
  EXPECT_NE(ErrorOf(Jog(1.5)).find("the mouths may meet, not overlap"), std::string::npos) << ErrorOf(Jog(1.5));
}

// Issue 15 / issue 10 point 3: invalid options are bad input (thrown),
// not an abort; resource limits and the ceiling refuse with one line.
TEST(WorldsLimits, InvalidOptionsThrowInsteadOfAborting) {
  const WorldSpec spec = MakeSpec("L", {{0, NodeKind::kL, 0, 0}, {1, kDE, 10, 0}, {2, kDE, 0, 10}}, {{0, 1, 2.0}, {0, 2, 2.0}});
  LayoutOptions bad;
  bad.max_size = -1;
  EXPECT_THROW(ComputeLayoutGeometry(spec, bad), InputError);
  FloorPlanOptions bad_plan;
  bad_plan.min_ring_area = -1;
  EXPECT_THROW(UnionOfPolygons({}, bad_plan), InputError);
}

TEST(WorldsLimits, ResourceLimitsAndTheCeilingAreRefused) {
  // A square loop of 20 km sides is within +-10 km but 80 km of corridor.
  WorldSpec loop = MakeSpec("network", {{0, NodeKind::kL, -1e4, -1e4}, {1, NodeKind::kL, 1e4, -1e4}, {2, NodeKind::kL, 1e4, 1e4}, {3, NodeKind::kL, -1e4, 1e4}},
                            {{0, 1, 2.0}, {1, 2, 2.0}, {2, 3, 2.0}, {3, 0, 2.0}});
  EXPECT_NE(ErrorOf(loop).find("a layout may have at most 10000 m of corridor"), std::string::npos) << ErrorOf(loop);
  WorldSpec low = MakeSpec("L", {{0, NodeKind::kL, 0, 0}, {1, kDE, 10, 0}, {2, kDE, 0, 10}}, {{0, 1, 2.0}, {0, 2, 2.0}});
  low.ceiling_height = 5e-324;
  EXPECT_EQ(ErrorOf(low), "ceiling_height: must be >= 1 m (got 4.941e-324)");
  WorldSpec many = low;
  many.ceiling_height = 2.5;
  for (int i = 0; i < 1001; ++i) many.graph.edges.push_back({0, 1, 2.0});
  EXPECT_EQ(ErrorOf(many), "graph.edges: at most 1000 edges (got 1003)");
}

}  // namespace
}  // namespace hallway
