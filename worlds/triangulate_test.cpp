#include "worlds/triangulate.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "engine/core/random.h"

namespace hallway {
namespace {

// Signed area of a ring (shoelace; positive when counter-clockwise).
double RingArea(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) twice += Cross(ring[k], ring[(k + 1) % ring.size()]);
  return 0.5 * twice;
}

double TriangleArea(const std::vector<Vec2>& v, const std::array<int, 3>& t) {
  return 0.5 * Cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]);
}

double PolygonArea(const Polygon2& p) {
  double area = std::abs(RingArea(p.outer));
  for (const auto& hole : p.holes) area -= std::abs(RingArea(hole));
  return area;
}

// The triangles cover the polygon exactly: all counter-clockwise, areas sum
// to the polygon's area.
void ExpectExactCover(const Polygon2& polygon, std::size_t expected_triangles = 0) {
  const std::vector<Vec2> v = PolygonVertices(polygon);
  const auto triangles = TriangulatePolygon(polygon);
  if (expected_triangles > 0) {
    EXPECT_EQ(triangles.size(), expected_triangles);
  }
  double sum = 0.0;
  for (const auto& t : triangles) {
    for (int i : t) ASSERT_TRUE(i >= 0 && i < static_cast<int>(v.size()));
    const double a = TriangleArea(v, t);
    EXPECT_GT(a, 0.0);
    sum += a;
  }
  EXPECT_NEAR(sum, PolygonArea(polygon), 1e-9 * std::max(1.0, PolygonArea(polygon)));
}

TEST(WorldsTriangulate, SquareGivesTwoTriangles) { ExpectExactCover({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {}}, 2); }

TEST(WorldsTriangulate, ClockwiseOuterRingStillGivesCounterClockwiseTriangles) {
  ExpectExactCover({{{0, 1}, {1, 1}, {1, 0}, {0, 0}}, {}}, 2);
}

TEST(WorldsTriangulate, NonConvexL) { ExpectExactCover({{{0, 0}, {10, 0}, {10, 8}, {8, 8}, {8, 2}, {0, 2}}, {}}, 4); }

TEST(WorldsTriangulate, CollinearVerticesOfASideOpening) {
  // A T: the bottom wall has collinear vertices; the cover is still exact.
  ExpectExactCover({{{0, 0}, {4, 0}, {6, 0}, {10, 0}, {10, 2}, {6, 2}, {6, 8}, {4, 8}, {4, 2}, {0, 2}}, {}});
}

TEST(WorldsTriangulate, SquareRingWithHole) {
  // 4 outer + 4 hole vertices, two bridge copies: n + 2 h - 2 = 8 triangles.
  ExpectExactCover({{{0, 0}, {12, 0}, {12, 10}, {0, 10}}, {{{2, 2}, {2, 8}, {10, 8}, {10, 2}}}}, 8);
}

TEST(WorldsTriangulate, TwoHolesAndCounterClockwiseHole) {
  ExpectExactCover({{{0, 0}, {20, 0}, {20, 10}, {0, 10}},
                    {{{2, 2}, {2, 8}, {8, 8}, {8, 2}}, {{12, 2}, {18, 2}, {18, 8}, {12, 8}}}});
}

TEST(WorldsTriangulate, DegenerateRingsGiveNothing) {
  EXPECT_TRUE(TriangulatePolygon({{}, {}}).empty());
  EXPECT_TRUE(TriangulatePolygon({{{0, 0}, {1, 1}}, {}}).empty());
  EXPECT_TRUE(TriangulatePolygon({{{0, 0}, {1, 0}, {2, 0}}, {}}).empty());
}

// Random star-shaped polygons (radial spikes) with a random small hole at
// the centre: the cover is exact for every one.
RC_GTEST_PROP(WorldsTriangulate, RandomStarPolygonsWithHoleAreCoveredExactly, ()) {
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  Rng rng(seed, Stream::kTest);
  const int n = static_cast<int>(rng.UniformInt(3, 40));
  Polygon2 p;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * (k + rng.Uniform(0.1, 0.9)) / n;
    p.outer.push_back(rng.Uniform(2.0, 10.0) * UnitVector(a));
  }
  // With n >= 8 every edge passes at least 2 cos(0.9 pi / 8) > 1.5 m from
  // the centre, so the hole lies inside.
  if (n >= 8 && rng.Bernoulli(0.5)) {
    const double r = rng.Uniform(0.3, 1.4);
    const int m = static_cast<int>(rng.UniformInt(3, 8));
    std::vector<Vec2> hole;
    for (int k = m - 1; k >= 0; --k) hole.push_back(r * UnitVector(2 * std::numbers::pi * k / m));
    p.holes.push_back(hole);
  }
  const std::vector<Vec2> v = PolygonVertices(p);
  double sum = 0.0;
  for (const auto& t : TriangulatePolygon(p)) {
    RC_ASSERT(TriangleArea(v, t) > 0.0);
    sum += TriangleArea(v, t);
  }
  RC_ASSERT(std::abs(sum - PolygonArea(p)) < 1e-9 * PolygonArea(p));
}

}  // namespace
}  // namespace hallway
