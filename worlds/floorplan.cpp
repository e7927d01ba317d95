#include "worlds/floorplan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

// Height of the triangle (prev, p, next) over its longest side: the distance
// of p from the line through its neighbours when p lies between them, and
// about 0 for a spike or slit (the ring runs out to p and back along the
// same line, next on or near prev), where that line is ill-defined.
double FlatCornerHeight(const Vec2& p, const Vec2& prev, const Vec2& next) {
  const double longest = std::max({(p - prev).norm(), (next - p).norm(), (next - prev).norm()});
  if (longest <= 0) return 0.0;
  return std::abs(Cross(next - prev, p - prev)) / longest;
}

// Drops duplicate, collinear and spike vertices until none is left.
void CleanRing(std::vector<Vec2>& ring, const FloorPlanOptions& o) {
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
      const std::size_t n = ring.size();
      const Vec2& prev = ring[(i + n - 1) % n];
      const Vec2& next = ring[(i + 1) % n];
      if ((ring[i] - prev).norm() <= o.duplicate_tolerance || FlatCornerHeight(ring[i], prev, next) <= o.collinear_tolerance) {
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

// The union of pieces that tile the free space: they overlap nowhere and
// every edge two pieces share has the same two vertices, bit for bit (the
// junction polygons and corridor rectangles of ComputeLayoutGeometry). Then
// the boundary is exactly the set of directed edges whose reverse no other
// piece has, chained into rings; nothing is computed, so no rotation of the
// layout can leave a slit or a sliver (Boost.Geometry's union of pieces
// that only share edges kept zero-width slits at some rotations and lost
// area on long chains: issue 11). Rings come out counter-clockwise (outer)
// or clockwise (holes) like the pieces' own edges.
BMultiPolygon TileUnion(const std::vector<std::vector<Vec2>>& pieces) {
  using Key = std::pair<std::pair<double, double>, std::pair<double, double>>;
  auto key = [](const Vec2& a, const Vec2& b) { return Key{{a.x(), a.y()}, {b.x(), b.y()}}; };
  std::map<Key, int> count;  // directed edge -> multiplicity
  for (const auto& piece : pieces)
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const Vec2& a = piece[i];
      const Vec2& b = piece[(i + 1) % piece.size()];
      if (a == b) continue;
      auto twin = count.find(key(b, a));
      if (twin != count.end()) {
        if (--twin->second == 0) count.erase(twin);
      } else {
        ++count[key(a, b)];
      }
    }
  // Outgoing boundary edges by start vertex.
  std::map<std::pair<double, double>, std::vector<Vec2>> out;
  std::size_t n_edges = 0;
  for (const auto& [k, m] : count)
    for (int r = 0; r < m; ++r) {
      out[k.first].push_back({k.second.first, k.second.second});
      ++n_edges;
    }
  std::vector<std::vector<Vec2>> rings;
  while (n_edges > 0) {
    auto start = out.begin();
    while (start->second.empty()) ++start;
    std::vector<Vec2> ring{{start->first.first, start->first.second}};
    Vec2 cur = ring[0], prev_dir = Vec2::Zero();
    for (;;) {
      std::vector<Vec2>& nexts = out[{cur.x(), cur.y()}];
      HALLWAY_CHECK(!nexts.empty()) << "TileUnion: the boundary is not closed at " << cur.transpose();
      // Where rings touch at a vertex, the sharpest left turn keeps each
      // region a simple ring (free space on the left).
      std::size_t pick = 0;
      if (nexts.size() > 1 && prev_dir != Vec2::Zero()) {
        double best = -10;
        for (std::size_t k = 0; k < nexts.size(); ++k) {
          const Vec2 d = nexts[k] - cur;
          const double turn = std::atan2(Cross(prev_dir, d), prev_dir.dot(d));
          if (turn > best) best = turn, pick = k;
        }
      }
      const Vec2 next = nexts[pick];
      nexts.erase(nexts.begin() + static_cast<std::ptrdiff_t>(pick));
      --n_edges;
      prev_dir = next - cur;
      cur = next;
      if (cur == ring[0]) break;
      ring.push_back(cur);
    }
    rings.push_back(std::move(ring));
  }
  // Outer rings (counter-clockwise) and the holes inside them.
  BMultiPolygon multi;
  std::vector<double> outer_area;
  for (const auto& r : rings)
    if (SignedArea(r) > 0) {
      BPolygon poly;
      for (const Vec2& p : r) bg::append(poly.outer(), BPoint(p.x(), p.y()));
      bg::append(poly.outer(), BPoint(r[0].x(), r[0].y()));
      multi.push_back(std::move(poly));
      outer_area.push_back(SignedArea(r));
    }
  for (const auto& r : rings) {
    if (SignedArea(r) > 0) continue;
    // The smallest outer ring that holds the hole's vertices.
    std::size_t best = multi.size();
    for (std::size_t k = 0; k < multi.size(); ++k)
      if (bg::covered_by(BPoint(r[0].x(), r[0].y()), multi[k]) && (best == multi.size() || outer_area[k] < outer_area[best]))
        best = k;
    HALLWAY_CHECK(best < multi.size()) << "TileUnion: a hole lies in no region";
    multi[best].inners().emplace_back();
    for (const Vec2& p : r) bg::append(multi[best].inners().back(), BPoint(p.x(), p.y()));
    bg::append(multi[best].inners().back(), BPoint(r[0].x(), r[0].y()));
  }
  return multi;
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
  if (!options.IsValid(&why)) ThrowInputError("floor plan options", why);
  std::vector<BPolygon> pieces;
  for (const auto& p : polygons)
    if (p.size() >= 3) pieces.push_back(detail::ToBoost(p));
  FloorPlan plan = FromMulti(Union(pieces), options);
  CanonicalOrder(plan, Rigid2{});
  return plan;
}

FloorPlan BuildFloorPlan(const WorldSpec& spec, const LayoutGeometry& geometry, const FloorPlanOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("floor plan options", why);
  std::vector<std::vector<Vec2>> pieces;
  for (const NodeGeometry& node : geometry.nodes)
    if (node.junction.size() >= 3) pieces.push_back(node.junction);
  for (const auto& c : geometry.corridors) pieces.push_back({c.begin(), c.end()});
  const BMultiPolygon multi = TileUnion(pieces);
  FloorPlan plan = FromMulti(multi, options);
  // The canonical frame: origin at node a of edge 0, x along that edge.
  const GraphEdge& e0 = spec.graph.edges.front();
  const Vec2 a = spec.graph.FindNode(e0.a)->p, b = spec.graph.FindNode(e0.b)->p;
  const Vec2 u = (b - a).normalized();
  const Rigid2 T_world_canon{a.x(), a.y(), std::atan2(u.y(), u.x())};
  CanonicalOrder(plan, T_world_canon.Inverse());
  // A guard, not a rule: validated layouts tile the plane without overlap, so
  // the union is a valid multipolygon (simple rings, disjoint regions).
  BMultiPolygon check;
  for (const Polygon2& region : plan.regions) {
    BPolygon poly = detail::ToBoost(region.outer);
    for (const auto& h : region.holes) {
      poly.inners().emplace_back();
      for (const Vec2& p : h) bg::append(poly.inners().back(), BPoint(p.x(), p.y()));
      bg::append(poly.inners().back(), BPoint(h[0].x(), h[0].y()));
    }
    check.push_back(std::move(poly));
  }
  std::string reason;
  if (!bg::is_valid(check, reason)) throw std::logic_error("BuildFloorPlan: the layout pieces overlap (" + reason + ")");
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
