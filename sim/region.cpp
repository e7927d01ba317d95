#include "sim/region.h"

#include <cmath>
#include <numbers>

#include "engine/core/error.h"
#include "engine/geometry/convex.h"
#include "engine/geometry/vision_cone.h"

namespace hallway {

bool RegionOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(margin) && margin >= 0)) return fail("margin must be finite and >= 0");
  if (arc_points < 2 || arc_points > 1000) return fail("arc_points must be in [2, 1000]");
  if (circle_points < 8 || circle_points > 1000) return fail("circle_points must be in [8, 1000]");
  return true;
}

std::vector<Vec2> ScoringRegion(const PinholeIntrinsics& K, const Isometry3& T_world_camera, double range, const RegionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("region", why);
  const std::vector<Vec2> cone = VisionCone(K, T_world_camera, range, options.arc_points);
  std::vector<Vec2> points;
  for (const Vec2& p : cone) {
    if (options.margin == 0.0) {
      points.push_back(p);
      continue;
    }
    for (int k = 0; k < options.circle_points; ++k)
      points.push_back(p + options.margin * UnitVector(2 * std::numbers::pi * k / options.circle_points));
  }
  return ConvexHull(std::move(points));
}

}  // namespace hallway
