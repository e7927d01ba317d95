#include "worlds/floorplan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/core/error.h"
#include "worlds/floorplan_boost.h"

namespace hallway {
namespace {

using detail::BMultiPolygon;
using detail::BPoint;
using detail::BPolygon;
namespace bg = detail::bg;

template <typename Ring>
std::vector<Vec2> FromBoost(const Ring& ring) {
  std::vector<Vec2> out;
  for (const BPoint& p : ring) out.push_back({p.x(), p.y()});
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

double DistanceToLine(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len <= 0) return (p - a).norm();
  return std::abs(Cross(d, p - a)) / len;
}

// Drops duplicate and collinear vertices until none is left.
void CleanRing(std::vector<Vec2>& ring, const FloorPlanOptions& o) {
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
      const std::size_t n = ring.size();
      const Vec2& prev = ring[(i + n - 1) % n];
      const Vec2& next = ring[(i + 1) % n];
      if ((ring[i] - prev).norm() <= o.duplicate_tolerance || DistanceToLine(ring[i], prev, next) <= o.collinear_tolerance) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        --i;
      }
    }
  }
}

bool KeepRing(std::vector<Vec2>& ring, const FloorPlanOptions& o) {
  CleanRing(ring, o);
  return ring.size() >= 3 && std::abs(SignedArea(ring)) >= o.min_ring_area;
}

FloorPlan FromMulti(const BMultiPolygon& multi, const FloorPlanOptions& o) {
  FloorPlan plan;
  for (const BPolygon& poly : multi) {
    Polygon2 region;
    region.outer = FromBoost(poly.outer());
    if (!KeepRing(region.outer, o)) continue;
    if (SignedArea(region.outer) < 0) std::reverse(region.outer.begin(), region.outer.end());
    for (const auto& inner : poly.inners()) {
      std::vector<Vec2> hole = FromBoost(inner);
      if (!KeepRing(hole, o)) continue;
      if (SignedArea(hole) > 0) std::reverse(hole.begin(), hole.end());
      region.holes.push_back(std::move(hole));
    }
    plan.regions.push_back(std::move(region));
  }
  return plan;
}

// Adds the pieces one at a time, in the given order. BuildFloorPlan orders
// them so that each piece shares an edge with what is already there: a
// union of two pieces that only touch at a corner (the corridors on either
// side of a junction corner) is the degenerate case where Boost.Geometry
// 1.74 can drop a piece.
BMultiPolygon Union(const std::vector<BPolygon>& pieces) {
  BMultiPolygon acc;
  for (const BPolygon& p : pieces) {
    BMultiPolygon out;
    bg::union_(acc, p, out);
    acc = std::move(out);
  }
  return acc;
}

// Lexicographic key of a point in the canonical frame, quantised so that
// rounding noise of a rigid motion does not reorder it.
std::pair<long long, long long> Key(const Vec2& p_world, const Rigid2& T_canon_world) {
  const Vec2 q = T_canon_world * p_world;
  return {std::llround(q.x() * 1e6), std::llround(q.y() * 1e6)};
}

std::size_t Canonicalize(std::vector<Vec2>& ring, const Rigid2& T) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < ring.size(); ++i)
    if (Key(ring[i], T) < Key(ring[best], T)) best = i;
  std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(best), ring.end());
  return best;
}

void CanonicalOrder(FloorPlan& plan, const Rigid2& T) {
  for (Polygon2& region : plan.regions) {
    Canonicalize(region.outer, T);
    for (auto& hole : region.holes) Canonicalize(hole, T);
    std::sort(region.holes.begin(), region.holes.end(),
              [&](const std::vector<Vec2>& x, const std::vector<Vec2>& y) { return Key(x[0], T) < Key(y[0], T); });
  }
  std::sort(plan.regions.begin(), plan.regions.end(),
            [&](const Polygon2& x, const Polygon2& y) { return Key(x.outer[0], T) < Key(y.outer[0], T); });
}

}  // namespace

bool FloorPlanOptions::IsValid(std::string* why) const {
  if (collinear_tolerance >= 0 && duplicate_tolerance >= 0 && min_ring_area >= 0) return true;
  if (why) *why = "tolerances must be >= 0";
  return false;
}

double SignedArea(const std::vector<Vec2>& ring) {
  double a = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) a += Cross(ring[i], ring[(i + 1) % ring.size()]);
  return a / 2;
}

double Area(const FloorPlan& plan) {
  double a = 0;
  for (const Polygon2& r : plan.regions) {
    a += SignedArea(r.outer);
    for (const auto& h : r.holes) a += SignedArea(h);  // negative
  }
  return a;
}

std::size_t VertexCount(const FloorPlan& plan) {
  std::size_t n = 0;
  for (const Polygon2& r : plan.regions) {
    n += r.outer.size();
    for (const auto& h : r.holes) n += h.size();
  }
  return n;
}

FloorPlan UnionOfPolygons(const std::vector<std::vector<Vec2>>& polygons, const FloorPlanOptions& options) {
  std::string why;
  HALLWAY_CHECK(options.IsValid(&why)) << why;
  std::vector<BPolygon> pieces;
  for (const auto& p : polygons)
    if (p.size() >= 3) pieces.push_back(detail::ToBoost(p));
  FloorPlan plan = FromMulti(Union(pieces), options);
  CanonicalOrder(plan, Rigid2{});
  return plan;
}

FloorPlan BuildFloorPlan(const WorldSpec& spec, const LayoutGeometry& geometry, const FloorPlanOptions& options) {
  std::string why;
  HALLWAY_CHECK(options.IsValid(&why)) << why;
  // Pieces in breadth-first order over the graph: a junction, then its
  // corridors counter-clockwise, then the junctions at their far ends, ...
  std::vector<BPolygon> pieces;
  const std::size_t n_nodes = geometry.nodes.size();
  std::vector<bool> node_done(n_nodes, false), edge_done(geometry.corridors.size(), false);
  for (std::size_t start = 0; start < n_nodes; ++start) {
    if (node_done[start]) continue;
    std::vector<std::size_t> queue{start};
    node_done[start] = true;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const NodeGeometry& node = geometry.nodes[queue[q]];
      if (node.junction.size() >= 3) pieces.push_back(detail::ToBoost(node.junction));
      for (const ArmGeometry& arm : node.arms) {
        const auto e = static_cast<std::size_t>(arm.edge);
        if (!edge_done[e]) {
          edge_done[e] = true;
          pieces.push_back(detail::ToBoost({geometry.corridors[e].begin(), geometry.corridors[e].end()}));
        }
        const auto other = static_cast<std::size_t>(arm.other);
        if (!node_done[other]) {
          node_done[other] = true;
          queue.push_back(other);
        }
      }
    }
  }
  // The pieces only share edges, so the union's area is the sum of theirs:
  // a cheap guard against a degenerate union that lost a piece (square
  // metres). The union of sampled network 59060 comes out 1.4e-5 m^2 larger
  // than the sum of its 17 pieces (236 m^2), presumably rounding where a
  // sheared junction meets its corridors, hence a relative 1e-6 rather than
  // exact equality.
  double pieces_area = 0;
  for (const BPolygon& p : pieces) pieces_area += bg::area(p);
  const auto lost_area = [&](const BMultiPolygon& m) { return std::abs(bg::area(m) - pieces_area) > 1e-6 * std::max(1.0, pieces_area); };
  BMultiPolygon multi = Union(pieces);
  if (lost_area(multi)) {
    std::reverse(pieces.begin(), pieces.end());
    multi = Union(pieces);
    if (lost_area(multi)) throw std::logic_error("BuildFloorPlan: the union of the layout pieces lost area (Boost.Geometry degenerate case)");
  }
  FloorPlan plan = FromMulti(multi, options);
  // The canonical frame: origin at node a of edge 0, x along that edge.
  const GraphEdge& e0 = spec.graph.edges.front();
  const Vec2 a = spec.graph.FindNode(e0.a)->p, b = spec.graph.FindNode(e0.b)->p;
  const Vec2 u = (b - a).normalized();
  const Rigid2 T_world_canon{a.x(), a.y(), std::atan2(u.y(), u.x())};
  CanonicalOrder(plan, T_world_canon.Inverse());
  return plan;
}

bool FloorPlan::Contains(const Vec2& p) const {
  // Crossing number over every ring; a point on the boundary is inside.
  if (DistanceToBoundary(p) <= 1e-9) return true;
  bool inside = false;
  for (const Polygon2& r : regions) {
    auto ring_crossings = [&](const std::vector<Vec2>& ring) {
      for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2& a = ring[i];
        const Vec2& b = ring[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
          inside = !inside;
      }
    };
    ring_crossings(r.outer);
    for (const auto& h : r.holes) ring_crossings(h);
  }
  return inside;
}

double FloorPlan::DistanceToBoundary(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  auto ring_distance = [&](const std::vector<Vec2>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i)
      best = std::min(best, DistanceToSegment(p, {ring[i], ring[(i + 1) % ring.size()]}));
  };
  for (const Polygon2& r : regions) {
    ring_distance(r.outer);
    for (const auto& h : r.holes) ring_distance(h);
  }
  return best;
}

}  // namespace hallway
