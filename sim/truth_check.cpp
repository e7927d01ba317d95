#include "sim/truth_check.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "engine/geometry/pose2.h"

namespace hallway {
namespace {

bool Near(const Vec2& a, const Vec2& b, double tolerance) { return (a - b).norm() <= tolerance; }

// Opportunity k of `a` against opportunity (k + rotation) mod n of `b`:
// the reason they differ, or "" when they agree.
std::string Differs(const Aos& a, const Aos& b, std::size_t rotation, double tolerance) {
  const std::size_t n = a.opportunities.size();
  std::map<int, std::pair<int, bool>> path_of;  // a's path -> (b's path, directions flipped)
  std::map<int, int> path_back;                 // b's path -> a's path
  for (std::size_t k = 0; k < n; ++k) {
    const Opportunity& x = a.opportunities[k];
    const Opportunity& y = b.opportunities[(k + rotation) % n];
    const std::string which = "opportunity " + std::to_string(k) + " ";
    if (x.type != y.type) return which + "is " + ToString(x.type) + ", not " + ToString(y.type);
    if (std::abs(WrapAngle(x.gateway.psi - y.gateway.psi)) > tolerance) return which + "has another direction psi";
    if (!Near(x.gateway.p1, y.gateway.p1, tolerance)) return which + "has another gateway end p1";
    if (x.gateway.p2.has_value() != y.gateway.p2.has_value() || (x.gateway.p2 && !Near(*x.gateway.p2, *y.gateway.p2, tolerance)))
      return which + "has another gateway end p2";
    const bool flipped = x.direction != y.direction;
    const auto [it, fresh] = path_of.try_emplace(x.path, y.path, flipped);
    const auto [back, fresh_back] = path_back.try_emplace(y.path, x.path);
    if (it->second != std::make_pair(y.path, flipped) || back->second != x.path) return which + "is on another path";
  }
  return "";
}

}  // namespace

bool SameAos(const Aos& a, const Aos& b, double tolerance) {
  if (a.opportunities.size() != b.opportunities.size() || a.paths != b.paths) return false;
  if (a.opportunities.empty()) return true;
  for (std::size_t r = 0; r < b.opportunities.size(); ++r)
    if (Differs(a, b, r, tolerance).empty()) return true;
  return false;
}

std::optional<std::string> AosContradiction(const FrameTruth& truth, const Pose2& T_world_robot, const AosOptions& options) {
  const Aos star = ExtractAos(truth.psm, T_world_robot, options);
  if (SameAos(star, truth.aos)) return std::nullopt;
  const std::size_t n = star.opportunities.size(), m = truth.aos.opportunities.size();
  if (n != m) return "the PSM gives " + std::to_string(n) + " opportunities there, the file's aos " + std::to_string(m);
  if (star.paths != truth.aos.paths) return "the PSM gives " + std::to_string(star.paths) + " paths there, the file's aos " + std::to_string(truth.aos.paths);
  return "in the PSM's star, " + Differs(star, truth.aos, 0, kSameAosTolerance);
}

std::string ContentDigest(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace hallway
