#pragma once
// Planar geometry on the ground-plane map (the world's z = 0 plane, x-y).
// Units: metres and radians. Angles are counter-clockwise from +x.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hallway {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// Wraps an angle to (-pi, pi].
double WrapAngle(double a);

// The unit vector at angle a.
inline Vec2 UnitVector(double a) { return {std::cos(a), std::sin(a)}; }
// The vector v turned by +90 degrees (counter-clockwise).
inline Vec2 Perp(const Vec2& v) { return {-v.y(), v.x()}; }
// z of the 3-D cross product: > 0 when b is counter-clockwise of a.
inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// A robot pose on the map: position and heading theta (CCW from +x).
// T_world_robot maps robot coordinates (x forward, y left) to the map.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }
  Vec2 heading() const { return UnitVector(theta); }
  // p_world = T_world_robot * p_robot.
  Vec2 operator*(const Vec2& p_robot) const;
  // T_a_c = T_a_b * T_b_c.
  Pose2 operator*(const Pose2& T_b_c) const;
  Pose2 Inverse() const;
};

// A rigid motion of the map, used to move whole worlds (tests of invariance).
using Rigid2 = Pose2;

}  // namespace hallway
