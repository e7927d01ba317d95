#include "engine/aos/robot_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/aos/region_paths.h"
#include "engine/aos/similar_gateways.h"

namespace hallway {

bool RobotSees(const AosScene& scene, const std::vector<AosGateway>& gateways, const Vec2& q, const AosGateway* self) {
  const AosOptions& o = scene.options();
  if (scene.SightCrossesWall(q)) return false;
  for (const AosGateway& c : gateways)
    if (&c != self && CrossProperly({scene.robot(), q}, {c.p1, c.FarEnd(o.robot_width)}, o.corner_tolerance)) return false;
  return true;
}

void RemoveCrossingGateways(const AosScene& scene, std::vector<AosGateway>& gateways) {
  const AosOptions& o = scene.options();
  const double nominal = o.robot_width;
  std::vector<char> dead(gateways.size(), 0);
  // A gateway through a wall's opening cuts through a crossing: the wall's
  // corridor runs on through the opening, so the junction's boundary is
  // never inside it.
  const std::vector<Segment2> openings = scene.WallOpenings();
  for (std::size_t i = 0; i < gateways.size(); ++i)
    for (const Segment2& w : openings)
      if (CrossProperly({gateways[i].p1, gateways[i].FarEnd(nominal)}, w, o.corner_tolerance)) {
        dead[i] = 1;
        break;
      }
  std::vector<int> order(gateways.size());
  for (std::size_t i = 0; i < gateways.size(); ++i) order[i] = static_cast<int>(i);
  auto key = [&](int i) { return gateways[i].has_p2 ? gateways[i].length : std::numeric_limits<double>::infinity(); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (dead[order[k]]) continue;
    const AosGateway& a = gateways[order[k]];
    for (std::size_t m = 0; m < k; ++m) {
      if (dead[order[m]]) continue;
      const AosGateway& b = gateways[order[m]];
      if (CrossProperly({a.p1, a.FarEnd(nominal)}, {b.p1, b.FarEnd(nominal)}, o.corner_tolerance)) {
        dead[order[k]] = 1;
        break;
      }
    }
  }
  CompactGateways(gateways, dead);
}

void KeepRobotRegion(const AosScene& scene, std::vector<AosGateway>& gateways) {
  const AosOptions& o = scene.options();
  std::vector<char> dead(gateways.size(), 0);
  RegionPaths paths(scene, gateways);
  for (std::size_t i = 0; i < gateways.size(); ++i) {
    const AosGateway& c = gateways[i];
    const bool edge_on = std::abs(Cross(c.g, scene.robot() - c.p1)) < o.edge_on_tolerance;
    dead[i] = edge_on || !paths.Reaches(c);
  }
  CompactGateways(gateways, dead);
}

void RemoveWaysInSeries(const AosScene& scene, std::vector<AosGateway>& gateways) {
  const AosOptions& o = scene.options();
  std::vector<char> dead(gateways.size(), 0);
  for (std::size_t i = 0; i < gateways.size(); ++i) {
    const AosGateway& u = gateways[i];
    if (u.has_p2) continue;
    const Vec2 from = u.Centre(o.robot_width);
    const double wall = scene.FirstWall(from, u.psi_v);
    for (const AosGateway& d : gateways) {
      if (&d == &u || d.psi_v.dot(u.psi_v) < scene.cos_similar()) continue;
      const auto t = RaySegmentHit(from, u.psi_v, {d.p1, d.FarEnd(o.robot_width)});
      if (t && *t > o.corner_tolerance && *t < wall) {
        dead[i] = 1;
        break;
      }
    }
  }
  CompactGateways(gateways, dead);
}

}  // namespace hallway
