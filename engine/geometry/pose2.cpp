#include "engine/geometry/pose2.h"

#include <cmath>
#include <numbers>

namespace hallway {

double WrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::fmod(a, kTwoPi);
  if (a <= -std::numbers::pi) a += kTwoPi;
  if (a > std::numbers::pi) a -= kTwoPi;
  return a;
}

Vec2 Pose2::operator*(const Vec2& p_robot) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * p_robot.x() - s * p_robot.y(), y + s * p_robot.x() + c * p_robot.y()};
}

Pose2 Pose2::operator*(const Pose2& T_b_c) const {
  const Vec2 p = (*this) * T_b_c.position();
  return {p.x(), p.y(), WrapAngle(theta + T_b_c.theta)};
}

Pose2 Pose2::Inverse() const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {-(c * x + s * y), -(-s * x + c * y), WrapAngle(-theta)};
}

}  // namespace hallway
