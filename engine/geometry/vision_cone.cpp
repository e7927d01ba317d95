#include "engine/geometry/vision_cone.h"

#include <cmath>

#include "engine/core/error.h"

namespace hallway {

Vec2 ColumnDirection(const PinholeIntrinsics& K, const Isometry3& T_world_camera, double u) {
  const Eigen::Matrix3d& R = T_world_camera.linear();
  const double a = (u - K.cx) / K.fx;
  // The row where this column's ray is level: R.row(2) . (a, b, 1) = 0.
  const double b = std::abs(R(2, 1)) > 1e-9 ? -(R(2, 0) * a + R(2, 2)) / R(2, 1) : 0.0;
  const Vec3 d = R * Vec3(a, b, 1.0);
  return Vec2(d.x(), d.y()).normalized();
}

std::vector<Vec2> VisionCone(const PinholeIntrinsics& K, const Isometry3& T_world_camera, double range, int arc_points) {
  HALLWAY_CHECK(arc_points >= 2) << "VisionCone: arc_points " << arc_points;
  const Vec3 c3 = T_world_camera.translation();
  const Vec2 c(c3.x(), c3.y());
  std::vector<Vec2> cone{c};
  for (int i = 0; i < arc_points; ++i) {
    const double u = K.width * static_cast<double>(i) / (arc_points - 1);
    cone.push_back(c + range * ColumnDirection(K, T_world_camera, u));
  }
  return cone;
}

}  // namespace hallway
