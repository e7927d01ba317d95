#include "engine/aos/anchored_gateways.h"

#include <algorithm>
#include <cmath>

namespace hallway {

std::optional<AosGateway> AnchoredGateway(const AosScene& scene, const GatewayAnchor& a) {
  if (!scene.FreeDirection(a.p, a.d)) return std::nullopt;
  const GatewayRayHit hit = scene.CastGatewayRay(a.p, a.d);
  if (hit.kind == GatewayRayHit::Kind::kBlocked) return std::nullopt;
  // Past the end along the wall line, the seed's rule: p2 is the other end
  // of an opening of the same wall. (Anything else cuts slanted through a
  // junction; past an indefinite end the wall may simply go on.)
  if (a.along_line && (hit.kind != GatewayRayHit::Kind::kValid || hit.same_line_wall != a.wall)) return std::nullopt;
  AosGateway c;
  c.p1 = a.p;
  c.g = a.d;
  c.has_p2 = hit.kind == GatewayRayHit::Kind::kValid;
  if (c.has_p2) {
    c.p2 = a.p + hit.t * a.d;
    c.length = hit.t;
    if (scene.TooNarrow(c.length)) return std::nullopt;
  }
  c.anchor_type = a.type;
  c.anchor = a.p;
  c.full_knowledge = a.type != EndpointType::kIndefinite;
  c.across = !a.along_line;
  // The observed side of a gateway at an indefinite end: where the segment
  // lies (a gateway across the wall's end) or the wall's free side (a
  // gateway past its end).
  if (!c.full_knowledge) c.observed_normal = a.along_line ? a.n_wall : a.e;
  c.psi_v = TravelDirection(c, scene.robot(), scene.options().robot_width);
  return c;
}

std::vector<AosGateway> FrontierGateways(const AosScene& scene) {
  const AosOptions& o = scene.options();
  struct End {
    Vec2 p, e;  // the endpoint, and the direction along its segment away from it
    Vec2 n;     // its segment's normal into free space
    int wall;
  };
  std::vector<End> ends;
  for (const AosSegment& s : scene.segments()) {
    if (s.ta == EndpointType::kIndefinite) ends.push_back({s.a, s.u, s.n, s.wall});
    if (s.tb == EndpointType::kIndefinite) ends.push_back({s.b, -s.u, s.n, s.wall});
  }
  std::vector<AosGateway> out;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const End& a = ends[i];
    const bool a_in = scene.InField(a.p);
    for (std::size_t j = i + 1; j < ends.size(); ++j) {
      const End& b = ends[j];
      if (a.wall == b.wall) continue;  // the same wall: the opening rule of step 2
      if (!a_in && !scene.InField(b.p)) continue;
      const Vec2 ab = b.p - a.p;
      const double len = ab.norm();
      if (scene.TooNarrow(len) || len > o.max_gateway_length) continue;
      const Vec2 d = ab / len;
      // Both walls on one side, at least one clearly (the other may run
      // on along the frontier's line: an arm perpendicular to the cut one
      // has its wall along the cut arm's mouth): that side is observed.
      // Or, when the walls leave on either side of it, both walls' free
      // sides face one side of it, clearly: the mouth of an unseen arm in
      // a wall line that bends outwards at the arm (a Y whose two other
      // arms are 20 deg off straight: the cut arm's two corners, now
      // indefinite, lie on the two walls, and the farther wall runs on
      // 7.6 deg off the frontier's line, beyond it; rare Y seeds 214884570
      // and 215613). At the end of the wall beyond the line the frontier
      // then leaves behind that wall's line, past its end: where the wall
      // was not seen, not behind it, so only the other end must leave into
      // a free sector.
      const double side_a = Cross(d, a.e), side_b = Cross(d, b.e);
      double side = std::abs(side_a) > std::abs(side_b) ? side_a : side_b;
      bool a_free = scene.FreeDirection(a.p, d), b_free = scene.FreeDirection(b.p, -d);
      if (side_a * side_b < 0) {
        const double face_a = a.n.dot(Perp(d)), face_b = b.n.dot(Perp(d));
        if (face_a * face_b <= 0 || std::min(std::abs(face_a), std::abs(face_b)) < o.frontier_min_side) continue;
        side = face_a;
        (side_a * side < 0 ? a_free : b_free) = true;  // the wall beyond the line
      }
      if (std::abs(side) < o.frontier_min_side) continue;
      if (!a_free || !b_free) continue;
      // Nothing in between: the first wall the ray meets is b's end.
      const GatewayRayHit hit = scene.CastGatewayRay(a.p, d);
      if (hit.kind != GatewayRayHit::Kind::kValid || std::abs(hit.t - len) > o.corner_tolerance) continue;
      const bool observed_left = side > 0;
      // Nothing of full knowledge on the unobserved side: a dihedral or
      // occluding endpoint in the field beyond the line, within its span,
      // says that side is observed there (a frontier from the near wall's
      // end of a T, across the junction, to the far wall's end, with the
      // stem's seen corners beyond it; at a plus, the far wall's two ends
      // with the fourth corner 5 cm beyond: the main job's T-3 frames 97 -
      // 139 and network-29 frames 257 - 278).
      const Vec2 unobserved = observed_left ? Vec2(-Perp(d)) : Perp(d);
      const auto seen_beyond = [&](const Vec2& q, EndpointType type) {
        if (type == EndpointType::kIndefinite || !scene.InField(q)) return false;
        const double along = (q - a.p).dot(d), off = (q - a.p).dot(unobserved);
        return along > 0 && along < len && off > o.corner_tolerance;
      };
      if (std::any_of(scene.segments().begin(), scene.segments().end(),
                      [&](const AosSegment& s) { return seen_beyond(s.a, s.ta) || seen_beyond(s.b, s.tb); }))
        continue;
      AosGateway c;
      // Observed on the right of p1 -> p2 (right of d is -Perp(d)).
      c.p1 = observed_left ? b.p : a.p;
      c.p2 = observed_left ? a.p : b.p;
      c.g = observed_left ? Vec2(-d) : d;
      c.has_p2 = true;
      c.length = len;
      c.full_knowledge = false;
      c.across = false;
      c.anchor_type = EndpointType::kIndefinite;
      c.anchor = c.p1;
      c.observed_normal = -Perp(c.g);
      c.psi_v = TravelDirection(c, scene.robot(), o.robot_width);
      out.push_back(c);
    }
  }
  return out;
}

void TypeGateway(AosGateway& c) {
  if (c.full_knowledge) {
    c.type = c.has_p2 ? OpportunityType::kObserved : OpportunityType::kPartiallyObserved;
    return;
  }
  // The robot's side is the near side, behind the travel direction (the
  // side its trajectories come from, step 6).
  const bool robot_observed = c.psi_v.dot(c.observed_normal) < 0;
  c.type = robot_observed ? OpportunityType::kPotential : OpportunityType::kBeginning;
  // Right of p1 -> p2 is -Perp(g); swap the ends when observed is on the left.
  if (c.has_p2 && (-Perp(c.g)).dot(c.observed_normal) < 0) {
    std::swap(c.p1, c.p2);
    c.g = -c.g;
  }
}

std::vector<AosGateway> AnchoredGateways(const AosScene& scene) {
  std::vector<AosGateway> out;
  out.reserve(4 * scene.segments().size());
  for (const AosSegment& s : scene.segments()) {
    for (int end = 0; end < 2; ++end) {
      const Vec2& p = end == 0 ? s.a : s.b;
      if (!scene.InField(p)) continue;
      const EndpointType type = end == 0 ? s.ta : s.tb;
      const Vec2 e = end == 0 ? s.u : Vec2(-s.u);  // along the segment, away from p
      // Of the four directions, e runs along the segment and -n behind the
      // wall: only n (across the free space) and -e (past the end) remain.
      if (auto c = AnchoredGateway(scene, {p, type, s.n, e, s.n, /*along_line=*/false, s.wall})) out.push_back(*c);
      // Past the end along the wall line: the seed's gateway across an
      // opening at an occluding end, and the frontier at an indefinite
      // one. At a dihedral corner the other wall's perpendicular covers
      // it when the walls are perpendicular; when they are not it would
      // cut through the junction (a skew branch, unequal widths).
      if (type != EndpointType::kDihedral)
        if (auto c = AnchoredGateway(scene, {p, type, -e, e, s.n, /*along_line=*/true, s.wall})) out.push_back(*c);
    }
  }
  for (const AosGateway& f : FrontierGateways(scene)) out.push_back(f);
  for (AosGateway& c : out) TypeGateway(c);
  return out;
}

}  // namespace hallway
