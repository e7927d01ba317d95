#include "engine/geometry/back_projection.h"

#include <cmath>

namespace hallway {

std::optional<Vec2> BackProjectToGround(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv, double min_slope) {
  const Vec3 c = T_world_camera.translation();
  const Vec3 r = T_world_camera.linear() * K.Ray(uv.x(), uv.y());
  const double run = std::hypot(r.x(), r.y());
  if (!(r.z() < 0.0) || -r.z() < min_slope * run || c.z() <= 0.0) return std::nullopt;
  const double lambda = -c.z() / r.z();
  return Vec2(c.x() + lambda * r.x(), c.y() + lambda * r.y());
}

std::optional<Vec3> BackProjectToWall(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv, const Line2& wall) {
  const Vec3 c = T_world_camera.translation();
  const Vec3 r = T_world_camera.linear() * K.Ray(uv.x(), uv.y());
  const Vec2 n = wall.normal();
  const double denom = n.x() * r.x() + n.y() * r.y();
  if (std::abs(denom) < 1e-12) return std::nullopt;
  const double lambda = (wall.d - (n.x() * c.x() + n.y() * c.y())) / denom;
  if (!(lambda > 0.0)) return std::nullopt;
  return c + lambda * r;
}

double RaySlope(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv) {
  const Vec3 r = T_world_camera.linear() * K.Ray(uv.x(), uv.y());
  const double run = std::hypot(r.x(), r.y());
  return run > 0.0 ? r.z() / run : (r.z() < 0 ? -1e300 : 1e300);
}

Vec2 ImageVerticalAt(const PinholeIntrinsics& K, const Isometry3& T_world_camera, const Vec2& uv) {
  // The image of a short vertical step down from the point the pixel sees
  // at unit depth: d(uv) for p -> p - e_z (world), p at depth 1.
  const Eigen::Matrix3d R_camera_world = T_world_camera.linear().transpose();
  const Vec3 p = K.Ray(uv.x(), uv.y());  // camera frame, z = 1
  const Vec3 down = R_camera_world * Vec3(0, 0, -1);
  // Derivative of the projection at p along `down`.
  const double z = p.z();
  const Vec2 d(K.fx * (down.x() * z - p.x() * down.z()) / (z * z), K.fy * (down.y() * z - p.y() * down.z()) / (z * z));
  const double n = d.norm();
  return n > 0 ? Vec2(d / n) : Vec2(0, 1);
}

std::optional<Vec2> ProjectWorld(const PinholeIntrinsics& K, const Isometry3& T_camera_world, const Vec3& p_world) {
  return K.Project(T_camera_world * p_world);
}

}  // namespace hallway
