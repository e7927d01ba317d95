// Worlds right at every rotation (issue 11): right-angled junctions rotated
// in 1-degree steps, zigzag chains and long chains keep the walls of the
// unrotated world, and no floor-plan ring keeps a slit or sliver.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "engine/model/psm.h"
#include "worlds/floorplan.h"
#include "worlds/generate.h"
#include "worlds/layout_test_util.h"

namespace hallway {
namespace {

using testing::MakeSpec;
using testing::NodeIn;
constexpr double kPi = std::numbers::pi;
constexpr NodeKind kDE = NodeKind::kDeadEnd;

// Rotates every node of the spec about the origin by `deg` degrees.
WorldSpec Rotated(WorldSpec spec, double deg) {
  const double a = deg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  for (GraphNode& n : spec.graph.nodes) n.p = Vec2(c * n.p.x() - s * n.p.y(), s * n.p.x() + c * n.p.y());
  return spec;
}

// The smallest height of the triangle of a ring vertex and its neighbours
// over the ring (0 for a slit, spike or collinear vertex).
double ThinnestCorner(const FloorPlan& plan) {
  double best = 1e300;
  auto ring = [&](const std::vector<Vec2>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2& p = r[(i + r.size() - 1) % r.size()];
      const Vec2& q = r[i];
      const Vec2& n = r[(i + 1) % r.size()];
      const double longest = std::max({(q - p).norm(), (n - q).norm(), (n - p).norm()});
      best = std::min(best, std::abs(Cross(q - p, n - p)) / longest);
    }
  };
  for (const Polygon2& g : plan.regions) {
    ring(g.outer);
    for (const auto& h : g.holes) ring(h);
  }
  return best;
}

WorldSpec L10() {
  return MakeSpec("L", {{0, NodeKind::kL, 0, 0}, {1, kDE, 10, 0}, {2, kDE, 0, 10}}, {{0, 1, 2.0}, {0, 2, 2.0}});
}
WorldSpec T10() {
  return MakeSpec("T", {{0, NodeKind::kT, 0, 0}, {1, kDE, 10, 0}, {2, kDE, -10, 0}, {3, kDE, 0, 10}},
                  {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}});
}
WorldSpec Plus10() {
  return MakeSpec("plus", {{0, NodeKind::kPlus, 0, 0}, {1, kDE, 10, 0}, {2, kDE, -10, 0}, {3, kDE, 0, 10}, {4, kDE, 0, -10}},
                  {{0, 1, 2.0}, {0, 2, 2.0}, {0, 3, 2.0}, {0, 4, 2.0}});
}

void ExpectSameWallsAtEveryDegree(const WorldSpec& spec) {
  const World w0 = GenerateLayout(spec);
  int bad = 0;
  for (int deg = 0; deg < 360; ++deg) {
    const World w = GenerateLayout(Rotated(spec, deg + 0.5 * (deg % 7 == 3)));
    const bool same = w.truth.walls.size() == w0.truth.walls.size() && std::abs(Area(w.free_space) - Area(w0.free_space)) < 1e-9 &&
                      VertexCount(w.free_space) == VertexCount(w0.free_space) && ThinnestCorner(w.free_space) > 1e-3;
    if (!same) ++bad;
    EXPECT_TRUE(same) << spec.layout << " rotated " << deg << " deg: " << w.truth.walls.size() << " walls (unrotated "
                      << w0.truth.walls.size() << "), " << VertexCount(w.free_space) << " vertices (unrotated "
                      << VertexCount(w0.free_space) << "), thinnest corner " << ThinnestCorner(w.free_space) << " m";
    if (bad > 3) return;
  }
}

TEST(WorldsRotation, RightAngledLIsRightAtEveryDegree) { ExpectSameWallsAtEveryDegree(L10()); }
TEST(WorldsRotation, RightAngledTIsRightAtEveryDegree) { ExpectSameWallsAtEveryDegree(T10()); }
TEST(WorldsRotation, RightAngledPlusIsRightAtEveryDegree) { ExpectSameWallsAtEveryDegree(Plus10()); }

TEST(WorldsRotation, LRotatedTwoAndAHalfDegreesHasSixWalls) {
  const World w = GenerateLayout(Rotated(L10(), 2.5));
  EXPECT_EQ(w.truth.walls.size(), 6u);
  EXPECT_EQ(VertexCount(w.free_space), 6u);
  EXPECT_GT(ThinnestCorner(w.free_space), 1e-3);
}

// A zigzag chain: nodes every 6 m, turning +-90 degrees at each L.
WorldSpec Zigzag(int nodes, double step) {
  std::vector<NodeIn> ns;
  std::vector<std::tuple<int, int, double>> es;
  for (int i = 0; i < nodes; ++i) {
    const double x = step * ((i + 1) / 2), y = step * (i / 2);
    ns.push_back({i, i == 0 || i + 1 == nodes ? kDE : NodeKind::kL, x, y});
    if (i > 0) es.emplace_back(i - 1, i, 2.0);
  }
  return MakeSpec("network", ns, es);
}

// A zigzag of 6 m steps: nodes at (6 i, 6 (i mod 2)), turning 90 degrees at
// each L with its arms at 45 degrees to the axes (issue 11: with Boost's
// union, 9 nodes gave 19 walls instead of 18, and 721 nodes were refused
// with "the union of the layout pieces lost area").
WorldSpec ZigzagAt45(int nodes) {
  std::vector<NodeIn> ns;
  std::vector<std::tuple<int, int, double>> es;
  for (int i = 0; i < nodes; ++i) {
    ns.push_back({i, i == 0 || i + 1 == nodes ? kDE : NodeKind::kL, 6.0 * i, 6.0 * (i % 2)});
    if (i > 0) es.emplace_back(i - 1, i, 2.0);
  }
  return MakeSpec("network", ns, es);
}

TEST(WorldsRotation, ZigzagAt45DegreesHasTwoWallsPerTurn) {
  for (int n = 3; n <= 11; ++n) {
    const World w = GenerateLayout(ZigzagAt45(n));
    EXPECT_EQ(w.truth.walls.size(), static_cast<std::size_t>(4 + 2 * (n - 2))) << n << " nodes";
    EXPECT_GT(ThinnestCorner(w.free_space), 1e-3) << n << " nodes";
  }
}

TEST(WorldsRotation, LongZigzagAt45DegreesGenerates) {
  const World w = GenerateLayout(ZigzagAt45(721));
  EXPECT_EQ(w.truth.walls.size(), static_cast<std::size_t>(4 + 2 * 719));
  EXPECT_EQ(w.free_space.regions.size(), 1u);
}

TEST(WorldsRotation, ZigzagChainHasTwoWallsPerTurnMore) {
  // n nodes: n - 2 L turns; each turn adds one inner and one outer wall to
  // the two long walls and two end walls of a corridor.
  for (int n = 3; n <= 9; ++n)
    for (double deg : {0.0, 2.5, 17.0, 33.3}) {
      const World w = GenerateLayout(Rotated(Zigzag(n, 6.0), deg));
      EXPECT_EQ(w.truth.walls.size(), static_cast<std::size_t>(4 + 2 * (n - 2))) << n << " nodes at " << deg << " deg";
      EXPECT_GT(ThinnestCorner(w.free_space), 1e-3) << n << " nodes at " << deg << " deg";
    }
}

TEST(WorldsRotation, LongChainKeepsItsArea) {
  // 721 nodes, 720 edges of 6 m at 2 m wide: a zigzag staircase.
  const World w = GenerateLayout(Zigzag(721, 6.0));
  EXPECT_EQ(w.truth.walls.size(), static_cast<std::size_t>(4 + 2 * 719));
  EXPECT_GT(ThinnestCorner(w.free_space), 1e-3);
}

// A world and its rigid motions give the same truth up to that motion: the
// same walls (by id), segments and endpoint types, for right-angled layouts
// (where Boost's union failed) and a zigzag, at any rotation in 0.1-degree
// steps and any translation.
RC_GTEST_PROP(WorldsRotationProperty, RigidMotionOfRightAngledLayoutsMovesTheTruth, ()) {
  const Rigid2 T{*rc::gen::inRange(-1000, 1000) * 0.37, *rc::gen::inRange(-1000, 1000) * 0.41,
                 *rc::gen::inRange(-1800, 1800) * kPi / 1800.0};
  for (const WorldSpec& spec : {L10(), T10(), Plus10(), Zigzag(7, 6.0)}) {
    WorldSpec moved = spec;
    for (GraphNode& n : moved.graph.nodes) n.p = T * n.p;
    const Psm expected = Transform(GenerateLayout(spec).truth, T);
    const World w = GenerateLayout(moved);
    const Psm& actual = w.truth;
    RC_ASSERT(ThinnestCorner(w.free_space) > 1e-3);
    RC_ASSERT(actual.walls.size() == expected.walls.size());
    for (std::size_t i = 0; i < actual.walls.size(); ++i) {
      const Wall& a = actual.walls[i];
      const Wall& e = expected.walls[i];
      RC_ASSERT(a.segments.size() == e.segments.size());
      for (std::size_t j = 0; j < a.segments.size(); ++j) {
        RC_ASSERT((a.segments[j].first.p - e.segments[j].first.p).norm() <= 1e-6);
        RC_ASSERT((a.segments[j].second.p - e.segments[j].second.p).norm() <= 1e-6);
        RC_ASSERT(a.segments[j].first.type == e.segments[j].first.type);
        RC_ASSERT(a.segments[j].second.type == e.segments[j].second.type);
      }
    }
  }
}

}  // namespace
}  // namespace hallway
