#include "engine/aos/aos_paths.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hallway {

PathCandidates FindPathCandidates(const AosScene& scene, const std::vector<AosGateway>& gateways) {
  const AosOptions& o = scene.options();
  const int n = static_cast<int>(gateways.size());
  const double nominal = o.robot_width;
  PathCandidates out{std::vector<int>(n, 0), std::vector<int>(n, -1)};
  // Points of the bounding box of all gateways.
  std::vector<Vec2> box;
  box.reserve(2 * gateways.size());
  for (const AosGateway& c : gateways) {
    box.push_back(c.p1);
    box.push_back(c.has_p2 ? c.p2 : c.Centre(nominal));
  }
  for (int i = 0; i < n; ++i) {
    const AosGateway& gi = gateways[i];
    const Vec2 ci = gi.Centre(nominal);
    // l_gi: the box's extent along psi_i behind g_i's line.
    double lo = ci.dot(gi.psi_v);
    for (const Vec2& q : box) lo = std::min(lo, q.dot(gi.psi_v));
    const double l = ci.dot(gi.psi_v) - lo;
    if (l <= o.epsilon) continue;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const AosGateway& gj = gateways[j];
      const double cos_d = gi.psi_v.dot(gj.psi_v);
      const double across = (ci - gj.Centre(nominal)).dot(gi.psi_v);
      const double sim = -cos_d * std::max(0.0, across / l);
      if (sim >= o.path_similarity_threshold) {
        ++out.count[i];
        out.only[i] = j;
      }
    }
  }
  return out;
}

int MatchPaths(const PathCandidates& candidates, std::vector<AosGateway>& gateways) {
  int paths = 0;
  for (std::size_t i = 0; i < gateways.size(); ++i) {
    if (gateways[i].path >= 0) continue;
    const int j = candidates.only[i];
    const bool unambiguous = candidates.count[i] == 1 && candidates.count[j] == 1 && candidates.only[j] == static_cast<int>(i);
    if (unambiguous && gateways[j].path < 0) {
      gateways[i].path = gateways[j].path = paths++;
    } else {
      gateways[i].path = paths++;
    }
  }
  return paths;
}

AosGateway UnnavigableOpposite(const AosScene& scene, const AosGateway& lone) {
  const AosOptions& o = scene.options();
  AosGateway u = lone;
  u.type = OpportunityType::kUnnavigable;
  u.psi_v = -lone.psi_v;
  u.has_p2 = false;
  u.length = 0;
  const Vec2 from = lone.Centre(o.robot_width);
  // The first wall within the range a path through the field can reach
  // (across the field and one gateway more), else the range's end: from
  // the lone gateway alone, so the same wherever in its region the robot
  // stands.
  const double range = 2 * o.field_radius + o.max_gateway_length;
  const double t = std::min(scene.FirstWall(from, u.psi_v), range);
  u.p1 = from + t * u.psi_v;
  u.g = Perp(u.psi_v);
  return u;
}

void AddUnnavigableOpposites(const AosScene& scene, int paths, std::vector<AosGateway>& gateways) {
  std::vector<int> members(paths, 0);
  for (const AosGateway& c : gateways) ++members[c.path];
  const std::size_t n = gateways.size();
  for (std::size_t i = 0; i < n; ++i)
    if (members[gateways[i].path] == 1) gateways.push_back(UnnavigableOpposite(scene, gateways[i]));
}

Aos OrderedStar(const std::vector<AosGateway>& gateways) {
  Aos aos;
  std::vector<const AosGateway*> order;
  order.reserve(gateways.size());
  for (const AosGateway& c : gateways) order.push_back(&c);
  auto psi_of = [](const AosGateway* c) { return WrapAngle(std::atan2(c->psi_v.y(), c->psi_v.x())); };
  std::stable_sort(order.begin(), order.end(), [&](const AosGateway* a, const AosGateway* b) {
    const double pa = psi_of(a), pb = psi_of(b);
    if (pa != pb) return pa < pb;
    return static_cast<int>(a->type) < static_cast<int>(b->type);
  });
  OrderTiesByType(order, kAosTieAngle, psi_of, [](const AosGateway* c) { return c->type; });
  // Paths numbered by first appearance in CCW order; the first member is "+".
  std::vector<int> renumber(gateways.size() + 1, -1);
  int paths = 0;
  for (const AosGateway* c : order) {
    Opportunity op;
    int& id = renumber[c->path];
    const bool first = id < 0;
    if (first) id = paths++;
    op.path = id;
    op.direction = first ? PathDirection::kPlus : PathDirection::kMinus;
    op.type = c->type;
    op.gateway.p1 = c->p1;
    if (c->has_p2) op.gateway.p2 = c->p2;
    op.gateway.psi = psi_of(c);
    aos.opportunities.push_back(op);
  }
  aos.paths = paths;
  return aos;
}

}  // namespace hallway
