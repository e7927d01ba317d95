// Properties of generated worlds over random specs of every layout kind
// (RapidCheck; seeded by RC_PARAMS in CTest): the truth is valid and is
// exactly the free-space boundary, opening counts match the node kinds,
// regeneration from the written spec is byte-identical, and a rigid motion
// of the spec moves the truth with it (same wall ids).
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "engine/model/model_json.h"
#include "worlds/floorplan.h"
#include "worlds/generate.h"
#include "worlds/layout.h"
#include "worlds/layout_geometry.h"
#include "worlds/spec_json.h"

namespace hallway {
namespace {

constexpr double kTol = 1e-7;

// One spec of every layout kind from one random seed, from the default and
// from the rare ranges (worlds/layout_ranges.h): each property sees twice as
// many specs of each kind as RapidCheck runs cases (100 by default).
std::vector<WorldSpec> SpecsOfEveryKind() {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, std::numeric_limits<std::uint64_t>::max());
  std::vector<WorldSpec> specs;
  for (std::string_view kind : kLayoutKinds) specs.push_back(SampleSpec(kind, seed));
  for (std::string_view kind : kLayoutKinds) specs.push_back(SampleSpec(kind, seed, kRareRanges));
  return specs;
}

// Boundary edges of the free space, directed with free space on the right.
std::vector<Segment2> BoundaryEdges(const FloorPlan& plan) {
  std::vector<Segment2> out;
  auto ring = [&](const std::vector<Vec2>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) out.push_back({r[(i + 1) % r.size()], r[i]});
  };
  for (const Polygon2& region : plan.regions) {
    ring(region.outer);
    for (const auto& h : region.holes) ring(h);
  }
  return out;
}

// Points where segment s meets the circle |p - c| = r (0, 1 or 2).
int CircleCrossings(const Segment2& s, const Vec2& c, double r) {
  const Vec2 d = s.b - s.a, f = s.a - c;
  const double a = d.dot(d), b = 2 * f.dot(d), q = f.dot(f) - r * r;
  const double disc = b * b - 4 * a * q;
  if (disc <= 0) return 0;
  int n = 0;
  for (double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)}) n += t >= 0 && t <= 1;
  return n;
}

bool OnSegment(const Vec2& p, const Segment2& s) { return DistanceToSegment(p, s) <= kTol; }

RC_GTEST_PROP(WorldsLayoutProperty, TruthIsValidAndIsExactlyTheBoundary, ()) {
  for (const WorldSpec& spec : SpecsOfEveryKind()) {
    const World world = GenerateLayout(spec);
    const auto why = ValidatePsm(world.truth);
    RC_ASSERT(!why.has_value());
    for (std::size_t i = 0; i < world.truth.walls.size(); ++i) RC_ASSERT(world.truth.walls[i].id == static_cast<int>(i));
    const std::vector<Segment2> boundary = BoundaryEdges(world.free_space);
    double boundary_length = 0, segment_length = 0;
    for (const Segment2& e : boundary) boundary_length += e.length();
    // Every wall segment lies on the boundary (checked at 9 points along it)
    // and has free space on its right.
    for (const Wall& w : world.truth.walls)
      for (const WallSegment& s : w.segments) {
        segment_length += s.length();
        for (int k = 0; k <= 8; ++k) {
          const Vec2 p = s.first.p + (k / 8.0) * (s.second.p - s.first.p);
          RC_ASSERT(world.free_space.DistanceToBoundary(p) <= kTol);
        }
        const Vec2 inside = s.segment().midpoint() + 1e-3 * s.free_normal();
        const Vec2 outside = s.segment().midpoint() - 1e-3 * s.free_normal();
        RC_ASSERT(world.free_space.Contains(inside));
        RC_ASSERT(!world.free_space.Contains(outside));
      }
    // Every boundary edge belongs to exactly one segment, running its way.
    for (const Segment2& e : boundary) {
      int owners = 0;
      for (const Wall& w : world.truth.walls)
        for (const WallSegment& s : w.segments)
          if (OnSegment(e.a, s.segment()) && OnSegment(e.b, s.segment()) && (e.b - e.a).dot(s.second.p - s.first.p) > 0) ++owners;
      RC_ASSERT(owners == 1);
    }
    RC_ASSERT(std::abs(boundary_length - segment_length) <= 1e-6);
    // The pieces (corridor rectangles, junction polygons) only share edges:
    // the free space's area is the sum of theirs.
    const LayoutGeometry geometry = ComputeLayoutGeometry(spec);
    double pieces_area = 0;
    for (const NodeGeometry& n : geometry.nodes) pieces_area += SignedArea(n.junction);
    for (const auto& c : geometry.corridors) pieces_area += SignedArea({c.begin(), c.end()});
    RC_ASSERT(std::abs(Area(world.free_space) - pieces_area) <= 1e-6);
  }
}

// True when nothing but node i's own corridors comes within r of it: no
// corridor it is not on (a jog's neighbouring stem, the parallel arm of a
// U) and none of its arms ending inside the circle (a stub of a metre).
// The circle's count of openings is about node i alone only then.
bool AloneWithin(const WorldSpec& spec, std::size_t i, double r) {
  const GraphNode& n = spec.graph.nodes[i];
  for (const GraphEdge& e : spec.graph.edges) {
    const Vec2 a = spec.graph.FindNode(e.a)->p, b = spec.graph.FindNode(e.b)->p;
    if (e.a == n.id || e.b == n.id) {
      if (((e.a == n.id ? b : a) - n.p).norm() - e.width < r) return false;
    } else if (DistanceToSegment(n.p, {a, b}) - e.width / 2 < r) {
      return false;
    }
  }
  return true;
}

RC_GTEST_PROP(WorldsLayoutProperty, OpeningCountsMatchTheNodeKinds, ()) {
  for (const WorldSpec& spec : SpecsOfEveryKind()) {
    const World world = GenerateLayout(spec);
    for (std::size_t i = 0; i < spec.graph.nodes.size(); ++i) {
      const GraphNode& n = spec.graph.nodes[i];
      const int expected = n.kind == NodeKind::kPlus ? 4 : n.kind == NodeKind::kT || n.kind == NodeKind::kY ? 3 : n.kind == NodeKind::kL ? 2 : 1;
      RC_ASSERT(static_cast<int>(spec.graph.Neighbours(n.id).size()) == expected);
      const double r = JunctionRadius(spec, i) + 0.25;
      if (!AloneWithin(spec, i, r)) continue;
      RC_ASSERT(CountOpenings(world.free_space, n.p, r) == expected);
      // The truth agrees: the circle crosses two wall segments per opening.
      int crossings = 0;
      for (const Wall& w : world.truth.walls)
        for (const WallSegment& s : w.segments) crossings += CircleCrossings(s.segment(), n.p, r);
      RC_ASSERT(crossings == 2 * expected);
    }
  }
}

RC_GTEST_PROP(WorldsLayoutProperty, RegenerationFromTheWrittenSpecIsByteIdentical, ()) {
  for (const WorldSpec& spec : SpecsOfEveryKind()) {
    const std::string spec_text = DumpJson(ToJson(spec));
    const std::string psm_text = DumpJson(ToJson(GenerateLayout(spec).truth));
    const WorldSpec again = WorldSpecFromJson(JsonReader(Json::parse(spec_text), ""));
    RC_ASSERT(DumpJson(ToJson(again)) == spec_text);
    RC_ASSERT(DumpJson(ToJson(GenerateLayout(again).truth)) == psm_text);
  }
}

// The same line up to the (alpha, d) ~ (alpha +- pi, -d) fold at +-pi/2.
bool SameLine(const Line2& a, const Line2& b, double tol) {
  const double da = a.alpha - b.alpha;
  if (std::abs(da) <= tol) return std::abs(a.d - b.d) <= tol;
  if (std::abs(std::abs(da) - std::numbers::pi) <= tol) return std::abs(a.d + b.d) <= tol;
  return false;
}

RC_GTEST_PROP(WorldsLayoutProperty, RigidMotionMovesTheTruth, ()) {
  const Rigid2 T{*rc::gen::inRange(-100, 100) * 0.37, *rc::gen::inRange(-100, 100) * 0.41,
                 *rc::gen::inRange(-1800, 1800) * std::numbers::pi / 1800.0};  // 0.1 deg steps, right angles included
  for (const WorldSpec& spec : SpecsOfEveryKind()) {
    WorldSpec moved = spec;
    for (GraphNode& n : moved.graph.nodes) n.p = T * n.p;
    const Psm expected = Transform(GenerateLayout(spec).truth, T);
    const Psm actual = GenerateLayout(moved).truth;
    RC_ASSERT(actual.walls.size() == expected.walls.size());
    for (std::size_t i = 0; i < actual.walls.size(); ++i) {
      const Wall& a = actual.walls[i];
      const Wall& e = expected.walls[i];
      RC_ASSERT(a.id == e.id);
      RC_ASSERT(SameLine(a.line, e.line, 1e-6));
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

// Mirroring the spec (y -> -y) mirrors the truth: the same walls and
// segments with the same endpoint types, matched by line (mirroring changes
// the canonical start of the rings, so ids may differ).
RC_GTEST_PROP(WorldsLayoutProperty, MirroringTheSpecMirrorsTheTruth, ()) {
  for (const WorldSpec& spec : SpecsOfEveryKind()) {
    WorldSpec mirrored = spec;
    for (GraphNode& n : mirrored.graph.nodes) n.p.y() = -n.p.y();
    const Psm expected = MirrorY(GenerateLayout(spec).truth);
    const Psm actual = GenerateLayout(mirrored).truth;
    RC_ASSERT(actual.walls.size() == expected.walls.size());
    for (const Wall& e : expected.walls) {
      const Wall* match = nullptr;
      for (const Wall& a : actual.walls)
        if (SameLine(a.line, e.line, 1e-6) && a.segments.size() == e.segments.size() &&
            (a.segments[0].first.p - e.segments[0].first.p).norm() <= 1e-6)
          match = &a;
      RC_ASSERT(match != nullptr);
      for (std::size_t j = 0; j < e.segments.size(); ++j) {
        RC_ASSERT((match->segments[j].second.p - e.segments[j].second.p).norm() <= 1e-6);
        RC_ASSERT(match->segments[j].first.type == e.segments[j].first.type);
        RC_ASSERT(match->segments[j].second.type == e.segments[j].second.type);
      }
    }
  }
}

TEST(WorldsLayout, DefaultWorldsCoverEveryKind) {
  const std::vector<WorldSpec> specs = DefaultWorldSpecs();
  ASSERT_EQ(specs.size(), std::size(kLayoutKinds));
  for (std::size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(specs[i].layout, kLayoutKinds[i]);
    const World w = GenerateLayout(specs[i]);
    EXPECT_FALSE(ValidatePsm(w.truth).has_value());
    for (const GraphEdge& e : specs[i].graph.edges) {
      EXPECT_GE(e.width, 1.8);
      EXPECT_LE(e.width, 3.0);
    }
    EXPECT_GE(specs[i].ceiling_height, 2.4);
    EXPECT_LE(specs[i].ceiling_height, 3.0);
  }
  // The network has about five junctions and at least one loop (a hole).
  const WorldSpec& network = specs.back();
  int junctions = 0;
  for (const GraphNode& n : network.graph.nodes) junctions += n.kind != NodeKind::kDeadEnd;
  EXPECT_GE(junctions, 4);
  EXPECT_LE(junctions, 6);
  EXPECT_FALSE(GenerateLayout(network).free_space.regions[0].holes.empty());
  // The Y's branch angles are not multiples of 90 degrees.
  const WorldSpec& y = specs[4];
  const auto& nodes = y.graph.nodes;
  for (std::size_t k = 1; k < nodes.size(); ++k)
    for (std::size_t m = k + 1; m < nodes.size(); ++m) {
      const Vec2 u = (nodes[k].p - nodes[0].p).normalized(), v = (nodes[m].p - nodes[0].p).normalized();
      const double deg = std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180 / std::numbers::pi;
      EXPECT_GT(std::abs(deg - 90), 2.0);
    }
}

TEST(WorldsLayout, CentrelinesTrimmedToTheMouths) {
  const WorldSpec spec = SampleSpec("T", 3);
  const auto full = Centrelines(spec, false);
  const auto trimmed = Centrelines(spec, true);
  ASSERT_EQ(full.size(), 3u);
  ASSERT_EQ(trimmed.size(), 3u);
  for (std::size_t e = 0; e < 3; ++e) {
    EXPECT_LT(trimmed[e].length(), full[e].length());
    EXPECT_NEAR((trimmed[e].b - full[e].b).norm(), 0.0, 1e-12);  // dead end: mouth at the node
    EXPECT_NEAR(Line2::Through(full[e].a, full[e].b).SignedDistance(trimmed[e].a), 0.0, 1e-9);
  }
}

// Found by the AOS properties (RC seed 2): the union of this network's
// pieces is 1.4e-5 m^2 larger than their sum, which an exact area guard
// refused as a degenerate union.
TEST(WorldsLayout, SampledNetwork59060Generates) {
  const World w = GenerateLayout(SampleSpec("network", 59060));
  EXPECT_NEAR(Area(w.free_space), 235.8308, 1e-3);
  // 18 walls: Boost.Geometry's union moved two vertices of one straight wall
  // across a side opening by 1e-7 m and the truth split it into two walls
  // (19); the exact union of the tiling keeps it one wall of two segments.
  EXPECT_EQ(w.truth.walls.size(), 18u);
}

}  // namespace
}  // namespace hallway
