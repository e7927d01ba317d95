#include "worlds/truth.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace hallway {
namespace {

struct WallGroup {
  Vec2 dir;     // unit direction of its segments (free space on the right)
  Line2 line;   // through its first segment
  std::vector<WallSegment> segments;
};

EndpointType CornerType(const Vec2& prev, const Vec2& at, const Vec2& next) {
  // Rings are walked with free space on the right: a right turn is a corner
  // of the free space where two walls face each other (dihedral); a left
  // turn is a protruding corner where a wall ends and the free space
  // continues past it (occluding: seen from the wall's side, its end stands
  // against what lies behind it).
  return Cross(at - prev, next - at) < 0 ? EndpointType::kDihedral : EndpointType::kOccluding;
}

}  // namespace

bool TruthOptions::IsValid(std::string* why) const {
  if (collinear_angle >= 0 && collinear_offset >= 0 && collinear_angle < 0.5) return true;
  if (why) *why = "collinear_angle must be in [0, 0.5) and collinear_offset >= 0";
  return false;
}

Psm DerivePsm(const FloorPlan& free_space, const TruthOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("truth options", why);
  std::vector<WallGroup> groups;
  const double cos_tol = std::cos(options.collinear_angle);
  auto add_ring = [&](const std::vector<Vec2>& stored) {
    const std::size_t n = stored.size();
    if (n < 3) return;
    // Stored rings have free space on the left; walk them backwards from
    // their first vertex so it is on the right.
    std::vector<Vec2> w(n);
    for (std::size_t k = 0; k < n; ++k) w[k] = stored[(n - k) % n];
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& a = w[k];
      const Vec2& b = w[(k + 1) % n];
      const Vec2 dir = (b - a).normalized();
      WallSegment seg{{a, CornerType(w[(k + n - 1) % n], a, b)}, {b, CornerType(a, b, w[(k + 2) % n])}};
      WallGroup* group = nullptr;
      for (WallGroup& g : groups)
        if (g.dir.dot(dir) >= cos_tol && std::abs(g.line.SignedDistance(a)) <= options.collinear_offset &&
            std::abs(g.line.SignedDistance(b)) <= options.collinear_offset) {
          group = &g;
          break;
        }
      if (!group) {
        groups.push_back({dir, Line2::Through(a, b), {}});
        group = &groups.back();
      }
      group->segments.push_back(seg);
    }
  };
  for (const Polygon2& region : free_space.regions) {
    add_ring(region.outer);
    for (const auto& hole : region.holes) add_ring(hole);
  }
  Psm psm;
  for (WallGroup& g : groups) {
    // Sort along the wall and merge pieces that touch end to end.
    std::sort(g.segments.begin(), g.segments.end(),
              [&](const WallSegment& x, const WallSegment& y) { return g.dir.dot(x.first.p) < g.dir.dot(y.first.p); });
    std::vector<WallSegment> merged;
    for (const WallSegment& s : g.segments) {
      if (!merged.empty() && g.dir.dot(s.first.p - merged.back().second.p) <= options.collinear_offset) {
        merged.back().second = s.second;
      } else {
        merged.push_back(s);
      }
    }
    psm.walls.push_back(MakeWall(static_cast<int>(psm.walls.size()), std::move(merged)));
  }
  return psm;
}

}  // namespace hallway
