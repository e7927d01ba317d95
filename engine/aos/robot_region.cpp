#include "engine/aos/robot_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "engine/aos/anchored_gateways.h"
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
  // A gateway that ends at one of the opening's ends does not cross it,
  // however nearly it runs along it: straight segments that share an end
  // meet only there (a cut arm's frontier from a stub 1 cm long to the far
  // corner lies 0.25 deg off the opening and ends 1e-6 m from its end, where
  // CrossProperly found a crossing 2e-4 m short of it; rare T seed 19).
  const std::vector<Segment2> openings = scene.WallOpenings();
  auto near = [&](const Vec2& x, const Vec2& y) { return (x - y).squaredNorm() <= o.corner_tolerance * o.corner_tolerance; };
  for (std::size_t i = 0; i < gateways.size(); ++i) {
    const Segment2 c{gateways[i].p1, gateways[i].FarEnd(nominal)};
    for (const Segment2& w : openings) {
      if (near(c.a, w.a) || near(c.a, w.b) || near(c.b, w.a) || near(c.b, w.b)) continue;
      if (CrossProperly(c, w, o.corner_tolerance)) {
        dead[i] = 1;
        break;
      }
    }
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
  std::vector<std::optional<Vec2>> ways(gateways.size());
  RegionPaths paths(scene, gateways);
  for (std::size_t i = 0; i < gateways.size(); ++i) {
    const AosGateway& c = gateways[i];
    // Edge-on: on the gateway's line past its end, seeing along it to the
    // nearer end (not when a wall hides that end: the robot beyond an
    // acute tip, on the line of the mouth the tip hides).
    const Vec2& r = scene.robot();
    const Vec2 far = c.FarEnd(o.robot_width);
    const Vec2& nearer = (c.p1 - r).squaredNorm() <= (far - r).squaredNorm() ? c.p1 : far;
    const bool edge_on = std::abs(Cross(c.g, r - c.p1)) < o.edge_on_tolerance && !scene.SightCrossesWall(nearer);
    if (!edge_on) ways[i] = paths.Reach(c);
    dead[i] = !ways[i].has_value();
  }
  // A gateway that its trajectories cross the other way (they come round a
  // corner on the far side of its line from the robot) travels that way,
  // and is typed from that side.
  for (std::size_t i = 0; i < gateways.size(); ++i)
    if (ways[i] && ways[i]->dot(gateways[i].psi_v) < 0) {
      gateways[i].psi_v = *ways[i];
      TypeGateway(gateways[i]);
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
