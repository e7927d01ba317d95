#include "engine/aos/aos_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hallway {

AosScene::AosScene(const Psm& psm, const Pose2& robot, const AosOptions& options)
    : o_(options), r_(robot.position()), heading_(robot.theta), caster_(psm) {
  // Every segment: a gateway ray is decided by the first wall it meets,
  // however far (a closed world leaves no ray undetermined).
  segs_.reserve(psm.SegmentCount());
  int wall_index = 0;
  for (const Wall& w : psm.walls) {
    ++wall_index;
    for (const WallSegment& s : w.segments) {
      const double len = s.length();
      if (!(len > 0)) continue;
      const Vec2 u = (s.second.p - s.first.p) / len;
      segs_.push_back({s.first.p, s.second.p, u, -Perp(u), len, s.first.type, s.second.type, wall_index});
    }
  }
  cos_perp_ = std::sin(o_.perpendicular_tolerance);  // |cos| of the angle to a perpendicular wall
  cos_along_ = std::cos(o_.perpendicular_tolerance);  // a direction this close to a wall's runs along it
  cos_similar_ = std::cos(o_.similar_gateway_angle);
}

bool AosScene::FreeDirection(const Vec2& p, const Vec2& d) const { return LeavesIntoFreeSpace(p, d, cos_along_); }

bool AosScene::FreeSector(const Vec2& p, const Vec2& d) const { return LeavesIntoFreeSpace(p, d, 1.0); }

bool AosScene::LeavesIntoFreeSpace(const Vec2& p, const Vec2& d, double cos_along) const {
  const double tol = o_.corner_tolerance;
  int count = 0;
  double best_delta = 10.0;
  bool best_free = false;
  Vec2 single_n = Vec2::Zero();
  for (const AosSegment& s : segs_) {
    for (int end = 0; end < 2; ++end) {
      const Vec2& q = end == 0 ? s.a : s.b;
      if (std::abs(q.x() - p.x()) > tol || std::abs(q.y() - p.y()) > tol) continue;
      const Vec2 e = end == 0 ? s.u : Vec2(-s.u);
      if (e.dot(d) > cos_along) return false;  // runs along this segment (within the tolerance)
      ++count;
      single_n = s.n;
      // CCW angle from e to d in (0, 2 pi); the smallest names the sector.
      double delta = std::atan2(Cross(e, d), e.dot(d));
      if (delta <= 0) delta += 2.0 * std::numbers::pi;
      if (delta < best_delta) {
        best_delta = delta;
        best_free = Cross(e, s.n) > 0;  // free space turns CCW off e
      }
    }
  }
  if (count <= 1) return count == 1 && d.dot(single_n) > -1e-9;
  return best_free;
}

GatewayRayHit AosScene::CastGatewayRay(const Vec2& p, const Vec2& d) const {
  using Kind = GatewayRayHit::Kind;
  const double tol = o_.corner_tolerance;
  GatewayRayHit best;
  best.t = std::numeric_limits<double>::infinity();
  auto offer = [&](double t, bool valid, int same_line_wall) {
    if (t < best.t - tol) {
      best.t = t;
      best.kind = valid ? Kind::kValid : Kind::kBlocked;
      best.same_line_wall = same_line_wall;
    } else if (t <= best.t + tol) {
      if (valid && best.kind == Kind::kBlocked) {
        best.kind = Kind::kValid;
        best.t = std::min(best.t, t);
      }
      if (same_line_wall >= 0) best.same_line_wall = same_line_wall;
    }
  };
  for (const AosSegment& s : segs_) {
    const Vec2 w = s.a - p;
    const Vec2 e = s.b - s.a;
    // Distances of the segment's ends from the ray's line (d is a unit
    // vector). An end within tol of the line is met there, whatever the
    // angle: a wall nearly collinear with the ray (the mouth of an arm
    // that continues an adjacent arm's wall) would otherwise be crossed a
    // millimetre short of its end, and read as an oblique wall in the way.
    const double off_a = Cross(d, w), off_b = Cross(d, s.b - p);
    const bool on_a = std::abs(off_a) <= tol, on_b = std::abs(off_b) <= tol;
    if (on_a && on_b) {
      // Collinear: only a segment ahead matters (its nearer end).
      const double ta = w.dot(d), tb = (s.b - p).dot(d);
      const double lo = std::min(ta, tb), hi = std::max(ta, tb);
      if (hi <= tol) continue;                          // behind, or ends at p
      if (lo <= tol) return {Kind::kBlocked, 0.0, -1};  // p inside a wall
      offer(lo, true, s.wall);
      continue;
    }
    if (on_a || on_b) {
      const double t_end = (on_a ? w : Vec2(s.b - p)).dot(d);
      if (t_end > tol) offer(t_end, true, -1);
      continue;
    }
    const double den = Cross(d, e);
    if (std::abs(den) < 1e-12 * s.len) continue;  // parallel, off the line
    const double t = Cross(w, e) / den;
    if (t <= tol || t > best.t + tol) continue;
    const double u = Cross(w, d) / den;  // along the segment, 0..1
    const double ul = u * s.len;
    if (ul < -tol || ul > s.len + tol) continue;
    const bool at_end = ul < tol || ul > s.len - tol;
    const bool perpendicular = std::abs(d.dot(s.u)) < cos_perp_;
    offer(t, at_end || perpendicular, -1);
  }
  if (best.kind == Kind::kValid && best.t > o_.max_gateway_length) best.kind = Kind::kBlocked;
  return best;
}

double AosScene::FirstWall(const Vec2& p, const Vec2& d) const {
  const auto hit = caster_.Cast(p, d, o_.corner_tolerance);
  return hit ? hit->t : std::numeric_limits<double>::infinity();
}

bool AosScene::OnOneSegment(const Vec2& x, const Vec2& y) const {
  const double tol = o_.corner_tolerance;
  for (const AosSegment& s : segs_)
    if (DistanceToSegment(x, {s.a, s.b}) < tol && DistanceToSegment(y, {s.a, s.b}) < tol) return true;
  return false;
}

bool AosScene::SightCrossesWall(const Vec2& q) const {
  for (const AosSegment& s : segs_)
    if (CrossProperly({r_, q}, {s.a, s.b}, o_.corner_tolerance)) return true;
  return false;
}

std::vector<Segment2> AosScene::WallOpenings() const {
  std::vector<Segment2> out;
  for (std::size_t k = 1; k < segs_.size(); ++k) {
    const AosSegment& s = segs_[k - 1];
    const AosSegment& t = segs_[k];
    if (s.wall != t.wall || s.tb == EndpointType::kIndefinite || t.ta == EndpointType::kIndefinite) continue;
    // Only a gap through free space: two corridors' walls on one line far
    // apart (aligned stems on either side of a wide corridor and a block)
    // leave a "gap" that crosses the walls between them.
    bool through_walls = false;
    for (const AosSegment& w : segs_) through_walls = through_walls || CrossProperly({s.b, t.a}, {w.a, w.b}, o_.corner_tolerance);
    if (!through_walls) out.push_back({s.b, t.a});
  }
  // From a wall end of full knowledge along its own line to the wall end it
  // meets first, when that end is indefinite: the crossing corridor's wall
  // line runs on through the wide corridor whether or not the far corner is
  // known (an arm cut at its mouth leaves that corner an indefinite end of
  // the far wall, or of the same wall's next segment). Where it meets an end
  // of full knowledge the rule above has the opening already, when it is
  // the same wall's next segment; an occluding end of another wall exactly
  // on the line is a coincidence, and a dihedral one a corner of the free
  // space (the far corner of a dead-end stub's end wall, which a Y's wall
  // line can reach across the stub: default Y seed 5140 and rare Y seed
  // 1519929, whose stubs' mouths crossed it and were dropped, and the dead
  // end of rare Y seed 4391177501, whose star was empty). With no
  // indefinite end (complete knowledge) there is nothing to look for.
  const bool any_indefinite = std::any_of(segs_.begin(), segs_.end(), [](const AosSegment& s) {
    return s.ta == EndpointType::kIndefinite || s.tb == EndpointType::kIndefinite;
  });
  if (!any_indefinite) return out;
  for (const AosSegment& s : segs_)
    for (int end = 0; end < 2; ++end) {
      if ((end == 0 ? s.ta : s.tb) == EndpointType::kIndefinite) continue;
      const Vec2& p = end == 0 ? s.a : s.b;
      const Vec2 d = end == 0 ? Vec2(-s.u) : s.u;
      const auto q = EndMetAlong(p, d);
      if (!q || q->type != EndpointType::kIndefinite || !FreeDirection(p, d)) continue;
      const auto same = [&](const Segment2& w) {
        const double t2 = o_.corner_tolerance * o_.corner_tolerance;
        return ((w.a - p).squaredNorm() <= t2 && (w.b - q->p).squaredNorm() <= t2) ||
               ((w.b - p).squaredNorm() <= t2 && (w.a - q->p).squaredNorm() <= t2);
      };
      if (std::none_of(out.begin(), out.end(), same)) out.push_back({p, q->p});
    }
  return out;
}

std::optional<Endpoint> AosScene::EndMetAlong(const Vec2& p, const Vec2& d) const {
  const double tol = o_.corner_tolerance;
  double best_t = std::numeric_limits<double>::infinity();
  bool best_is_end = false;  // what is met at best_t: a wall's endpoint (best_q), or a wall's middle
  Endpoint best_q{p, EndpointType::kIndefinite};
  auto offer = [&](double t, bool is_end, const Endpoint& q) {
    if (t < best_t - tol) {
      best_t = t;
      best_is_end = is_end;
      best_q = q;
    } else if (t <= best_t + tol && is_end && !best_is_end) {
      best_is_end = true;  // a wall's end where another wall is met: the line ends on a wall there
      best_q = q;
    }
  };
  for (const AosSegment& s : segs_) {
    const bool on_a = std::abs(Cross(d, s.a - p)) <= tol, on_b = std::abs(Cross(d, s.b - p)) <= tol;
    const double ta = (s.a - p).dot(d), tb = (s.b - p).dot(d);
    if (on_a && on_b) {
      // Collinear: only a segment ahead matters (its nearer end).
      if (std::max(ta, tb) <= tol) continue;             // behind, or ends at p
      if (std::min(ta, tb) <= tol) return std::nullopt;  // p inside a wall
      offer(std::min(ta, tb), true, ta < tb ? Endpoint{s.a, s.ta} : Endpoint{s.b, s.tb});
      continue;
    }
    if (on_a || on_b) {
      if ((on_a ? ta : tb) > tol) offer(on_a ? ta : tb, true, on_a ? Endpoint{s.a, s.ta} : Endpoint{s.b, s.tb});
      continue;
    }
    const Vec2 e = s.b - s.a;
    const double den = Cross(d, e);
    if (std::abs(den) < 1e-12 * s.len) continue;  // parallel, off the line
    const double t = Cross(s.a - p, e) / den;
    const double ul = Cross(s.a - p, d) / den * s.len;  // along the segment
    if (t > tol && ul >= -tol && ul <= s.len + tol) offer(t, false, {p, EndpointType::kIndefinite});
  }
  if (!best_is_end) return std::nullopt;
  return best_q;
}

}  // namespace hallway
