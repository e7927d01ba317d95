#include "engine/aos/similar_gateways.h"

#include <cmath>
#include <optional>
#include <utility>

namespace hallway {
namespace {

// When two determined gateways share an end (the first such pair, p1 or p2
// of each): their other ends, a's first.
std::optional<std::pair<Vec2, Vec2>> OtherEnds(const AosScene& scene, const AosGateway& a, const AosGateway& b) {
  const Vec2 ea[2] = {a.p1, a.p2}, eb[2] = {b.p1, b.p2};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      if ((ea[i] - eb[j]).norm() < scene.options().corner_tolerance) return std::make_pair(ea[1 - i], eb[1 - j]);
  return std::nullopt;
}

// True when the nearest ends of two determined gateways lie on walls and
// the way from one to the other runs behind the wall it leaves (within
// corner_tolerance): a wall stands between them, so unless one runs along
// the other (OneAlongTheOther) they are two gaps (the mouths of two acute arms, each
// anchored at its outer corner, ending on either wall of the tip between
// the arms).
bool WallBetween(const AosScene& scene, const AosGateway& a, const AosGateway& b) {
  const double tol = scene.options().corner_tolerance;
  const Vec2 ea[2] = {a.p1, a.p2}, eb[2] = {b.p1, b.p2};
  int bi = 0, bj = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      if ((ea[i] - eb[j]).squaredNorm() < (ea[bi] - eb[bj]).squaredNorm()) bi = i, bj = j;
  const Vec2 &x = ea[bi], &y = eb[bj];
  for (const AosSegment& s : scene.segments()) {
    if (DistanceToSegment(x, {s.a, s.b}) < tol && (y - x).dot(s.n) < -tol) return true;
    if (DistanceToSegment(y, {s.a, s.b}) < tol && (x - y).dot(s.n) < -tol) return true;
  }
  return false;
}

// True when one wall segment holds an end of each of two determined
// gateways (within corner_tolerance) and their other ends lie on either
// side of its line (each more than corner_tolerance off it): the one behind
// the wall's line hangs on its end, and the wall stands between the two
// (rare Y seed 443551874225765017 with its wide arm cut at the mouth: the
// dead-end stub's cross-section ends on the stub's wall 1.9 cm from that
// wall's end, now indefinite, where the cut arm's frontier begins, 41 deg
// apart; merged, the shorter mouth won and the cut arm had no opportunity).
bool OnEitherSideOfAWall(const AosScene& scene, const AosGateway& a, const AosGateway& b) {
  const double tol = scene.options().corner_tolerance;
  const Vec2 ea[2] = {a.p1, a.p2}, eb[2] = {b.p1, b.p2};
  for (const AosSegment& s : scene.segments())
    for (int i = 0; i < 2; ++i) {
      if (DistanceToSegment(ea[i], {s.a, s.b}) >= tol) continue;
      for (int j = 0; j < 2; ++j) {
        if (DistanceToSegment(eb[j], {s.a, s.b}) >= tol) continue;
        const double side_a = (ea[1 - i] - s.a).dot(s.n), side_b = (eb[1 - j] - s.a).dot(s.n);
        if ((side_a > tol && side_b < -tol) || (side_a < -tol && side_b > tol)) return true;
      }
    }
  return false;
}

// True when both ends of one of two determined gateways lie within
// similar_gateway_offset of the other: one runs along the other, the same
// passage cut twice however their near ends lie (a slot's cross-sections
// from its two corners, 1.1 deg apart and 2.7 cm from each other, the one
// from the inner corner running on past the outer corner along a stub:
// rare network seed 810432514436). Ends too similar, in the seed's words.
bool OneAlongTheOther(const AosScene& scene, const AosGateway& a, const AosGateway& b) {
  const double offset = scene.options().similar_gateway_offset;
  const auto along = [offset](const AosGateway& x, const AosGateway& y) {
    return DistanceToSegment(x.p1, {y.p1, y.p2}) <= offset && DistanceToSegment(x.p2, {y.p1, y.p2}) <= offset;
  };
  return along(a, b) || along(b, a);
}

}  // namespace

bool SameGap(const AosScene& scene, const AosGateway& a, const AosGateway& b) {
  const AosOptions& o = scene.options();
  const double nominal = o.robot_width;
  const double cos_ab = a.psi_v.dot(b.psi_v);
  if (cos_ab <= 0) return false;
  if (a.has_p2 && b.has_p2 && a.full_knowledge && b.full_knowledge) {
    if (const auto others = OtherEnds(scene, a, b)) {
      if ((others->first - others->second).norm() < o.corner_tolerance) return cos_ab >= scene.cos_similar();  // the same segment
      // The triangle between them has a wall for its third side, so no way
      // leaves it: one passage cut twice, at any angle below 90 deg (an
      // acute skew stem's opening along the main wall and its
      // cross-section are more than similar_gateway_angle apart).
      return scene.OnOneSegment(others->first, others->second);
    }
    if (!OneAlongTheOther(scene, a, b) && WallBetween(scene, a, b)) return false;
  } else if (a.has_p2 && b.has_p2) {
    // Of incomplete knowledge, the same: two determined gateways that
    // share one end are one passage cut twice when their other ends lie on
    // one wall segment, at any angle below 90 deg (an acute stem cut at its
    // mouth: its opening along the corridor wall to the tip, now
    // indefinite, and its frontier from the tip travel 51.4 deg apart,
    // rare T seed 1490624410909543), and otherwise two gaps meeting at that
    // end (a cut arm's mouth line and the next arm's cross-section at the
    // tip between them, 49.7 deg apart at rare network seed 0). Two that
    // share no end are two gaps with a wall between them (WallBetween, or
    // OnEitherSideOfAWall) unless one runs along the other: a cut arm's
    // frontier beside a stub's mouth (rare Y seeds 443551874225765017 and
    // 2196632). Between gateways of full knowledge OnEitherSideOfAWall is
    // not asked: it kept a spurious exit beside a T's stem mouth, the
    // stem's wall between them, in the main job's T-3 frames 100 - 102.
    if (const auto others = OtherEnds(scene, a, b)) {
      if ((others->first - others->second).norm() >= o.corner_tolerance) return scene.OnOneSegment(others->first, others->second);
    } else if (!OneAlongTheOther(scene, a, b) && (WallBetween(scene, a, b) || OnEitherSideOfAWall(scene, a, b))) {
      return false;
    }
  }
  if (cos_ab < scene.cos_similar()) return false;
  return SegmentDistance({a.p1, a.FarEnd(nominal)}, {b.p1, b.FarEnd(nominal)}) <= o.similar_gateway_offset;
}

bool InSeries(const AosScene& scene, const AosGateway& a, const AosGateway& b) {
  if (a.has_p2 == b.has_p2) return false;
  const AosGateway& open = a.has_p2 ? b : a;
  const AosGateway& closed = a.has_p2 ? a : b;
  const double tol = scene.options().corner_tolerance;
  for (const AosSegment& s : scene.segments()) {
    if ((open.p1 - s.a).norm() >= tol && (open.p1 - s.b).norm() >= tol) continue;
    if (DistanceToSegment(closed.p1, {s.a, s.b}) < tol || DistanceToSegment(closed.p2, {s.a, s.b}) < tol) return true;
  }
  return false;
}

bool SpanOnePassage(const AosScene& scene, const AosGateway& a, const AosGateway& b) {
  if (!a.has_p2 || !b.has_p2 || a.across == b.across) return false;
  if (!(a.across ? b : a).full_knowledge) return false;  // a frontier, not an opening
  const auto others = OtherEnds(scene, a, b);
  return others && scene.OnOneSegment(others->first, others->second);
}

bool Better(const AosScene& scene, const AosGateway& a, const AosGateway& b) {
  const AosOptions& o = scene.options();
  if (a.has_p2 != b.has_p2) return a.has_p2;
  if (a.has_p2 && a.full_knowledge != b.full_knowledge) {
    // A potential frontier beyond a mouth of full knowledge (the arm's
    // walls are seen a little way past its corners and then end): the way
    // leads into unobserved space, and the frontier says where.
    const AosGateway& frontier = a.full_knowledge ? b : a;
    const AosGateway& mouth = a.full_knowledge ? a : b;
    const auto depth = [&](const AosGateway& c) { return (c.Centre(o.robot_width) - scene.robot()).dot(c.psi_v); };
    if (frontier.type == OpportunityType::kPotential && depth(frontier) > depth(mouth) + o.corner_tolerance) return &frontier == &a;
  }
  if (a.has_p2 && std::abs(a.length - b.length) > o.epsilon) return a.length < b.length;
  if (a.full_knowledge != b.full_knowledge) return a.full_knowledge;
  if (a.across != b.across) return a.across;
  return true;
}

void RemoveSimilarGateways(const AosScene& scene, std::vector<AosGateway>& gateways) {
  const double cos_similar = scene.cos_similar();
  std::vector<char> dead(gateways.size(), 0);
  for (std::size_t i = 0; i < gateways.size(); ++i) {
    if (dead[i]) continue;
    for (std::size_t j = i + 1; j < gateways.size(); ++j) {
      if (dead[j]) continue;
      const AosGateway& a = gateways[i];
      const AosGateway& b = gateways[j];
      const double cos_ab = a.psi_v.dot(b.psi_v);
      const bool same_way = SameGap(scene, a, b) || (cos_ab >= cos_similar && InSeries(scene, a, b)) ||
                            (cos_ab < 0 && SpanOnePassage(scene, a, b));
      if (!same_way) continue;
      if (Better(scene, a, b)) {
        dead[j] = 1;
      } else {
        dead[i] = 1;
        break;
      }
    }
  }
  CompactGateways(gateways, dead);
}

void RemoveRaysIntoObservedMouths(const AosScene& scene, std::vector<AosGateway>& gateways) {
  std::vector<char> dead(gateways.size(), 0);
  for (std::size_t i = 0; i < gateways.size(); ++i) {
    const AosGateway& ray = gateways[i];
    if (ray.has_p2 || !ray.full_knowledge) continue;
    const double wall = scene.CastGatewayRay(ray.p1, ray.g).t;  // the first wall met (infinity: none)
    for (const AosGateway& mouth : gateways) {
      if (!mouth.has_p2 || mouth.type != OpportunityType::kObserved) continue;
      const auto t = RaySegmentHit(ray.p1, ray.g, {mouth.p1, mouth.p2});
      if (t && *t > scene.options().corner_tolerance && *t < wall) {
        dead[i] = 1;
        break;
      }
    }
  }
  CompactGateways(gateways, dead);
}

void CompactGateways(std::vector<AosGateway>& gateways, const std::vector<char>& dead) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < gateways.size(); ++i)
    if (!dead[i]) gateways[out++] = gateways[i];
  gateways.resize(out);
}

}  // namespace hallway
