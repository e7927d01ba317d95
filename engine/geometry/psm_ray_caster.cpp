#include "engine/geometry/psm_ray_caster.h"

#include <cmath>

namespace hallway {

PsmRayCaster::PsmRayCaster(const Psm& psm) {
  items_.reserve(psm.SegmentCount());
  for (std::size_t w = 0; w < psm.walls.size(); ++w) {
    const Wall& wall = psm.walls[w];
    for (std::size_t k = 0; k < wall.segments.size(); ++k)
      items_.push_back({static_cast<int>(w), static_cast<int>(k), wall.segments[k].segment()});
  }
}

std::optional<MapRayHit> PsmRayCaster::Cast(const Vec2& origin, const Vec2& dir, double min_t, double max_t) const {
  std::optional<MapRayHit> best;
  double best_t = max_t;
  for (const Item& item : items_) {
    const auto t = RaySegmentHit(origin, dir, item.seg);
    if (!t || *t <= min_t || *t > best_t) continue;
    best_t = *t;
    MapRayHit hit;
    hit.wall = item.wall;
    hit.segment = item.segment;
    hit.t = *t;
    hit.p = origin + *t * dir;
    hit.s = (hit.p - item.seg.a).norm();
    best = hit;
  }
  return best;
}

PixelSurface PsmRayCaster::SurfaceAt(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv) const {
  const Vec3 c = T_world_camera.translation();
  const Vec3 r = T_world_camera.linear() * K.Ray(uv.x(), uv.y());
  const Vec2 c2(c.x(), c.y());
  const Vec2 r2(r.x(), r.y());
  const double horizontal = r2.norm();
  PixelSurface out;
  // The ground is met at lambda_g (in units of r) when the ray descends.
  const double lambda_ground = r.z() < 0.0 ? -c.z() / r.z() : std::numeric_limits<double>::infinity();
  double lambda_wall = std::numeric_limits<double>::infinity();
  int wall = -1;
  if (horizontal > 1e-12) {
    if (const auto hit = Cast(c2, r2, 1e-9, lambda_ground)) {
      lambda_wall = hit->t;
      wall = hit->wall;
    }
  }
  if (wall >= 0) {
    out.kind = PixelSurface::Kind::kWall;
    out.wall = wall;
    out.p_world = c + lambda_wall * r;
  } else if (std::isfinite(lambda_ground)) {
    out.kind = PixelSurface::Kind::kGround;
    out.p_world = c + lambda_ground * r;
    out.p_world.z() = 0.0;
  } else {
    return out;
  }
  out.range = (Vec2(out.p_world.x(), out.p_world.y()) - c2).norm();
  return out;
}

}  // namespace hallway
