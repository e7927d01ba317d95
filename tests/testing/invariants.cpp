#include "tests/testing/invariants.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "tests/testing/free_space_reach.h"

namespace hallway::testing {

std::vector<Violation> PsmViolations(const Psm& psm) {
  const auto why = ValidatePsm(psm);
  if (!why) return {};
  return {{"psm-invalid", *why}};
}

namespace {

std::string Describe(const Opportunity& o, std::size_t i) {
  std::ostringstream s;
  s << "opportunities[" << i << "] (" << ToString(o.type) << ", psi " << o.gateway.psi << ", p1 " << o.gateway.p1.transpose();
  if (o.gateway.p2) s << ", p2 " << o.gateway.p2->transpose();
  s << ")";
  return s.str();
}

const Endpoint* EndpointAt(const Psm& psm, const Vec2& p, double tol, std::optional<EndpointType> type = std::nullopt) {
  for (const Wall& w : psm.walls)
    for (const WallSegment& s : w.segments)
      for (const Endpoint* e : {&s.first, &s.second})
        if ((e->p - p).norm() < tol && (!type || e->type == *type)) return e;
  return nullptr;
}

constexpr double kCornerTolerance = 1e-4;  // the AOS corner tolerance: touching at a corner is not crossing
constexpr double kUndeterminedPoint = 0.3;  // m from p1 along an undetermined gateway
constexpr double kWaysDepth = 1.0;          // m beyond the gateways

}  // namespace

bool CrossesAWall(const Psm& psm, const Vec2& p, const Vec2& q) {
  for (const Wall& w : psm.walls)
    for (const WallSegment& s : w.segments)
      if (CrossProperly({p, q}, s.segment(), kCornerTolerance)) return true;
  return false;
}

namespace {

// True when psi_v points away from the side of the gateway through `centre`
// that the robot reaches it from: the robot's own side when it sees the
// centre; otherwise the side of (or the line through) a wall endpoint
// within `radius` that the robot sees and that sees the centre.
bool NearSideIsTheRobots(const Psm& psm, const Vec2& r, const Vec2& centre, const Vec2& psi_v, double radius) {
  constexpr double tol = 1e-6;
  if (!CrossesAWall(psm, r, centre)) return (centre - r).dot(psi_v) >= -tol;
  for (const Wall& w : psm.walls)
    for (const WallSegment& s : w.segments)
      for (const Vec2& e : {s.first.p, s.second.p})
        if ((e - r).norm() <= radius && (centre - e).dot(psi_v) >= -tol && !CrossesAWall(psm, r, e) && !CrossesAWall(psm, e, centre))
          return true;
  return false;
}

}  // namespace

Vec2 GatewayPoint(const Psm& knowledge, const Vec2& r, const Gateway& g) {
  if (g.p2) return 0.5 * (g.p1 + *g.p2);
  const Vec2 along = UnitVector(g.psi + std::numbers::pi / 2);
  const Vec2 c1 = g.p1 + kUndeterminedPoint * along, c2 = g.p1 - kUndeterminedPoint * along;
  return CrossesAWall(knowledge, r, c1) ? c2 : c1;
}

bool WaysSeparatedByAWall(const Psm& knowledge, const Vec2& r, const Gateway& a, const Gateway& b) {
  const Vec2 pa = GatewayPoint(knowledge, r, a) + kWaysDepth * UnitVector(a.psi);
  const Vec2 pb = GatewayPoint(knowledge, r, b) + kWaysDepth * UnitVector(b.psi);
  return CrossesAWall(knowledge, pa, pb);
}

std::vector<Violation> AosInvariantViolations(const Psm& psm, const Pose2& robot, const Aos& aos, const AosOptions& options) {
  std::vector<Violation> out;
  auto fail = [&out](const char* rule, const std::string& m) { out.push_back({rule, m}); };
  const double tol = 1e-6;
  const Vec2 r = robot.position();
  const auto& ops = aos.opportunities;

  // Order and psi.
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const double psi = ops[i].gateway.psi;
    if (!(psi > -std::numbers::pi && psi <= std::numbers::pi)) fail("psi-range", Describe(ops[i], i) + ": psi outside (-pi, pi]");
    // Counter-clockwise; a tie (psi within kAosTieAngle) in type order.
    if (i > 0 && !InStarOrder(ops[i - 1], ops[i]))
      fail("order", Describe(ops[i], i) + ": not counter-clockwise after the previous one (nor a tie in type order)");
  }
  // Paths.
  std::vector<std::vector<std::size_t>> members(std::max(aos.paths, 0));
  for (std::size_t i = 0; i < ops.size(); ++i) {
    if (ops[i].path < 0 || ops[i].path >= aos.paths) {
      fail("path-id", Describe(ops[i], i) + ": path id " + std::to_string(ops[i].path) + " outside 0.." + std::to_string(aos.paths - 1));
      continue;
    }
    members[ops[i].path].push_back(i);
  }
  for (int p = 0; p < aos.paths; ++p) {
    const auto& m = members[p];
    if (m.empty() || m.size() > 2) {
      fail("path-size", "path " + std::to_string(p) + " has " + std::to_string(m.size()) + " opportunities (want 1 or 2)");
      continue;
    }
    if (m.size() == 2) {
      const Opportunity& a = ops[m[0]];
      const Opportunity& b = ops[m[1]];
      if (a.direction == b.direction) fail("path-same-direction", "path " + std::to_string(p) + ": both opportunities lead the same direction");
      if (std::cos(a.gateway.psi - b.gateway.psi) >= 0) fail("path-not-opposite", "path " + std::to_string(p) + ": travel directions not opposite");
      if (a.type == OpportunityType::kUnnavigable && b.type == OpportunityType::kUnnavigable) fail("path-two-unnavigable", "path " + std::to_string(p) + ": two unnavigable");
      for (auto [u, v] : {std::pair{&a, &b}, std::pair{&b, &a}})
        if (u->type == OpportunityType::kUnnavigable && std::abs(std::cos(u->gateway.psi - v->gateway.psi) + 1) > 1e-9)
          fail("unnavigable-not-opposite", "path " + std::to_string(p) + ": unnavigable not exactly opposite its partner");
    } else if (ops[m[0]].type == OpportunityType::kUnnavigable) {
      fail("unnavigable-alone", "path " + std::to_string(p) + ": an unnavigable opportunity alone");
    }
  }

  // No opportunity found twice: two of one type on different paths with
  // travel directions within 3 degrees are one way counted twice (e.g. two
  // exiting gateways into the same corridor, each with its own unnavigable
  // opposite).
  // Parallel gateways at least a robot's width apart are distinct ways
  // (two side branches of one corridor), so "twice" also needs the two
  // gateways within options.robot_width of each other, and no observed wall
  // between the ways beyond them (WaysSeparatedByAWall: two beginnings on
  // either side of a 0.56 m block cut by the edge of what is seen, rare
  // network seed 31165384).
  auto gateway_distance = [](const Gateway& a, const Gateway& b) {
    const Segment2 sa{a.p1, a.p2.value_or(a.p1)}, sb{b.p1, b.p2.value_or(b.p1)};
    return std::min({DistanceToSegment(sa.a, sb), DistanceToSegment(sa.b, sb), DistanceToSegment(sb.a, sa), DistanceToSegment(sb.b, sa)});
  };
  for (std::size_t i = 0; i < ops.size(); ++i)
    for (std::size_t j = i + 1; j < ops.size(); ++j)
      if (ops[i].type == ops[j].type && ops[i].path != ops[j].path &&
          std::abs(std::remainder(ops[i].gateway.psi - ops[j].gateway.psi, 2 * std::numbers::pi)) < 0.05 &&
          gateway_distance(ops[i].gateway, ops[j].gateway) < options.robot_width &&
          !WaysSeparatedByAWall(psm, r, ops[i].gateway, ops[j].gateway))
      {
        std::string all;
        for (std::size_t k = 0; k < ops.size(); ++k) all += "\n  " + Describe(ops[k], k) + " path " + std::to_string(ops[k].path);
        fail("found-twice", Describe(ops[i], i) + " and " + Describe(ops[j], j) + ": the same type and direction on different paths (found twice); robot " +
             std::to_string(r.x()) + "," + std::to_string(r.y()) + all);
      }

  // Geometry and types.
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const Opportunity& o = ops[i];
    const Gateway& g = o.gateway;
    const Vec2 psi_v = UnitVector(g.psi);
    const std::string what = Describe(o, i);
    const bool nav = o.type != OpportunityType::kUnnavigable;
    if (g.p2) {
      const Vec2 along = *g.p2 - g.p1;
      if (along.norm() > tol && std::abs(along.normalized().dot(psi_v)) > 1e-6) fail("psi-not-normal", what + ": psi is not normal to the gateway");
      if (nav && along.norm() < options.robot_width - tol) fail("narrower-than-robot", what + ": narrower than the robot");
    }
    const Vec2 centre = g.p2 ? Vec2(0.5 * (g.p1 + *g.p2)) : g.p1;
    // psi points away from the robot's side: the side the robot stands on
    // when it sees the centre, else the side of a wall corner through
    // which a trajectory bending once reaches it (seed 3: trajectories
    // cross a gateway from the side closer to the robot; beyond an acute
    // tip the robot can stand across the line of a mouth the tip hides).
    if (nav && !NearSideIsTheRobots(psm, r, centre, psi_v, options.field_radius + options.max_gateway_length))
      fail("psi-towards-robot", what + ": psi points towards the robot (the side it reaches the gateway from)");
    const Vec2 far = g.p2 ? *g.p2 : g.p1;
    for (const Wall& w : psm.walls)
      for (const WallSegment& s : w.segments) {
        if (CrossProperly({g.p1, far}, s.segment(), 1e-4)) fail("crosses-wall", what + ": crosses wall " + std::to_string(w.id));
      }
    // Step 6: the robot reaches it through free space (not only in sight:
    // round a corner of a region that is not convex), never behind a wall.
    if (nav && !ReachedThroughFreeSpace(psm, r, centre, options.field_radius + options.max_gateway_length))
      fail("unreachable", what + ": not reached from the robot through free space (behind a wall)");
    switch (o.type) {
      case OpportunityType::kObserved:
      case OpportunityType::kPartiallyObserved: {
        if ((o.type == OpportunityType::kObserved) != g.p2.has_value()) fail("p2-type-mismatch", what + ": p2 presence does not match the type");
        const Endpoint* e = EndpointAt(psm, g.p1, 1e-6);
        if (!e || e->type == EndpointType::kIndefinite) {
          const bool d = EndpointAt(psm, g.p1, 1e-6, EndpointType::kDihedral) || EndpointAt(psm, g.p1, 1e-6, EndpointType::kOccluding);
          if (!d) fail("anchor-not-endpoint", what + ": p1 is not a dihedral or occluding endpoint");
        }
        if ((g.p1 - r).norm() > options.field_radius + tol) fail("anchor-outside-field", what + ": anchor outside the field of interest");
        break;
      }
      case OpportunityType::kPotential:
      case OpportunityType::kBeginning: {
        const bool at1 = EndpointAt(psm, g.p1, 1e-6, EndpointType::kIndefinite) != nullptr;
        const bool at2 = g.p2 && EndpointAt(psm, *g.p2, 1e-6, EndpointType::kIndefinite) != nullptr;
        if (!at1 && !at2) fail("no-indefinite-endpoint", what + ": no indefinite endpoint at either end");
        if (g.p2) {
          // The robot's side is the near one, behind psi (checked above).
          const bool right = Cross(*g.p2 - g.p1, Vec2(-psi_v)) < 0;
          if (right != (o.type == OpportunityType::kPotential))
            fail("wrong-side", what + ": the robot is on the " + (right ? "right (observed)" : "left (unobserved)") + " side");
        }
        break;
      }
      case OpportunityType::kExiting: {
        bool touches = false;
        const Vec2 dir = Perp(psi_v);
        for (const Wall& w : psm.walls)
          for (const WallSegment& s : w.segments)
            if (DistanceToSegment(g.p1, s.segment()) < 1e-6 && std::abs(s.direction().dot(dir)) < 1e-6) touches = true;
        for (std::size_t j = 0; j < ops.size() && !touches; ++j) {
          const Gateway& o2 = ops[j].gateway;
          if (j == i || ops[j].type == OpportunityType::kExiting || ops[j].type == OpportunityType::kUnnavigable) continue;
          const Vec2 along = Perp(UnitVector(o2.psi));
          if (std::abs(along.dot(dir)) > 1e-6) continue;
          if (o2.p2) {
            if (DistanceToSegment(g.p1, {o2.p1, *o2.p2}) < 1e-6) touches = true;
          } else if (std::abs(Cross(along, g.p1 - o2.p1)) < 1e-6) {
            touches = true;  // on the line of an undetermined gateway
          }
        }
        if (!touches) fail("exiting-untouched", what + ": exiting gateway touches no wall segment or gateway perpendicularly");
        if ((g.p1 - r).norm() > options.field_radius + 1e-6) fail("exiting-outside-field", what + ": exiting anchor outside the field");
        break;
      }
      case OpportunityType::kUnnavigable: break;
    }
  }
  if (aos.AtPlace() == (ops.size() == 2 && IsNavigable(ops[0].type) && IsNavigable(ops[1].type) && ops[0].path == ops[1].path))
    fail("at-place-mismatch", "AtPlace disagrees with the opportunities");
  return out;
}

}  // namespace hallway::testing
