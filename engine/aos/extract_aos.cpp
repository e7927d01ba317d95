#include "engine/aos/extract_aos.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "engine/core/error.h"

namespace hallway {

bool AosOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  auto finite = [](double x) { return std::isfinite(x); };
  // Beyond 100 km (ten times the largest world) the gateway arithmetic overflows to NaN.
  if (!finite(field_radius) || field_radius <= 0 || field_radius > 1e5) return fail("field_radius: must be in (0, 100000] m");
  if (!finite(robot_width) || robot_width < 0) return fail("robot_width: must be >= 0");
  if (!finite(similar_gateway_angle) || similar_gateway_angle < 0 || similar_gateway_angle > std::numbers::pi)
    return fail("similar_gateway_angle: must be in [0, pi]");
  if (!finite(similar_gateway_offset) || similar_gateway_offset < 0) return fail("similar_gateway_offset: must be >= 0");
  if (!finite(exit_scan_step) || exit_scan_step < 0 || exit_scan_step > 0.5)
    return fail("exit_scan_step: must be in [0, 0.5] (0: exact)");
  if (!finite(min_exit_arc) || min_exit_arc < 0 || min_exit_arc >= std::numbers::pi) return fail("min_exit_arc: must be in [0, pi)");
  if (!finite(path_similarity_threshold) || path_similarity_threshold <= 0 || path_similarity_threshold > 1)
    return fail("path_similarity_threshold: must be in (0, 1]");
  if (!finite(perpendicular_tolerance) || perpendicular_tolerance < 0 || perpendicular_tolerance >= std::numbers::pi / 4)
    return fail("perpendicular_tolerance: must be in [0, pi/4)");
  if (!finite(max_gateway_length) || max_gateway_length <= 0) return fail("max_gateway_length: must be > 0");
  if (!finite(corner_tolerance) || corner_tolerance <= 0) return fail("corner_tolerance: must be > 0");
  if (!finite(epsilon) || epsilon <= 0 || epsilon > corner_tolerance) return fail("epsilon: must be in (0, corner_tolerance]");
  return true;
}

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A wall segment flattened for the inner loops.
struct Seg {
  Vec2 a, b;     // first, second
  Vec2 u;        // unit a -> b
  Vec2 n;        // unit normal into free space
  double len;
  EndpointType ta, tb;
  int wall;  // index of its Wall in the Psm
};

// A gateway being built. g is the unit direction p1 -> p2 (or the ray when
// p2 is undetermined); psi_v the unit travel direction.
struct Cand {
  Vec2 p1 = Vec2::Zero(), p2 = Vec2::Zero();
  bool has_p2 = false;
  Vec2 g = Vec2::Zero();
  Vec2 psi_v = Vec2::Zero();
  OpportunityType type = OpportunityType::kObserved;
  bool full_knowledge = true;  // anchored at a dihedral or occluding endpoint
  bool across = true;          // across its anchor's wall (not past its end)
  double length = 0.0;         // |p2 - p1| or 0
  int path = -1;
  PathDirection dir = PathDirection::kPlus;

  // The point that stands for the gateway (its centre; for an undetermined
  // gateway a point just past p1 along it).
  Vec2 Centre(double nominal) const { return has_p2 ? Vec2(0.5 * (p1 + p2)) : Vec2(p1 + 0.5 * nominal * g); }
  Vec2 FarEnd(double nominal) const { return has_p2 ? p2 : Vec2(p1 + nominal * g); }
};

// Distance between two closed segments.
double SegmentDistance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 da = a1 - a0, db = b1 - b0;
  const double den = Cross(da, db);
  if (std::abs(den) > 1e-15) {
    const double s = Cross(b0 - a0, db) / den, t = Cross(b0 - a0, da) / den;
    if (s >= 0 && s <= 1 && t >= 0 && t <= 1) return 0.0;
  }
  return std::min({DistanceToSegment(a0, {b0, b1}), DistanceToSegment(a1, {b0, b1}), DistanceToSegment(b0, {a0, a1}),
                   DistanceToSegment(b1, {a0, a1})});
}

// True when the open segments p-q and a-b cross at an interior point of both
// (touching within tol does not count).
bool ProperlyCrosses(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b, double tol) {
  const Vec2 d = q - p, e = b - a;
  const double den = Cross(d, e);
  const double dl = d.norm(), el = e.norm();
  if (std::abs(den) <= 1e-12 * dl * el) return false;  // parallel: touching at most
  const double t = Cross(a - p, e) / den;
  const double s = Cross(a - p, d) / den;
  return t * dl > tol && (1 - t) * dl > tol && s * el > tol && (1 - s) * el > tol;
}

// Ray p + t d (t > tol) against segment a-b: t of the hit, or nullopt.
// Parallel rays (relative to the lengths) never hit.
std::optional<double> RayHit(const Vec2& p, const Vec2& d, const Vec2& a, const Vec2& b, double tol) {
  const Vec2 e = b - a;
  const double den = Cross(d, e);
  if (std::abs(den) <= 1e-12 * d.norm() * e.norm()) return std::nullopt;
  const double t = Cross(a - p, e) / den;
  const double u = Cross(a - p, d) / den;
  if (t <= tol || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

class Extractor {
 public:
  Extractor(const Psm& psm, const Pose2& robot, const AosOptions& o) : o_(o), r_(robot.position()), heading_(robot.theta) {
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
    cos_perp_ = std::sin(o.perpendicular_tolerance);  // |cos| of the angle to a perpendicular wall
    cos_along_ = std::cos(o.perpendicular_tolerance);  // a direction this close to a wall's runs along it
    cos_similar_ = std::cos(o.similar_gateway_angle);
  }

  Aos Run() {
    AnchorGateways();
    RemoveSimilar();
    RemoveRaysIntoMouths();
    RemoveCrossing();
    KeepVisible();
    ExitingGateways();
    AssignPaths();
    return Output();
  }

 private:
  // --- step 1: anchored gateways -----------------------------------------
  void AnchorGateways() {
    cands_.reserve(4 * segs_.size());
    const double r2 = o_.field_radius * o_.field_radius;
    for (std::size_t k = 0; k < segs_.size(); ++k) {
      const Seg& s = segs_[k];
      for (int end = 0; end < 2; ++end) {
        const Vec2& p = end == 0 ? s.a : s.b;
        if ((p - r_).squaredNorm() > r2) continue;
        const EndpointType type = end == 0 ? s.ta : s.tb;
        const Vec2 e = end == 0 ? s.u : Vec2(-s.u);  // along the segment, away from p
        // Of the four directions, e runs along the segment and -n behind the
        // wall: only n (across the free space) and -e (past the end) remain.
        TryGateway(p, type, s.n, e, s.n, /*along_line=*/false, s.wall);
        // Past the end along the wall line: the seed's gateway across an
        // opening at an occluding end, and the frontier at an indefinite
        // one. At a dihedral corner the other wall's perpendicular covers
        // it when the walls are perpendicular; when they are not it would
        // cut through the junction (a skew branch, unequal widths).
        if (type != EndpointType::kDihedral) TryGateway(p, type, -e, e, s.n, /*along_line=*/true, s.wall);
      }
    }
    FrontierGateways();
  }

  // An extension of the seed's rule. Two indefinite endpoints of different
  // walls that face each other across free space, both walls on one side of
  // the line between them, bound an unobserved gap: the frontier between
  // them is a gateway (potential or beginning). The four wall-aligned
  // directions cannot join them when the walls are neither parallel nor
  // perpendicular (the mouth of an unseen arm between two skew arms of a Y).
  // Where a wall-aligned gateway covers the same gap, step 2 keeps that one.
  void FrontierGateways() {
    struct End {
      Vec2 p, e;  // the endpoint, and the direction along its segment away from it
      int wall;
    };
    std::vector<End> ends;
    for (const Seg& s : segs_) {
      if (s.ta == EndpointType::kIndefinite) ends.push_back({s.a, s.u, s.wall});
      if (s.tb == EndpointType::kIndefinite) ends.push_back({s.b, -s.u, s.wall});
    }
    const double r2 = o_.field_radius * o_.field_radius;
    for (std::size_t i = 0; i < ends.size(); ++i) {
      const End& a = ends[i];
      const bool a_in = (a.p - r_).squaredNorm() <= r2;
      for (std::size_t j = i + 1; j < ends.size(); ++j) {
        const End& b = ends[j];
        if (a.wall == b.wall) continue;  // the same wall: the opening rule of step 1
        if (!a_in && (b.p - r_).squaredNorm() > r2) continue;
        const Vec2 ab = b.p - a.p;
        const double len = ab.norm();
        if (len < o_.robot_width || len > o_.max_gateway_length) continue;
        const Vec2 d = ab / len;
        // Both walls on one side, at least one clearly (the other may run
        // on along the frontier's line: an arm perpendicular to the cut one
        // has its wall along the cut arm's mouth): that side is observed.
        const double side_a = Cross(d, a.e), side_b = Cross(d, b.e);
        const double side = std::abs(side_a) > std::abs(side_b) ? side_a : side_b;
        if (side_a * side_b < 0 || std::abs(side) < 0.05) continue;
        if (!FreeDirection(a.p, d) || !FreeDirection(b.p, -d)) continue;
        // Nothing in between: the first wall the ray meets is b's end.
        const Hit hit = CastGatewayRay(a.p, d);
        if (hit.kind != HitKind::kValid || std::abs(hit.t - len) > o_.corner_tolerance) continue;
        Cand c;
        // Observed on the right of p1 -> p2 (right of d is -Perp(d)).
        const bool observed_left = side > 0;
        c.p1 = observed_left ? b.p : a.p;
        c.p2 = observed_left ? a.p : b.p;
        c.g = observed_left ? Vec2(-d) : d;
        c.has_p2 = true;
        c.length = len;
        c.full_knowledge = false;
        c.across = false;
        c.psi_v = Perp(c.g);
        if ((c.Centre(o_.robot_width) - r_).dot(c.psi_v) < 0) c.psi_v = -c.psi_v;
        const bool robot_observed = Cross(c.p2 - c.p1, r_ - c.p1) < 0;
        c.type = robot_observed ? OpportunityType::kPotential : OpportunityType::kBeginning;
        cands_.push_back(c);
      }
    }
  }

  // True when direction d leaves corner p into free space: it lies in a free
  // sector between the wall segments that end at p, and not along one.
  bool FreeDirection(const Vec2& p, const Vec2& d) const {
    const double tol = o_.corner_tolerance;
    int count = 0;
    double best_delta = 10.0;
    bool best_free = false;
    Vec2 single_n = Vec2::Zero();
    for (const Seg& s : segs_) {
      for (int end = 0; end < 2; ++end) {
        const Vec2& q = end == 0 ? s.a : s.b;
        if (std::abs(q.x() - p.x()) > tol || std::abs(q.y() - p.y()) > tol) continue;
        const Vec2 e = end == 0 ? s.u : Vec2(-s.u);
        if (e.dot(d) > cos_along_) return false;  // runs along this segment (within perpendicular_tolerance)
        ++count;
        single_n = s.n;
        // CCW angle from e to d in (0, 2 pi); the smallest names the sector.
        double delta = std::atan2(Cross(e, d), e.dot(d));
        if (delta <= 0) delta += kTwoPi;
        if (delta < best_delta) {
          best_delta = delta;
          best_free = Cross(e, s.n) > 0;  // free space turns CCW off e
        }
      }
    }
    if (count <= 1) return count == 1 && d.dot(single_n) > -1e-9;
    return best_free;
  }

  enum class HitKind { kNone, kValid, kBlocked };
  struct Hit {
    HitKind kind = HitKind::kNone;
    double t = 0.0;
    int same_line_wall = -1;  // the wall whose collinear segment the ray reached (an opening's far end)
  };

  // The first wall the ray p + t d (t > 0) meets. Valid when it meets a
  // wall end or a wall perpendicular to d within max_gateway_length; blocked
  // when it meets an oblique wall first, however far (the gateway would
  // cross it), or a valid one farther (a ray along a corridor, not across
  // a passage); kNone when it meets nothing (unobserved space).
  Hit CastGatewayRay(const Vec2& p, const Vec2& d) const {
    const double tol = o_.corner_tolerance;
    Hit best;
    best.t = std::numeric_limits<double>::infinity();
    auto offer = [&](double t, bool valid, int same_line_wall) {
      if (t < best.t - tol) {
        best.t = t;
        best.kind = valid ? HitKind::kValid : HitKind::kBlocked;
        best.same_line_wall = same_line_wall;
      } else if (t <= best.t + tol) {
        if (valid && best.kind == HitKind::kBlocked) {
          best.kind = HitKind::kValid;
          best.t = std::min(best.t, t);
        }
        if (same_line_wall >= 0) best.same_line_wall = same_line_wall;
      }
    };
    for (const Seg& s : segs_) {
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
        if (hi <= tol) continue;  // behind, or ends at p
        if (lo <= tol) return {HitKind::kBlocked, 0.0};  // p inside a wall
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
    if (best.kind == HitKind::kValid && best.t > o_.max_gateway_length) best.kind = HitKind::kBlocked;
    return best;
  }

  void TryGateway(const Vec2& p, EndpointType type, const Vec2& d, const Vec2& e, const Vec2& n_wall, bool along_line, int wall) {
    if (!FreeDirection(p, d)) return;
    const Hit hit = CastGatewayRay(p, d);
    if (hit.kind == HitKind::kBlocked) return;
    const bool indefinite = type == EndpointType::kIndefinite;
    // Past the end along the wall line, the seed's rule: p2 is the other end
    // of an opening of the same wall. (Anything else cuts slanted through a
    // junction; past an indefinite end the wall may simply go on.)
    if (along_line && (hit.kind != HitKind::kValid || hit.same_line_wall != wall)) return;
    Cand c;
    c.p1 = p;
    c.g = d;
    c.has_p2 = hit.kind == HitKind::kValid;
    if (c.has_p2) {
      c.p2 = p + hit.t * d;
      c.length = hit.t;
      if (c.length < o_.robot_width) return;
    }
    c.full_knowledge = !indefinite;
    c.across = !along_line;
    c.psi_v = Perp(d);
    if ((c.Centre(o_.robot_width) - r_).dot(c.psi_v) < 0) c.psi_v = -c.psi_v;
    if (!indefinite) {
      c.type = c.has_p2 ? OpportunityType::kObserved : OpportunityType::kPartiallyObserved;
    } else {
      // The observed side: where the segment lies (a gateway across the
      // wall's end) or the wall's free side (a gateway past its end).
      const Vec2 n_obs = along_line ? n_wall : e;
      const bool robot_observed = (r_ - p).dot(n_obs) > 0;
      c.type = robot_observed ? OpportunityType::kPotential : OpportunityType::kBeginning;
      // Right of p1 -> p2 is -Perp(g); swap the ends when observed is on the left.
      if (c.has_p2 && (-Perp(d)).dot(n_obs) < 0) {
        std::swap(c.p1, c.p2);
        c.g = -c.g;
      }
    }
    cands_.push_back(c);
  }

  // --- step 2: duplicates, then what the robot sees -----------------------
  void RemoveSimilar() {
    std::vector<char> dead(cands_.size(), 0);
    for (std::size_t i = 0; i < cands_.size(); ++i) {
      if (dead[i]) continue;
      for (std::size_t j = i + 1; j < cands_.size(); ++j) {
        if (dead[j]) continue;
        const Cand& a = cands_[i];
        const Cand& b = cands_[j];
        const double cos_ab = a.psi_v.dot(b.psi_v);
        const bool same_way = Close(a, b) || (cos_ab >= cos_similar_ && InSeries(a, b)) || (-cos_ab >= cos_similar_ && SpanOnePassage(a, b));
        if (!same_way) continue;
        if (Better(a, b)) {
          dead[j] = 1;
        } else {
          dead[i] = 1;
          break;
        }
      }
    }
    Compact(dead);
  }

  // True when a and b travel within similar_gateway_angle of each other and
  // come within similar_gateway_offset: one mouth found twice.
  //
  // Two determined gateways of full knowledge (observed mouths; frontiers
  // keep the distance rule) that share one end and no other are two gaps
  // side by side (the mouths of the two arms of an acute fork, 30 - 50 deg
  // apart, meet at the corner between the arms) unless their other ends lie
  // on one wall segment (a skew branch cut along the main wall and across
  // the branch: one gap). Touching is not "the same gap".
  bool Close(const Cand& a, const Cand& b) const {
    const double nominal = o_.robot_width;
    if (a.psi_v.dot(b.psi_v) < cos_similar_) return false;
    if (a.has_p2 && b.has_p2 && a.full_knowledge && b.full_knowledge) {
      if (const auto others = OtherEnds(a, b)) {
        if ((others->first - others->second).norm() < o_.corner_tolerance) return true;  // the same segment
        return OnOneSegment(others->first, others->second);
      }
    }
    return SegmentDistance(a.p1, a.FarEnd(nominal), b.p1, b.FarEnd(nominal)) <= o_.similar_gateway_offset;
  }

  // When two determined gateways share an end (the first such pair, p1 or
  // p2 of each): their other ends, a's first.
  std::optional<std::pair<Vec2, Vec2>> OtherEnds(const Cand& a, const Cand& b) const {
    const Vec2 ea[2] = {a.p1, a.p2}, eb[2] = {b.p1, b.p2};
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        if ((ea[i] - eb[j]).norm() < o_.corner_tolerance) return std::make_pair(ea[1 - i], eb[1 - j]);
    return std::nullopt;
  }

  // True when x and y lie on one wall segment.
  bool OnOneSegment(const Vec2& x, const Vec2& y) const {
    const double tol = o_.corner_tolerance;
    for (const Seg& s : segs_)
      if (DistanceToSegment(x, {s.a, s.b}) < tol && DistanceToSegment(y, {s.a, s.b}) < tol) return true;
    return false;
  }

  // True when one of a and b is undetermined, anchored at an end of a wall
  // segment on which the other, determined one ends: the same passage
  // crossed twice, once where its far side is seen and once where it is not
  // (at an L seen from one arm, the outer corner's gateway runs across the
  // unseen inside of the bend, parallel to the seen mouth of the other arm).
  bool InSeries(const Cand& a, const Cand& b) const {
    if (a.has_p2 == b.has_p2) return false;
    const Cand& open = a.has_p2 ? b : a;
    const Cand& closed = a.has_p2 ? a : b;
    const double tol = o_.corner_tolerance;
    for (const Seg& s : segs_) {
      if ((open.p1 - s.a).norm() >= tol && (open.p1 - s.b).norm() >= tol) continue;
      if (DistanceToSegment(closed.p1, {s.a, s.b}) < tol || DistanceToSegment(closed.p2, {s.a, s.b}) < tol) return true;
    }
    return false;
  }

  // True when one of a and b is an opening along a wall line (between
  // endpoints of full knowledge), the other shares one of its ends and their
  // other ends lie on one wall segment:
  // the opening of a skew side branch along the main wall and the branch's
  // cross-section. Travel directions point away from the robot, so a robot
  // in the thin triangle between the two sees them point apart, though they
  // are one way found twice. (Two cross-sections from one corner, as at a
  // wide L, are two ways.)
  bool SpanOnePassage(const Cand& a, const Cand& b) const {
    if (!a.has_p2 || !b.has_p2 || a.across == b.across) return false;
    if (!(a.across ? b : a).full_knowledge) return false;  // a frontier, not an opening
    const auto others = OtherEnds(a, b);
    return others && OnOneSegment(others->first, others->second);
  }

  // Of two gateways found for one way, the one to keep: determined; a
  // potential frontier beyond a mouth of full knowledge (the walls are seen a
  // little way into the arm and then end: the way leads into unobserved
  // space, and the frontier says where); shorter (the cross-section, not a
  // slanted cut); full knowledge; across its wall; a (found first).
  bool Better(const Cand& a, const Cand& b) const {
    if (a.has_p2 != b.has_p2) return a.has_p2;
    if (a.has_p2 && a.full_knowledge != b.full_knowledge) {
      const Cand& frontier = a.full_knowledge ? b : a;
      const Cand& mouth = a.full_knowledge ? a : b;
      const auto depth = [&](const Cand& c) { return (c.Centre(o_.robot_width) - r_).dot(c.psi_v); };
      if (frontier.type == OpportunityType::kPotential && depth(frontier) > depth(mouth) + o_.corner_tolerance) return &frontier == &a;
    }
    if (a.has_p2 && std::abs(a.length - b.length) > o_.epsilon) return a.length < b.length;
    if (a.full_knowledge != b.full_knowledge) return a.full_knowledge;
    if (a.across != b.across) return a.across;
    return true;
  }

  // An undetermined gateway of full knowledge whose ray reaches an observed
  // gateway before any wall runs through a region whose whole boundary is
  // known: standing in a junction whose mouths are all seen, the corner of
  // an arm whose far wall is not casts its ray across the junction, parallel
  // to the far mouth, and on to the opposite mouth. It bounds nothing.
  void RemoveRaysIntoMouths() {
    const double tol = o_.corner_tolerance;
    std::vector<char> dead(cands_.size(), 0);
    for (std::size_t i = 0; i < cands_.size(); ++i) {
      const Cand& ray = cands_[i];
      if (ray.has_p2 || !ray.full_knowledge) continue;
      const double wall = CastGatewayRay(ray.p1, ray.g).t;  // the first wall met (infinity: none)
      for (const Cand& mouth : cands_) {
        if (!mouth.has_p2 || mouth.type != OpportunityType::kObserved) continue;
        const auto t = RayHit(ray.p1, ray.g, mouth.p1, mouth.p2, tol);
        if (t && *t < wall) {
          dead[i] = 1;
          break;
        }
      }
    }
    Compact(dead);
  }

  // Gateways bound regions of free space, so two that cross cannot both be
  // boundaries: the longer one is a ray along a corridor or a slanted cut
  // through a junction (it would hide the mouth it crosses). Greedily by
  // length (determined first), a gateway is kept when it properly crosses
  // no gateway already kept.
  void RemoveCrossing() {
    const double tol = o_.corner_tolerance;
    const double nominal = o_.robot_width;
    order_.clear();
    for (std::size_t i = 0; i < cands_.size(); ++i) order_.push_back(static_cast<int>(i));
    auto key = [&](int i) { return cands_[i].has_p2 ? cands_[i].length : std::numeric_limits<double>::infinity(); };
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return key(a) < key(b); });
    std::vector<char> dead(cands_.size(), 0);
    for (std::size_t k = 0; k < order_.size(); ++k) {
      const Cand& a = cands_[order_[k]];
      for (std::size_t m = 0; m < k; ++m) {
        if (dead[order_[m]]) continue;
        const Cand& b = cands_[order_[m]];
        if (ProperlyCrosses(a.p1, a.FarEnd(nominal), b.p1, b.FarEnd(nominal), tol)) {
          dead[order_[k]] = 1;
          break;
        }
      }
    }
    Compact(dead);
  }

  // A gateway belongs to the robot's region when the sight line to its centre
  // crosses no wall and no other gateway.
  void KeepVisible() {
    const double tol = o_.corner_tolerance;
    const double nominal = o_.robot_width;
    std::vector<char> dead(cands_.size(), 0);
    for (std::size_t i = 0; i < cands_.size(); ++i) {
      const Vec2 c = cands_[i].Centre(nominal);
      // Seen edge-on (the robot on the gateway's line, past its end) it
      // bounds no region of the robot's: the sight line only grazes the
      // corner it hangs on.
      const bool edge_on = std::abs(Cross(cands_[i].g, r_ - cands_[i].p1)) < 10 * tol;
      dead[i] = edge_on || !Sees(c, &cands_[i]);
    }
    Compact(dead);
  }

  // True when the sight line from the robot to q crosses no wall segment and
  // no gateway in cands_ other than `self`.
  bool Sees(const Vec2& q, const Cand* self) const {
    const double tol = o_.corner_tolerance;
    for (const Seg& s : segs_)
      if (ProperlyCrosses(r_, q, s.a, s.b, tol)) return false;
    for (const Cand& c : cands_)
      if (&c != self && ProperlyCrosses(r_, q, c.p1, c.FarEnd(o_.robot_width), tol)) return false;
    return true;
  }

  void Compact(const std::vector<char>& dead) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < cands_.size(); ++i)
      if (!dead[i]) cands_[out++] = cands_[i];
    cands_.resize(out);
  }

  // --- step 4: exiting opportunities --------------------------------------
  // An element (wall segment or gateway) clipped to the field, seen from the
  // robot as the CCW angular interval [start, start + width].
  struct Interval {
    double start, width;
    Vec2 q_start, q_end;          // clipped ends at the start and end angles
    bool start_on_circle, end_on_circle;
    Vec2 u;                       // the element's direction
    Vec2 a, b;                    // the element's unclipped ends
    bool wall;                    // a wall segment (not a gateway)
  };

  void AddInterval(const Vec2& a, const Vec2& b, bool wall) {
    const double R = o_.field_radius;
    const Vec2 d = b - a;
    const double dd = d.squaredNorm();
    if (dd <= 0) return;
    if (DistanceToSegment(r_, {a, b}) < o_.epsilon) return;  // the robot stands on it
    // |a + s d - r|^2 = R^2
    const Vec2 f = a - r_;
    const double B = f.dot(d), C = f.squaredNorm() - R * R;
    const double disc = B * B - dd * C;
    if (disc <= 0) return;
    const double sq = std::sqrt(disc);
    const double s0 = std::max(0.0, (-B - sq) / dd), s1 = std::min(1.0, (-B + sq) / dd);
    if (s1 <= s0) return;
    Vec2 q0 = a + s0 * d, q1 = a + s1 * d;
    bool c0 = s0 > 0.0, c1 = s1 < 1.0;
    if (Cross(q0 - r_, q1 - r_) < 0) {
      std::swap(q0, q1);
      std::swap(c0, c1);
    }
    double start = std::atan2(q0.y() - r_.y(), q0.x() - r_.x());
    if (start < 0) start += kTwoPi;
    double width = std::atan2(Cross(q0 - r_, q1 - r_), (q0 - r_).dot(q1 - r_));
    if (width < 0) width = 0;
    intervals_.push_back({start, width, q0, q1, c0, c1, d / std::sqrt(dd), a, b, wall});
  }

  void ExitingGateways() {
    intervals_.clear();
    intervals_.reserve(segs_.size() + cands_.size());
    for (const Seg& s : segs_) AddInterval(s.a, s.b, true);
    const double nominal = o_.max_gateway_length;
    const std::size_t anchored = cands_.size();
    for (std::size_t i = 0; i < anchored; ++i) AddInterval(cands_[i].p1, cands_[i].has_p2 ? cands_[i].p2 : Vec2(cands_[i].p1 + nominal * cands_[i].g), false);
    if (intervals_.empty()) return;
    std::sort(intervals_.begin(), intervals_.end(), [](const Interval& x, const Interval& y) { return x.start < y.start; });
    // Merge on the circle: sweep from the first start, twice round for the wrap.
    struct Merged {
      double start, end;
      int first, last;  // intervals giving the start and the end
    };
    std::vector<Merged> merged;
    merged.reserve(intervals_.size());
    for (int i = 0; i < static_cast<int>(intervals_.size()); ++i) {
      const Interval& iv = intervals_[i];
      const double end = iv.start + iv.width;
      if (!merged.empty() && iv.start <= merged.back().end) {
        if (end > merged.back().end) {
          merged.back().end = end;
          merged.back().last = i;
        }
      } else {
        merged.push_back({iv.start, end, i, i});
      }
    }
    // Fold the wrap: the last run may reach past 2 pi into the first ones.
    while (merged.size() > 1 && merged.back().end - kTwoPi >= merged.front().start) {
      Merged& back = merged.back();
      const Merged front = merged.front();
      if (front.end + kTwoPi > back.end) {
        back.end = front.end + kTwoPi;
        back.last = front.last;
      }
      back.start = back.start;  // unchanged
      merged.erase(merged.begin());
    }
    if (merged.size() == 1 && merged[0].end - merged[0].start >= kTwoPi - 1e-12) return;
    for (std::size_t k = 0; k < merged.size(); ++k) {
      const Merged& m = merged[k];
      const Merged& next = merged[(k + 1) % merged.size()];
      double gap_start = m.end, gap_end = next.start;
      while (gap_end <= gap_start) gap_end += kTwoPi;
      if (gap_end - gap_start < o_.min_exit_arc) continue;
      if (o_.exit_scan_step > 0 && !HoldsSample(gap_start, gap_end)) continue;
      MakeExiting(intervals_[m.last], intervals_[next.first], gap_start, gap_end);
    }
    RemoveSimilarExiting();
  }

  // The field's circle cuts elements, so one way can leave more than one
  // unexplained arc: beside a kept gateway that crosses the circle, or on
  // both sides of an end wall's chord. An exiting gateway too similar (as in
  // RemoveSimilar) to a kept anchored gateway or to an earlier exiting one
  // is that way found again, and is dropped.
  void RemoveSimilarExiting() {
    const double nominal = o_.robot_width;
    // Straight ahead of the exiting gateway, a kept gateway of similar
    // direction met before any wall: the arc only leads up to that mouth
    // (the part of the robot's region between the circle and a mouth whose
    // far end lies outside the field), so it is that way again.
    // The rays start at the gateway's centre and, for a determined one, at
    // its quarter points: an exiting gateway that overlaps a mouth only in
    // part (its centre beside the mouth) leads that way too.
    auto leads_from = [&](const Cand& e, const Vec2& from) {
      double wall = std::numeric_limits<double>::infinity();
      for (const Seg& s : segs_)
        if (auto t = RayHit(from, e.psi_v, s.a, s.b, o_.corner_tolerance); t && *t < wall) wall = *t;
      for (const Cand& c : cands_)
        if (c.psi_v.dot(e.psi_v) >= cos_similar_)
          if (auto t = RayHit(from, e.psi_v, c.p1, c.FarEnd(nominal), o_.corner_tolerance); t && *t < wall) return true;
      return false;
    };
    auto leads_to_gateway = [&](const Cand& e) {
      if (leads_from(e, e.Centre(nominal))) return true;
      if (!e.has_p2) return false;
      return leads_from(e, 0.75 * e.p1 + 0.25 * e.p2) || leads_from(e, 0.25 * e.p1 + 0.75 * e.p2);
    };
    std::size_t out = 0;
    for (std::size_t i = 0; i < exiting_.size(); ++i) {
      bool dup = leads_to_gateway(exiting_[i]);
      for (const Cand& c : cands_) dup = dup || Close(exiting_[i], c);
      for (std::size_t j = 0; j < out && !dup; ++j) dup = Close(exiting_[i], exiting_[j]);
      if (!dup) exiting_[out++] = exiting_[i];
    }
    exiting_.resize(out);
  }

  // True when a ray of the sampled scan (every exit_scan_step from the
  // heading) lies strictly inside the arc.
  bool HoldsSample(double a0, double a1) const {
    const double step = o_.exit_scan_step;
    const double k = std::floor((a0 - heading_) / step) + 1.0;
    const double first = heading_ + k * step;
    return first < a1;
  }

  void MakeExiting(const Interval& cw, const Interval& ccw, double gap_start, double gap_end) {
    (void)gap_start;
    (void)gap_end;
    // Two walls that bound the arc and meet at a corner beyond the circle
    // close it: the arc looks into that corner, not out of the field.
    if (cw.wall && ccw.wall) {
      const double tol = o_.corner_tolerance;
      for (const Vec2& p : {cw.a, cw.b})
        for (const Vec2& q : {ccw.a, ccw.b})
          if ((p - q).norm() < tol) return;
    }
    std::optional<Cand> best;
    double best_reach = 0;
    // The CW side is the end of `cw`, the CCW side the start of `ccw`.
    for (int side = 0; side < 2; ++side) {
      const Interval& iv = side == 0 ? cw : ccw;
      const bool on_circle = side == 0 ? iv.end_on_circle : iv.start_on_circle;
      if (!on_circle) continue;  // the element ends inside the field: unobserved, not a way out
      const Vec2 p1 = side == 0 ? iv.q_end : iv.q_start;
      const Vec2 tangent = side == 0 ? Perp(Vec2(p1 - r_)) : Vec2(-Perp(Vec2(p1 - r_)));  // into the gap
      Vec2 d = Perp(iv.u);
      if (d.dot(tangent) < 0) d = -d;
      if (d.dot(tangent.normalized()) < 0.1) continue;  // element points at the robot
      // Behind a wall is not free space: an arc there is seen only through
      // an unobserved gap beside the wall's end, and leads nowhere known.
      if (iv.wall && d.dot(-Perp(iv.u)) < 0) continue;
      Cand c;
      c.p1 = p1;
      c.g = d;
      c.type = OpportunityType::kExiting;
      const double t = CastAny(p1, d);
      if (t <= o_.max_gateway_length) {
        if (t < o_.robot_width) continue;
        c.has_p2 = true;
        c.p2 = p1 + t * d;
        c.length = t;
      }
      c.psi_v = Perp(d);
      if ((c.Centre(o_.robot_width) - r_).dot(c.psi_v) < 0) c.psi_v = -c.psi_v;
      // Like an anchored one, the gateway must bound the robot's region: the
      // robot sees its centre without crossing a wall (with partial
      // knowledge a wall ending inside the field can stand between them) or
      // a kept gateway (the arc lies beyond a mouth, in the arm).
      if (!Sees(c.Centre(o_.robot_width), nullptr)) continue;
      // A way out leads somewhere: a wall closer than the robot's width
      // beyond the gateway (an end wall just past the field's circle) makes
      // it the mouth of a pocket, not an exit.
      if (PocketBeyond(c)) continue;
      // Of the two sides, the gateway that stays nearer the field (its far
      // end nearer the robot) is the way out.
      const double reach = c.has_p2 ? (c.p2 - r_).norm() : std::numeric_limits<double>::infinity();
      if (!best || reach < best_reach - o_.epsilon) {
        best = c;
        best_reach = reach;
      }
    }
    if (best) exiting_.push_back(*best);
  }

  // True when a wall closes the space beyond gateway c within robot_width
  // along its travel direction, from its centre and both of its ends.
  bool PocketBeyond(const Cand& c) const {
    if (!c.has_p2) return false;
    const Vec2 dir = c.psi_v;
    const Vec2 inset = o_.corner_tolerance * 10 * c.g;
    for (const Vec2& from : {Vec2(0.5 * (c.p1 + c.p2)), Vec2(c.p1 + inset), Vec2(c.p2 - inset)}) {
      double best = std::numeric_limits<double>::infinity();
      for (const Seg& s : segs_)
        if (auto t = RayHit(from, dir, s.a, s.b, o_.corner_tolerance); t && *t < best) best = *t;
      if (!(best < o_.robot_width)) return false;
    }
    return true;
  }

  // Nearest hit (t > tol) of the ray on any wall segment or anchored gateway;
  // infinity if none.
  double CastAny(const Vec2& p, const Vec2& d) const {
    const double tol = o_.corner_tolerance;
    double best = std::numeric_limits<double>::infinity();
    auto test = [&](const Vec2& a, const Vec2& b) {
      if (auto t = RayHit(p, d, a, b, tol); t && *t < best) best = *t;
    };
    for (const Seg& s : segs_) test(s.a, s.b);
    for (const Cand& c : cands_) test(c.p1, c.FarEnd(o_.max_gateway_length));
    return best;
  }

  // --- step 5: paths ------------------------------------------------------
  void AssignPaths() {
    for (Cand& c : exiting_) cands_.push_back(c);
    const int n = static_cast<int>(cands_.size());
    if (n == 0) return;
    const double nominal = o_.robot_width;
    // Points of the bounding box of all gateways.
    box_.clear();
    for (const Cand& c : cands_) {
      box_.push_back(c.p1);
      box_.push_back(c.has_p2 ? c.p2 : c.Centre(nominal));
    }
    // Candidates of each opportunity (up to two recorded; more is ambiguous).
    std::vector<int> cand_count(n, 0), only(n, -1);
    for (int i = 0; i < n; ++i) {
      const Cand& gi = cands_[i];
      const Vec2 ci = gi.Centre(nominal);
      // l_gi: the box's extent along psi_i behind g_i's line.
      double lo = ci.dot(gi.psi_v);
      for (const Vec2& q : box_) lo = std::min(lo, q.dot(gi.psi_v));
      const double l = ci.dot(gi.psi_v) - lo;
      if (l <= o_.epsilon) continue;
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        const Cand& gj = cands_[j];
        const double cos_d = gi.psi_v.dot(gj.psi_v);
        const double across = (ci - gj.Centre(nominal)).dot(gi.psi_v);
        const double sim = -cos_d * std::max(0.0, across / l);
        if (sim >= o_.path_similarity_threshold) {
          ++cand_count[i];
          only[i] = j;
        }
      }
    }
    int paths = 0;
    for (int i = 0; i < n; ++i) {
      if (cands_[i].path >= 0) continue;
      const int j = only[i];
      if (cand_count[i] == 1 && cand_count[j] == 1 && only[j] == i && cands_[j].path < 0) {
        cands_[i].path = cands_[j].path = paths++;
      } else {
        cands_[i].path = paths++;
      }
    }
    // A lone opportunity gets an unnavigable one opposite. Its gateway is
    // the point where the line from the lone gateway's centre along -psi
    // meets the first wall (the obstacle that ends the path), or that centre
    // mirrored across the robot when no wall is near; p2 undetermined.
    std::vector<int> members(paths, 0);
    for (const Cand& c : cands_) ++members[c.path];
    for (int i = 0; i < n; ++i) {
      if (members[cands_[i].path] != 1) continue;
      const Cand& c = cands_[i];
      Cand u = c;
      u.type = OpportunityType::kUnnavigable;
      u.psi_v = -c.psi_v;
      u.has_p2 = false;
      u.length = 0;
      const Vec2 from = c.Centre(nominal);
      double t = std::numeric_limits<double>::infinity();
      for (const Seg& s : segs_)
        if (auto h = RayHit(from, u.psi_v, s.a, s.b, o_.corner_tolerance); h && *h < t) t = *h;
      if (!(t <= 2 * o_.field_radius + o_.max_gateway_length)) t = 2 * (from - r_).dot(c.psi_v);
      u.p1 = from + t * u.psi_v;
      u.g = Perp(u.psi_v);
      cands_.push_back(u);
    }
  }

  Aos Output() {
    Aos aos;
    std::vector<const Cand*> order;
    order.reserve(cands_.size());
    for (const Cand& c : cands_) order.push_back(&c);
    auto psi_of = [](const Cand* c) { return WrapAngle(std::atan2(c->psi_v.y(), c->psi_v.x())); };
    std::stable_sort(order.begin(), order.end(), [&](const Cand* a, const Cand* b) {
      const double pa = psi_of(a), pb = psi_of(b);
      if (pa != pb) return pa < pb;
      return static_cast<int>(a->type) < static_cast<int>(b->type);
    });
    // Paths numbered by first appearance in CCW order; the first member is "+".
    std::vector<int> renumber(cands_.size() + 1, -1);
    int paths = 0;
    for (const Cand* c : order) {
      Opportunity op;
      int& id = renumber[c->path];
      const bool first = id < 0;
      if (first) id = paths++;
      op.path = id;
      op.direction = first ? PathDirection::kPlus : PathDirection::kMinus;
      op.type = c->type;
      op.gateway.p1 = c->p1;
      if (c->has_p2) op.gateway.p2 = c->p2;
      op.gateway.psi = psi_of(c);
      aos.opportunities.push_back(op);
    }
    aos.paths = paths;
    return aos;
  }

  const AosOptions& o_;
  Vec2 r_;
  double heading_;
  double cos_perp_;
  double cos_along_;
  double cos_similar_;
  std::vector<Seg> segs_;
  std::vector<Cand> cands_;
  std::vector<Cand> exiting_;
  std::vector<Interval> intervals_;
  std::vector<Vec2> box_;
  std::vector<int> order_;
};

}  // namespace

Aos ExtractAos(const Psm& psm, const Pose2& robot, const AosOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("aos options", why);
  return Extractor(psm, robot, options).Run();
}

}  // namespace hallway
