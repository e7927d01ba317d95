#include "engine/aos/region_paths.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/aos/robot_region.h"

namespace hallway {
namespace {

// Directions this close (rad) to a spoke run along it.
constexpr double kSpokeAngle = 1e-9;

double AngleOf(const Vec2& d) { return std::atan2(d.y(), d.x()); }

// Adds the directions, seen from p, of segment a -> b when it ends at p or
// passes through it (within tol).
void AddSpokes(const Vec2& p, const Vec2& a, const Vec2& b, double tol, std::vector<double>& spokes) {
  const bool at_a = (a - p).norm() < tol, at_b = (b - p).norm() < tol;
  if (at_a && at_b) return;
  if (at_a || at_b) {
    spokes.push_back(AngleOf(at_a ? Vec2(b - a) : Vec2(a - b)));
  } else if (DistanceToSegment(p, {a, b}) < tol) {
    spokes.push_back(AngleOf(b - a));
    spokes.push_back(AngleOf(a - b));
  }
}

}  // namespace

RegionPaths::RegionPaths(const AosScene& scene, const std::vector<AosGateway>& gateways) : scene_(scene), gateways_(gateways) {}

int RegionPaths::Sector(const Corner& c, const Vec2& d) const {
  if (!scene_.FreeSector(c.p, d.normalized())) return -1;
  const double a = AngleOf(d);
  for (double s : c.spokes)
    if (std::abs(std::remainder(a - s, 2 * std::numbers::pi)) < kSpokeAngle) return -1;
  // The spokes split the turn into sectors; sector k runs from spoke k - 1
  // to spoke k (sector 0 wraps round from the last spoke).
  const auto k = std::upper_bound(c.spokes.begin(), c.spokes.end(), a) - c.spokes.begin();
  return k == static_cast<std::ptrdiff_t>(c.spokes.size()) ? 0 : static_cast<int>(k);
}

bool RegionPaths::Clear(const Vec2& a, const Vec2& b, const AosGateway* self) const {
  const AosOptions& o = scene_.options();
  for (const AosSegment& s : scene_.segments())
    if (CrossProperly({a, b}, {s.a, s.b}, o.corner_tolerance)) return false;
  for (const AosGateway& c : gateways_)
    if (&c != self && CrossProperly({a, b}, {c.p1, c.FarEnd(o.robot_width)}, o.corner_tolerance)) return false;
  // Nor through a corner on the way (within edge_on_tolerance): touching a
  // corner is not crossing any of the walls and gateways that meet there,
  // so a line through one would slip out of the region (from an end
  // corner of a stub, through the junction's inner corner, on to the next
  // arm's mouth).
  for (const AosSegment& s : scene_.segments())
    for (const Vec2& e : {s.a, s.b})
      if ((e - a).norm() > o.corner_tolerance && (e - b).norm() > o.corner_tolerance && DistanceToSegment(e, {a, b}) < o.edge_on_tolerance)
        return false;
  return true;
}

void RegionPaths::Expand() {
  expanded_ = true;
  const AosOptions& o = scene_.options();
  const double tol = o.corner_tolerance;
  // The corners: wall endpoints in the field, each once.
  for (const AosSegment& s : scene_.segments())
    for (const Vec2& p : {s.a, s.b}) {
      if (!scene_.InField(p)) continue;
      bool known = false;
      for (const Corner& c : corners_) known = known || (c.p - p).norm() < tol;
      if (!known) corners_.push_back({p, {}});
    }
  for (Corner& c : corners_) {
    int walls = 0;
    Vec2 n = Vec2::Zero();
    for (const AosSegment& s : scene_.segments()) {
      const std::size_t before = c.spokes.size();
      AddSpokes(c.p, s.a, s.b, tol, c.spokes);
      if (c.spokes.size() > before) ++walls, n = s.n;
    }
    if (walls == 1) c.spokes.push_back(AngleOf(-n));
    for (const AosGateway& g : gateways_) AddSpokes(c.p, g.p1, g.FarEnd(o.robot_width), tol, c.spokes);
    std::sort(c.spokes.begin(), c.spokes.end());
  }
  // The corners the robot sees, each with the sector it comes in through.
  const Vec2& r = scene_.robot();
  for (int k = 0; k < static_cast<int>(corners_.size()); ++k) {
    if ((corners_[k].p - r).norm() <= tol || !Clear(r, corners_[k].p, nullptr)) continue;
    const int sector = Sector(corners_[k], r - corners_[k].p);
    if (sector >= 0) reached_.push_back({k, sector});
  }
}

std::optional<Vec2> RegionPaths::Reach(const AosGateway& g) {
  const AosOptions& o = scene_.options();
  const Vec2 centre = g.Centre(o.robot_width);
  if (RobotSees(scene_, gateways_, centre, &g)) return g.psi_v;
  if (!expanded_) Expand();
  // Round a corner: the trajectory comes in on the corner's side of the
  // gateway's line, to the point reach_inset before the centre on that
  // side. A corner on the line (one the gateway hangs on) comes in on the
  // robot's side, as its sector decides. The robot's side first: only a
  // gateway no trajectory reaches from there is crossed the other way.
  const Vec2 near = centre - o.reach_inset * g.psi_v, far = centre + o.reach_inset * g.psi_v;
  bool other_side = false;
  for (const State& s : reached_) {
    const Corner& c = corners_[s.corner];
    const bool beyond = (c.p - g.p1).dot(g.psi_v) > o.corner_tolerance;
    const Vec2& q = beyond ? far : near;
    if (Sector(c, q - c.p) != s.sector || !Clear(c.p, q, &g)) continue;
    if (!beyond) return g.psi_v;
    other_side = true;
  }
  if (other_side) return Vec2(-g.psi_v);
  return std::nullopt;
}

}  // namespace hallway
