#include "tests/property/aos_expected.h"

#include "tests/testing/aos_checks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

namespace hallway::aos_testing {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNoMouth = 1e300;

double Angle(const Vec2& v) { return std::atan2(v.y(), v.x()); }

// Eq. 6 on gateways given as (a, b, psi) segments.
struct G {
  Vec2 a, b;
  Vec2 psi;
  Vec2 c() const { return 0.5 * (a + b); }
};

double Similarity(const std::vector<G>& gs, std::size_t i, std::size_t j) {
  double lo = gs[i].c().dot(gs[i].psi);
  for (const G& g : gs) lo = std::min({lo, g.a.dot(gs[i].psi), g.b.dot(gs[i].psi)});
  const double l = gs[i].c().dot(gs[i].psi) - lo;
  if (l <= 0) return 0;
  return -gs[i].psi.dot(gs[j].psi) * std::max(0.0, (gs[i].c() - gs[j].c()).dot(gs[i].psi) / l);
}

void Finish(ExpectedStar& s, int groups) {
  std::vector<int> members(groups, 0);
  for (const auto& o : s.ops) ++members[o.group];
  const std::size_t n = s.ops.size();
  for (std::size_t i = 0; i < n; ++i)
    if (members[s.ops[i].group] == 1) s.ops.push_back({WrapAngle(s.ops[i].psi + kPi), OpportunityType::kUnnavigable, s.ops[i].group});
  std::stable_sort(s.ops.begin(), s.ops.end(), [](const ExpectedOpportunity& a, const ExpectedOpportunity& b) {
    if (std::abs(a.psi - b.psi) > kAosTieAngle) return a.psi < b.psi;
    return a.type && b.type && static_cast<int>(*a.type) < static_cast<int>(*b.type);
  });
  s.at_place = !(s.ops.size() == 2 && s.ops[0].group == s.ops[1].group && s.ops[0].type != OpportunityType::kUnnavigable &&
                 s.ops[1].type != OpportunityType::kUnnavigable);
}

}  // namespace

std::vector<Arm> Arms(const LayoutGraph& graph, int node_index) {
  const GraphNode& node = graph.nodes[node_index];
  std::vector<Arm> arms;
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const GraphEdge& edge = graph.edges[e];
    int other = -1;
    if (edge.a == node.id) other = edge.b;
    else if (edge.b == node.id) other = edge.a;
    else continue;
    int oi = 0;
    for (std::size_t k = 0; k < graph.nodes.size(); ++k)
      if (graph.nodes[k].id == other) oi = static_cast<int>(k);
    arms.push_back({(graph.nodes[oi].p - node.p).normalized(), edge.width / 2, -kNoMouth, static_cast<int>(e), oi});
  }
  std::sort(arms.begin(), arms.end(), [](const Arm& a, const Arm& b) { return Angle(a.u) < Angle(b.u); });
  const std::size_t n = arms.size();
  if (n >= 2)
    for (std::size_t k = 0; k < n; ++k) {
      Arm& ai = arms[k];
      Arm& aj = arms[(k + 1) % n];
      if (std::abs(Cross(ai.u, aj.u)) < 1e-9 && ai.u.dot(aj.u) < 0) continue;  // straight through
      // The left wall of arm k meets the right wall of arm k+1.
      const Vec2 pi = ai.h * Perp(ai.u), pj = -aj.h * Perp(aj.u);
      const double s = Cross(pj - pi, aj.u) / Cross(ai.u, aj.u);
      const Vec2 c = pi + s * ai.u;  // relative to the node
      ai.mouth = std::max(ai.mouth, c.dot(ai.u));
      aj.mouth = std::max(aj.mouth, c.dot(aj.u));
    }
  // The mouth is the farther corner, which lies behind the node for an arm
  // wider than its neighbours; an arm without corners (straight through,
  // a dead end) has its mouth at the node.
  for (Arm& a : arms)
    if (a.mouth == -kNoMouth) a.mouth = 0.0;
  return arms;
}

std::vector<Vec2> JunctionPolygon(const LayoutGraph& graph, int node_index) {
  const std::vector<Arm> arms = Arms(graph, node_index);
  const Vec2 p = graph.nodes[node_index].p;
  const std::size_t n = arms.size();
  std::vector<Vec2> poly;
  for (std::size_t k = 0; k < n; ++k) {
    const Arm& a = arms[k];
    poly.push_back(p + a.mouth * a.u - a.h * Perp(a.u));
    poly.push_back(p + a.mouth * a.u + a.h * Perp(a.u));
    const Arm& b = arms[(k + 1) % n];
    if (n >= 2 && !(std::abs(Cross(a.u, b.u)) < 1e-9 && a.u.dot(b.u) < 0)) {
      const Vec2 pi = a.h * Perp(a.u), pj = -b.h * Perp(b.u);
      poly.push_back(p + pi + Cross(pj - pi, b.u) / Cross(a.u, b.u) * a.u);
    }
  }
  return poly;
}

bool IsSimple(const std::vector<Vec2>& poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (CrossProperly({poly[i], poly[(i + 1) % n]}, {poly[j], poly[(j + 1) % n]}, 1e-9)) return false;
    }
  return true;
}

bool Inside(const std::vector<Vec2>& poly, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) in = !in;
  }
  return in;
}

double DistanceToBoundary(const std::vector<Vec2>& poly, const Vec2& p) {
  double d = 1e18;
  for (std::size_t i = 0; i < poly.size(); ++i) d = std::min(d, DistanceToSegment(p, {poly[i], poly[(i + 1) % poly.size()]}));
  return d;
}

std::optional<ExpectedStar> ExpectedJunctionStar(const LayoutGraph& graph, int node_index, const AosOptions& options) {
  const GraphNode& node = graph.nodes[node_index];
  if (node.kind == NodeKind::kDeadEnd) return std::nullopt;
  const std::vector<Arm> arms = Arms(graph, node_index);
  const int n = static_cast<int>(arms.size());
  ExpectedStar s;
  const std::vector<Vec2> polygon = JunctionPolygon(graph, node_index);
  // A tip between two arms beyond a wider arm's mouth line folds the
  // polygon over itself; its centroid can then lie in the wall (rare
  // ranges: two narrow arms far apart off a wide one). No region to check.
  if (!IsSimple(polygon)) return std::nullopt;
  s.at = testing::PolygonCentroid(polygon);
  // The centroid of a polygon that is not convex can lie outside it (rare
  // networks: a stub's junction beside a block, the centroid in the block's
  // corner). No point well inside to check at.
  if (!Inside(polygon, s.at)) return std::nullopt;
  s.what = std::string(ToString(node.kind)) + " junction at node " + std::to_string(node.id);
  // Every mouth well away, and every mouth corner inside the field.
  for (const Arm& a : arms) {
    const Vec2 m = node.p + a.mouth * a.u;
    if ((m - s.at).dot(a.u) < 0.2) return std::nullopt;
    for (const Vec2& q : {Vec2(m - a.h * Perp(a.u)), Vec2(m + a.h * Perp(a.u))})
      if ((q - s.at).norm() > options.field_radius - kFieldMargin) return std::nullopt;
  }
  // Pairs by eq. 6 on the graph's mouths; for plus and T that is the kind's
  // rule (opposite arms; the through pair), which is checked too.
  std::vector<int> group(n, -1);
  int groups = 0;
  std::vector<G> gs;
  for (const Arm& a : arms) gs.push_back({node.p + a.mouth * a.u - a.h * Perp(a.u), node.p + a.mouth * a.u + a.h * Perp(a.u), a.u});
  std::vector<std::vector<int>> cand(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      const double sim = Similarity(gs, i, j);
      if (std::abs(sim - options.path_similarity_threshold) < kSimilarityMargin) return std::nullopt;
      if (sim >= options.path_similarity_threshold) cand[i].push_back(j);
    }
  for (int i = 0; i < n; ++i)
    if (group[i] < 0 && cand[i].size() == 1 && cand[cand[i][0]].size() == 1 && cand[cand[i][0]][0] == i)
      group[i] = group[cand[i][0]] = groups++;
  auto paired = [&](int i, int j) { return group[i] >= 0 && group[i] == group[j]; };
  if (node.kind == NodeKind::kPlus && n == 4 && !(paired(0, 2) && paired(1, 3))) s.what += " (eq. 6 does not pair opposite arms)";
  if (node.kind == NodeKind::kT)
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (arms[i].u.dot(arms[j].u) < -1 + 1e-9 && !paired(i, j)) s.what += " (eq. 6 does not pair the through corridor)";
  for (int i = 0; i < n; ++i) {
    if (group[i] < 0) group[i] = groups++;
    s.ops.push_back({Angle(arms[i].u), OpportunityType::kObserved, group[i]});
  }
  Finish(s, groups);
  return s;
}

std::optional<ExpectedStar> ExpectedDeadEndStar(const LayoutGraph& graph, int node_index, const AosOptions& options) {
  const GraphNode& node = graph.nodes[node_index];
  if (node.kind != NodeKind::kDeadEnd) return std::nullopt;
  const std::vector<Arm> arms = Arms(graph, node_index);
  if (arms.size() != 1) return std::nullopt;
  const Arm& a = arms[0];
  ExpectedStar s;
  s.at = node.p + a.h * a.u;
  s.what = "dead end at node " + std::to_string(node.id);
  const GraphNode& far = graph.nodes[a.other];
  const double length = (far.p - node.p).norm();
  // The structure at the far end: a junction mouth, or another end wall.
  double far_mouth = 0;
  if (far.kind != NodeKind::kDeadEnd)
    for (const Arm& b : Arms(graph, a.other))
      if (b.edge == a.edge) far_mouth = b.mouth;
  const double along = length - far_mouth - a.h;
  // A stub shorter than its half width beyond the far junction's mouth puts
  // the point inside that junction, whose star it sees (rare ranges: stubs
  // of a metre, 4 m wide).
  if (along < 0.2) return std::nullopt;
  // A stub wider than the junction's other arms has its mouth behind that
  // junction's node: the junction lies inside the stub, and from the dead
  // end the robot sees the other arms' mouths (rare networks: a 3.97 m stub
  // 2.5 m long off a Y of 1.1 - 1.2 m arms).
  if (far.kind != NodeKind::kDeadEnd && far_mouth < 0) return std::nullopt;
  const double corner = std::hypot(along, a.h);
  std::optional<OpportunityType> back;
  if (far.kind != NodeKind::kDeadEnd && corner < options.field_radius - kFieldMargin) back = OpportunityType::kObserved;
  // Exiting where the field's circle crosses the side walls, unless an end
  // wall closes the space beyond within robot_width (a pocket, step 7).
  else if (along > std::sqrt(options.field_radius * options.field_radius - a.h * a.h) + options.robot_width + kFieldMargin)
    back = OpportunityType::kExiting;
  else return std::nullopt;
  s.ops.push_back({Angle(a.u), back, 0});
  Finish(s, 1);
  return s;
}

std::optional<ExpectedStar> ExpectedCorridorStar(const LayoutGraph& graph, int edge_index, const AosOptions& options) {
  const GraphEdge& e = graph.edges[edge_index];
  int ia = -1, ib = -1;
  for (std::size_t k = 0; k < graph.nodes.size(); ++k) {
    if (graph.nodes[k].id == e.a) ia = static_cast<int>(k);
    if (graph.nodes[k].id == e.b) ib = static_cast<int>(k);
  }
  if (ia < 0 || ib < 0) return std::nullopt;
  // Where the plain stretch begins: past the arm's mouth and past every
  // corner of the junction's region (a tip between two narrow arms can lie
  // beyond a much wider arm's mouth line, inside that arm: rare Y seeds
  // 21893493733 and 86737435, a 4.5 m arm beside two 1 m arms, whose tip
  // splits the way back into two exits).
  auto mouth = [&](int node, int other) {
    if (graph.nodes[node].kind == NodeKind::kDeadEnd) return 0.0;
    for (const Arm& a : Arms(graph, node))
      if (a.edge == edge_index && a.other == other) {
        double far = a.mouth;
        for (const Vec2& q : JunctionPolygon(graph, node)) far = std::max(far, (q - graph.nodes[node].p).dot(a.u));
        return far;
      }
    return 0.0;
  };
  const Vec2 pa = graph.nodes[ia].p, pb = graph.nodes[ib].p;
  const Vec2 u = (pb - pa).normalized();
  const double s0 = mouth(ia, ib), s1 = (pb - pa).norm() - mouth(ib, ia);
  if (s1 - s0 < 2 * options.field_radius + 2.0) return std::nullopt;
  ExpectedStar s;
  s.at = pa + 0.5 * (s0 + s1) * u;
  s.what = "middle of edge " + std::to_string(edge_index);
  s.ops.push_back({Angle(u), OpportunityType::kExiting, 0});
  s.ops.push_back({Angle(-u), OpportunityType::kExiting, 0});
  Finish(s, 1);
  return s;
}

std::string CompareStar(const Aos& aos, const ExpectedStar& expected) {
  std::ostringstream why;
  const auto& got = aos.opportunities;
  if (got.size() != expected.ops.size()) {
    why << expected.what << ": " << got.size() << " opportunities, expected " << expected.ops.size() << " (got " << Signature(aos) << ")";
    return why.str();
  }
  // Align by psi (a tie of psi keeps the type order of both sides).
  const std::size_t n = got.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ExpectedOpportunity& e = expected.ops[i];
    const Opportunity& o = got[i];
    if (std::abs(std::remainder(o.gateway.psi - e.psi, 2 * kPi)) > 1e-6)
      why << expected.what << ": opportunity " << i << " psi " << o.gateway.psi << ", expected " << e.psi << "; ";
    if (e.type && o.type != *e.type)
      why << expected.what << ": opportunity " << i << " is " << ToString(o.type) << ", expected " << ToString(*e.type) << "; ";
    if (!e.type && o.type != OpportunityType::kObserved && o.type != OpportunityType::kExiting)
      why << expected.what << ": opportunity " << i << " is " << ToString(o.type) << ", expected observed or exiting; ";
    for (std::size_t j = i + 1; j < n; ++j)
      if ((o.path == got[j].path) != (e.group == expected.ops[j].group))
        why << expected.what << ": opportunities " << i << " and " << j << (o.path == got[j].path ? " share" : " do not share")
            << " a path; ";
  }
  if (aos.AtPlace() != expected.at_place) why << expected.what << ": at_place " << aos.AtPlace() << "; ";
  if (!why.str().empty()) why << "(got " << Signature(aos) << ")";
  return why.str();
}

std::string Signature(const Aos& aos) {
  std::ostringstream s;
  s << "[";
  for (std::size_t i = 0; i < aos.opportunities.size(); ++i) {
    const Opportunity& o = aos.opportunities[i];
    s << (i ? " " : "") << ToString(o.type) << "@" << o.gateway.psi << "/" << o.path << ToString(o.direction);
  }
  s << "] paths " << aos.paths;
  return s.str();
}

}  // namespace hallway::aos_testing
