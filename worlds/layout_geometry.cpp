#include "worlds/layout_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include "engine/core/error.h"
#include "worlds/floorplan_boost.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

constexpr double kPi = std::numbers::pi;

std::string Num(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}
std::string Deg(double rad) { return Num(rad * 180.0 / kPi) + " deg"; }
std::string NodePath(std::size_t i) { return "graph.nodes[" + std::to_string(i) + "]"; }
std::string EdgePath(std::size_t e) { return "graph.edges[" + std::to_string(e) + "]"; }

// Angle of u, in [0, 2 pi).
double Heading(const Vec2& u) {
  double a = std::atan2(u.y(), u.x());
  return a < 0 ? a + 2 * kPi : a;
}

struct Graph {
  std::vector<std::size_t> a, b;  // edge -> node indices
  std::vector<std::vector<ArmGeometry>> arms;  // node -> arms, counter-clockwise
};

// Structural checks (ids, references, numbers) and the arms of every node.
Graph IndexGraph(const LayoutGraph& graph, const LayoutOptions& options) {
  Graph g;
  if (graph.nodes.size() > static_cast<std::size_t>(options.max_nodes))
    ThrowInputError("graph.nodes", "at most " + std::to_string(options.max_nodes) + " nodes (got " + std::to_string(graph.nodes.size()) + ")");
  if (graph.edges.size() > static_cast<std::size_t>(options.max_edges))
    ThrowInputError("graph.edges", "at most " + std::to_string(options.max_edges) + " edges (got " + std::to_string(graph.edges.size()) + ")");
  std::unordered_map<int, std::size_t> by_id;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const GraphNode& n = graph.nodes[i];
    if (!by_id.emplace(n.id, i).second) ThrowInputError(NodePath(i) + ".id", "duplicate node id " + std::to_string(n.id));
    if (!std::isfinite(n.p.x())) ThrowInputError(NodePath(i) + ".x", "must be finite");
    if (!std::isfinite(n.p.y())) ThrowInputError(NodePath(i) + ".y", "must be finite");
    for (int k = 0; k < 2; ++k)
      if (std::abs(n.p[k]) > options.max_coordinate)
        ThrowInputError(NodePath(i) + (k == 0 ? ".x" : ".y"),
                        "must be within +-" + Num(options.max_coordinate) + " m (got " + Num(n.p[k]) + ")");
  }
  if (graph.edges.empty()) ThrowInputError("graph.edges", "a layout needs at least one edge");
  g.arms.resize(graph.nodes.size());
  double total_length = 0.0;
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const GraphEdge& edge = graph.edges[e];
    auto ia = by_id.find(edge.a), ib = by_id.find(edge.b);
    if (ia == by_id.end()) ThrowInputError(EdgePath(e) + ".a", "no node with id " + std::to_string(edge.a));
    if (ib == by_id.end()) ThrowInputError(EdgePath(e) + ".b", "no node with id " + std::to_string(edge.b));
    if (edge.a == edge.b) ThrowInputError(EdgePath(e), "joins node " + std::to_string(edge.a) + " to itself");
    if (!std::isfinite(edge.width)) ThrowInputError(EdgePath(e) + ".width", "must be finite");
    if (!(edge.width > 0)) ThrowInputError(EdgePath(e) + ".width", "must be > 0 (got " + Num(edge.width) + ")");
    if (edge.width < options.min_width)
      ThrowInputError(EdgePath(e) + ".width", "must be >= " + Num(options.min_width) + " m (got " + Num(edge.width) + ")");
    if (edge.width > options.max_size)
      ThrowInputError(EdgePath(e) + ".width", "must be <= " + Num(options.max_size) + " m (got " + Num(edge.width) + ")");
    for (std::size_t f = 0; f < e; ++f) {
      const GraphEdge& o = graph.edges[f];
      if ((o.a == edge.a && o.b == edge.b) || (o.a == edge.b && o.b == edge.a))
        ThrowInputError(EdgePath(e), "duplicates " + EdgePath(f) + " (both join nodes " + std::to_string(edge.a) + " and " +
                                         std::to_string(edge.b) + ")");
    }
    const Vec2 d = graph.nodes[ib->second].p - graph.nodes[ia->second].p;
    const double length = d.norm();
    total_length += length;
    if (total_length > options.max_total_length)
      ThrowInputError(EdgePath(e), "the corridors up to this edge are " + FormatNumber(total_length) + " m long; a layout may have at most " +
                                       FormatNumber(options.max_total_length) + " m of corridor");
    if (!(length > options.min_corridor_length))
      ThrowInputError(EdgePath(e), "its nodes are " + Num(length) + " m apart (must be > " + Num(options.min_corridor_length) + " m)");
    g.a.push_back(ia->second);
    g.b.push_back(ib->second);
    const Vec2 u = d / length;
    g.arms[ia->second].push_back({static_cast<int>(e), static_cast<int>(ib->second), u, edge.width / 2});
    g.arms[ib->second].push_back({static_cast<int>(e), static_cast<int>(ia->second), -u, edge.width / 2});
  }
  for (auto& arms : g.arms)
    std::sort(arms.begin(), arms.end(), [](const ArmGeometry& x, const ArmGeometry& y) { return Heading(x.u) < Heading(y.u); });
  return g;
}

// Gap from arm k to the next arm counter-clockwise, in (0, 2 pi].
double Gap(const std::vector<ArmGeometry>& arms, std::size_t k) {
  const std::size_t n = arms.size();
  if (n == 1) return 2 * kPi;
  double g = Heading(arms[(k + 1) % n].u) - Heading(arms[k].u);
  if (k + 1 == n) g += 2 * kPi;
  return g;
}

// Deviation from straight of the angle between two arms, in [0, pi].
double StraightDeviation(const Vec2& u, const Vec2& v) { return kPi - std::atan2(std::abs(Cross(u, v)), u.dot(v)); }

NodeKind KindOfArms(const LayoutGraph& graph, const std::vector<ArmGeometry>& arms, std::size_t i, const LayoutOptions& o) {
  const std::string where = NodePath(i);
  const std::size_t n = arms.size();
  if (n == 0) ThrowInputError(where, "not joined by any edge (a node needs 1 to 4 edges)");
  if (n > 4) ThrowInputError(where, "has " + std::to_string(n) + " edges (a node has at most 4)");
  auto other_id = [&](std::size_t k) { return std::to_string(graph.nodes[static_cast<std::size_t>(arms[k].other)].id); };
  for (std::size_t k = 0; k < n && n > 1; ++k) {
    const double gap = Gap(arms, k);
    if (gap < o.min_branch_angle - o.angle_tolerance)
      ThrowInputError(where, "the edges to nodes " + other_id(k) + " and " + other_id((k + 1) % n) + " overlap (branch angle " +
                                 Deg(gap) + "; at least " + Deg(o.min_branch_angle) + " allowed)");
  }
  int collinear = 0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t m = k + 1; m < n; ++m) {
      const double dev = StraightDeviation(arms[k].u, arms[m].u);
      if (dev <= o.collinear_tolerance) {
        ++collinear;
      } else if (dev < o.min_turn - o.angle_tolerance) {
        ThrowInputError(where, "the edges to nodes " + other_id(k) + " and " + other_id(m) + " are nearly collinear (" + Deg(dev) +
                                   " from straight; make them straight or turn by at least " + Deg(o.min_turn) + ")");
      }
    }
  switch (n) {
    case 1: return NodeKind::kDeadEnd;
    case 2:
      if (collinear > 0) ThrowInputError(where, "two collinear edges make no junction (join them into one edge)");
      return NodeKind::kL;
    case 3: return collinear > 0 ? NodeKind::kT : NodeKind::kY;
    default: return NodeKind::kPlus;
  }
}

std::string KindReason(NodeKind kind) {
  switch (kind) {
    case NodeKind::kDeadEnd: return "degree 1 is a deadend";
    case NodeKind::kL: return "degree 2, not collinear, is an L";
    case NodeKind::kT: return "degree 3 with a collinear pair is a T";
    case NodeKind::kY: return "degree 3 with no collinear pair is a Y";
    case NodeKind::kPlus: return "degree 4 is a plus";
  }
  return "";
}

// Where line p1 + s d1 meets line p2 + t d2 (not parallel).
Vec2 Meet(const Vec2& p1, const Vec2& d1, const Vec2& p2, const Vec2& d2) {
  const double s = Cross(p2 - p1, d2) / Cross(d1, d2);
  return p1 + s * d1;
}

// Mouths of the arms and the junction polygon of one node (arms sorted).
void BuildJunction(const Vec2& p, NodeGeometry& node, const LayoutOptions& o) {
  std::vector<ArmGeometry>& arms = node.arms;
  const std::size_t n = arms.size();
  for (ArmGeometry& a : arms) a.mouth = 0.0;
  std::vector<std::vector<Vec2>> gap_vertex(n);
  if (n >= 2) {
    for (std::size_t k = 0; k < n; ++k) {
      ArmGeometry& ai = arms[k];
      ArmGeometry& aj = arms[(k + 1) % n];
      if (std::abs(Gap(arms, k) - kPi) <= o.collinear_tolerance) continue;  // straight through: no corner
      // The gap is bounded by the left wall of arm k and the right wall of arm k+1.
      const Vec2 c = Meet(p + ai.half_width * Perp(ai.u), ai.u, p - aj.half_width * Perp(aj.u), aj.u);
      gap_vertex[k].push_back(c);
      ai.mouth = std::max(ai.mouth, (c - p).dot(ai.u));
      aj.mouth = std::max(aj.mouth, (c - p).dot(aj.u));
    }
  }
  for (ArmGeometry& a : arms) {
    a.mouth_right = p + a.mouth * a.u - a.half_width * Perp(a.u);
    a.mouth_left = p + a.mouth * a.u + a.half_width * Perp(a.u);
  }
  // A gap corner at an arm's mouth (a right angle, whatever the rotation) is
  // that mouth's corner: the junction polygon and the corridor rectangle
  // must share it bit for bit. Computed twice (Meet, and node + mouth u +-
  // h Perp(u)) the two differ by rounding, and the union of pieces whose
  // shared edge ends 1e-16 m apart keeps a zero-width slit between them
  // (issue 11: an L rotated 2.5 degrees came out as two regions).
  const double snap = o.vertex_snap_tolerance;
  for (std::size_t k = 0; k < n && n >= 2; ++k)
    for (const Vec2& c : gap_vertex[k]) {
      if ((arms[k].mouth_left - c).norm() <= snap) arms[k].mouth_left = c;
      if ((arms[(k + 1) % n].mouth_right - c).norm() <= snap) arms[(k + 1) % n].mouth_right = c;
    }
  node.junction.clear();
  if (n < 2) return;
  auto push = [&](const Vec2& q) {
    if (node.junction.empty() || (node.junction.back() - q).norm() > snap) node.junction.push_back(q);
  };
  for (std::size_t k = 0; k < n; ++k) {
    push(arms[k].mouth_right);
    push(arms[k].mouth_left);
    for (const Vec2& c : gap_vertex[k]) push(c);
  }
  while (node.junction.size() > 1 && (node.junction.back() - node.junction.front()).norm() <= snap) node.junction.pop_back();
}

// True when an edge whose mouths meet (no corridor left between them, a
// jog) joins a node of `p` to a node of `q`.
bool JoinedAtMouths(const Graph& g, const LayoutGeometry& geo, const std::vector<std::size_t>& p, const std::vector<std::size_t>& q,
                    const LayoutOptions& o) {
  for (std::size_t e = 0; e < g.a.size(); ++e) {
    if (geo.trimmed_centrelines[e].length() > o.length_tolerance) continue;
    for (std::size_t i : p)
      for (std::size_t j : q)
        if ((g.a[e] == i && g.b[e] == j) || (g.a[e] == j && g.b[e] == i)) return true;
  }
  return false;
}

void CheckSeparation(const LayoutGraph& graph, const Graph& g, const LayoutGeometry& geo, const LayoutOptions& o) {
  using detail::BPolygon;
  struct Piece {
    std::string name;
    std::vector<std::size_t> nodes;
    BPolygon poly;
    detail::bg::model::box<detail::BPoint> box;
  };
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < geo.nodes.size(); ++i)
    if (geo.nodes[i].junction.size() >= 3)
      pieces.push_back({"the junction at " + NodePath(i), {i}, detail::ToBoost(geo.nodes[i].junction)});
  for (std::size_t e = 0; e < geo.corridors.size(); ++e)
    pieces.push_back({EdgePath(e), {g.a[e], g.b[e]},
                      detail::ToBoost({geo.corridors[e].begin(), geo.corridors[e].end()})});
  (void)graph;
  for (Piece& p : pieces) detail::bg::envelope(p.poly, p.box);
  auto far_apart = [&](const Piece& p, const Piece& q) {  // boxes further apart than the wall thickness
    const double gap_x = std::max(q.box.min_corner().x() - p.box.max_corner().x(), p.box.min_corner().x() - q.box.max_corner().x());
    const double gap_y = std::max(q.box.min_corner().y() - p.box.max_corner().y(), p.box.min_corner().y() - q.box.max_corner().y());
    return gap_x >= o.min_wall_thickness || gap_y >= o.min_wall_thickness;
  };
  for (std::size_t x = 0; x < pieces.size(); ++x)
    for (std::size_t y = 0; y < x; ++y) {
      bool shared = false;
      for (std::size_t a : pieces[x].nodes)
        for (std::size_t b : pieces[y].nodes) shared = shared || a == b;
      if (shared || far_apart(pieces[x], pieces[y])) continue;
      // The pieces of two junctions whose mouths meet (a jog) touch at that
      // mouth and its corners; they must not overlap.
      if (JoinedAtMouths(g, geo, pieces[x].nodes, pieces[y].nodes, o)) {
        std::vector<BPolygon> overlap;
        detail::bg::intersection(pieces[x].poly, pieces[y].poly, overlap);
        double area = 0;
        for (const BPolygon& q : overlap) area += detail::bg::area(q);
        if (area > o.length_tolerance)
          ThrowInputError(pieces[x].name.rfind("the junction", 0) == 0 ? NodePath(pieces[x].nodes[0]) : pieces[x].name,
                          "overlaps " + pieces[y].name + " (junctions whose mouths meet may touch, not overlap)");
        continue;
      }
      const double dist = detail::bg::distance(pieces[x].poly, pieces[y].poly);
      if (dist < o.min_wall_thickness) {
        // Name the later piece: edges come after junctions, so an edge is named first.
        const Piece& p = pieces[x];
        const Piece& q = pieces[y];
        const std::string what = dist <= 0 ? "crosses " : "comes within " + Num(dist) + " m of ";
        ThrowInputError(p.name.rfind("the junction", 0) == 0 ? NodePath(p.nodes[0]) : p.name,
                        what + q.name + " where no junction is declared (pieces that share no node must be " +
                            Num(o.min_wall_thickness) + " m apart)");
      }
    }
}

}  // namespace

bool LayoutOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(min_branch_angle > 0 && min_branch_angle < kPi)) return fail("min_branch_angle must be in (0, pi)");
  if (!(collinear_tolerance >= 0 && collinear_tolerance < min_turn)) return fail("collinear_tolerance must be in [0, min_turn)");
  if (!(min_turn < kPi / 2)) return fail("min_turn must be < pi/2");
  if (!(min_corridor_length > 0)) return fail("min_corridor_length must be > 0");
  if (!(min_wall_thickness >= 0)) return fail("min_wall_thickness must be >= 0");
  if (!(max_size > 0)) return fail("max_size must be > 0");
  if (!(min_width > 0 && min_width < max_size)) return fail("min_width must be in (0, max_size)");
  if (!(max_coordinate > 0)) return fail("max_coordinate must be > 0");
  if (!(min_ceiling_height > 0 && min_ceiling_height < max_size)) return fail("min_ceiling_height must be in (0, max_size)");
  if (max_nodes < 2 || max_edges < 1) return fail("max_nodes must be >= 2 and max_edges >= 1");
  if (!(max_total_length > 0)) return fail("max_total_length must be > 0");
  if (!(angle_tolerance >= 0 && angle_tolerance < min_turn)) return fail("angle_tolerance must be in [0, min_turn)");
  if (!(length_tolerance >= 0 && length_tolerance < min_corridor_length)) return fail("length_tolerance must be in [0, min_corridor_length)");
  if (!(vertex_snap_tolerance >= 0 && vertex_snap_tolerance < min_wall_thickness)) return fail("vertex_snap_tolerance must be in [0, min_wall_thickness)");
  return true;
}

NodeKind InferNodeKind(const LayoutGraph& graph, std::size_t node_index, const LayoutOptions& options) {
  const Graph g = IndexGraph(graph, options);
  return KindOfArms(graph, g.arms.at(node_index), node_index, options);
}

LayoutGeometry ComputeLayoutGeometry(const WorldSpec& spec, const LayoutOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("layout options", why);
  if (!std::isfinite(spec.ceiling_height)) ThrowInputError("ceiling_height", "must be finite");
  if (!(spec.ceiling_height > 0)) ThrowInputError("ceiling_height", "must be > 0 (got " + Num(spec.ceiling_height) + ")");
  if (spec.ceiling_height < options.min_ceiling_height)
    ThrowInputError("ceiling_height", "must be >= " + Num(options.min_ceiling_height) + " m (got " + Num(spec.ceiling_height) + ")");
  if (spec.ceiling_height > options.max_size)
    ThrowInputError("ceiling_height", "must be <= " + Num(options.max_size) + " m (got " + Num(spec.ceiling_height) + ")");
  if (!(spec.materials.richness >= 0 && spec.materials.richness <= 1))
    ThrowInputError("materials.richness", "must be in [0, 1] (got " + Num(spec.materials.richness) + ")");

  const LayoutGraph& graph = spec.graph;
  Graph g = IndexGraph(graph, options);
  LayoutGeometry geo;
  geo.nodes.resize(graph.nodes.size());
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    NodeGeometry& node = geo.nodes[i];
    node.arms = g.arms[i];
    node.kind = KindOfArms(graph, node.arms, i, options);
    if (node.kind != graph.nodes[i].kind)
      ThrowInputError(NodePath(i) + ".kind", std::string("\"") + ToString(graph.nodes[i].kind) + "\" contradicts its edges (" +
                                                 KindReason(node.kind) + ")");
    BuildJunction(graph.nodes[i].p, node, options);
  }

  // Layout kinds other than network name one junction and its dead ends.
  std::size_t junctions = 0, deadends = 0;
  for (const NodeGeometry& n : geo.nodes) (n.kind == NodeKind::kDeadEnd ? deadends : junctions)++;
  const std::string& layout = spec.layout;
  auto need = [&](bool ok, const std::string& what) {
    if (!ok) ThrowInputError("layout", Quoted(layout) + " needs " + what + " (the graph has " + std::to_string(junctions) +
                                           " junctions and " + std::to_string(deadends) + " dead ends)");
  };
  if (layout == "corridor" || layout == "deadend") {
    need(junctions == 0 && graph.edges.size() == 1, "one edge between two dead ends");
  } else if (layout == "L" || layout == "T" || layout == "plus" || layout == "Y") {
    std::size_t of_kind = 0;
    for (const NodeGeometry& n : geo.nodes) of_kind += ToString(n.kind) == layout ? 1 : 0;
    need(junctions == 1 && of_kind == 1, "exactly one " + layout + " junction and dead ends");
  } else if (layout != "network") {
    std::string known;
    for (std::string_view k : kLayoutKinds) known += (known.empty() ? "" : ", ") + std::string(k);
    ThrowInputError("layout", "must be one of " + known + " to be generated from its graph (got " + Quoted(layout) + ")");
  }

  geo.corridors.resize(graph.edges.size());
  geo.trimmed_centrelines.resize(graph.edges.size());
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const ArmGeometry* at_a = nullptr;
    const ArmGeometry* at_b = nullptr;
    for (const ArmGeometry& a : geo.nodes[g.a[e]].arms)
      if (a.edge == static_cast<int>(e)) at_a = &a;
    for (const ArmGeometry& a : geo.nodes[g.b[e]].arms)
      if (a.edge == static_cast<int>(e)) at_b = &a;
    HALLWAY_CHECK(at_a && at_b) << "edge " << e << " lost its arms";
    const double length = (graph.nodes[g.b[e]].p - graph.nodes[g.a[e]].p).norm();
    const double left = length - at_a->mouth - at_b->mouth;
    // Two junctions' mouths may meet (a jog); a junction and a dead end keep
    // a stub of corridor between them.
    const bool two_junctions = geo.nodes[g.a[e]].kind != NodeKind::kDeadEnd && geo.nodes[g.b[e]].kind != NodeKind::kDeadEnd;
    const double remain = two_junctions ? 0.0 : options.min_corridor_length;
    if (left < remain - options.length_tolerance)
      ThrowInputError(EdgePath(e), "too short for its junctions (" + Num(length) + " m long; the junctions at its ends take " +
                                       Num(at_a->mouth) + " m and " + Num(at_b->mouth) + " m, and at least " + Num(remain) +
                                       " m must remain" + (two_junctions ? ": the mouths may meet, not overlap)" : ")"));
    geo.corridors[e] = {at_a->mouth_right, at_b->mouth_left, at_b->mouth_right, at_a->mouth_left};
    const Vec2 pa = graph.nodes[g.a[e]].p, pb = graph.nodes[g.b[e]].p;
    geo.trimmed_centrelines[e] = {pa + at_a->mouth * at_a->u, pb + at_b->mouth * at_b->u};
  }
  CheckSeparation(graph, g, geo, options);
  return geo;
}

}  // namespace hallway
