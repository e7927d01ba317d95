#include "engine/aos/exiting_gateways.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "engine/aos/robot_region.h"
#include "engine/aos/similar_gateways.h"

namespace hallway {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// True when a ray of the sampled scan (every exit_scan_step from the
// heading) lies strictly inside the arc.
bool HoldsSample(const AosScene& scene, double a0, double a1) {
  const double step = scene.options().exit_scan_step;
  const double k = std::floor((a0 - scene.heading()) / step) + 1.0;
  const double first = scene.heading() + k * step;
  return first < a1;
}

// Nearest hit (t > corner_tolerance) of the ray on any wall segment or kept
// gateway; infinity if none.
double CastAny(const AosScene& scene, const std::vector<AosGateway>& kept, const Vec2& p, const Vec2& d) {
  const AosOptions& o = scene.options();
  double best = scene.FirstWall(p, d);
  for (const AosGateway& c : kept)
    if (auto t = RaySegmentHit(p, d, {c.p1, c.FarEnd(o.max_gateway_length)}); t && *t > o.corner_tolerance && *t < best) best = *t;
  return best;
}

// True when a wall closes the space beyond gateway c within robot_width
// along its travel direction, from its centre and from both of its ends
// (moved pocket_inset inwards).
bool PocketBeyond(const AosScene& scene, const AosGateway& c) {
  if (!c.has_p2) return false;
  const Vec2 inset = scene.options().pocket_inset * c.g;
  for (const Vec2& from : {Vec2(0.5 * (c.p1 + c.p2)), Vec2(c.p1 + inset), Vec2(c.p2 - inset)})
    if (!(scene.FirstWall(from, c.psi_v) < scene.options().robot_width)) return false;
  return true;
}

// The exiting gateway of one arc, bounded clockwise by `cw` and
// counter-clockwise by `ccw`, or nullopt.
std::optional<AosGateway> ArcExit(const AosScene& scene, const std::vector<AosGateway>& kept, const FieldInterval& cw,
                                  const FieldInterval& ccw) {
  const AosOptions& o = scene.options();
  const Vec2& r = scene.robot();
  // Two walls that bound the arc and meet at a corner beyond the circle
  // close it: the arc looks into that corner, not out of the field.
  if (cw.wall && ccw.wall) {
    for (const Vec2& p : {cw.a, cw.b})
      for (const Vec2& q : {ccw.a, ccw.b})
        if ((p - q).norm() < o.corner_tolerance) return std::nullopt;
  }
  std::optional<AosGateway> best;
  double best_reach = 0;
  // The CW side is the end of `cw`, the CCW side the start of `ccw`.
  for (int side = 0; side < 2; ++side) {
    const FieldInterval& iv = side == 0 ? cw : ccw;
    const bool on_circle = side == 0 ? iv.end_on_circle : iv.start_on_circle;
    if (!on_circle) continue;  // the element ends inside the field: unobserved, not a way out
    const Vec2 p1 = side == 0 ? iv.q_end : iv.q_start;
    const Vec2 tangent = side == 0 ? Perp(Vec2(p1 - r)) : Vec2(-Perp(Vec2(p1 - r)));  // into the gap
    Vec2 d = Perp(iv.u);
    if (d.dot(tangent) < 0) d = -d;
    if (d.dot(tangent.normalized()) < o.exit_min_tangent) continue;  // element points at the robot
    // Behind a wall is not free space: an arc there is seen only through
    // an unobserved gap beside the wall's end, and leads nowhere known.
    if (iv.wall && d.dot(-Perp(iv.u)) < 0) continue;
    AosGateway c;
    c.p1 = p1;
    c.g = d;
    c.type = OpportunityType::kExiting;
    const double t = CastAny(scene, kept, p1, d);
    if (t <= o.max_gateway_length) {
      if (scene.TooNarrow(t)) continue;
      c.has_p2 = true;
      c.p2 = p1 + t * d;
      c.length = t;
    }
    c.psi_v = TravelDirection(c, r, o.robot_width);
    // Like an anchored one, the gateway must bound the robot's region: the
    // robot sees its centre without crossing a wall (with partial
    // knowledge a wall ending inside the field can stand between them) or
    // a kept gateway (the arc lies beyond a mouth, in the arm).
    if (!RobotSees(scene, kept, c.Centre(o.robot_width), nullptr)) continue;
    // A way out leads somewhere: a wall closer than the robot's width
    // beyond the gateway (an end wall just past the field's circle) makes
    // it the mouth of a pocket, not an exit.
    if (PocketBeyond(scene, c)) continue;
    // Of the two sides, the gateway that stays nearer the field (its far
    // end nearer the robot) is the way out.
    const double reach = c.has_p2 ? (c.p2 - r).norm() : std::numeric_limits<double>::infinity();
    if (!best || reach < best_reach - o.epsilon) {
      best = c;
      best_reach = reach;
    }
  }
  return best;
}

// True when straight ahead of exiting gateway e (from its centre and, for a
// determined one, its quarter points) lies a kept gateway of similar
// direction before any wall: the arc only leads up to that mouth (the strip
// of the robot's region between the circle and a mouth whose far end lies
// outside the field), so it is that way again.
bool LeadsToKeptGateway(const AosScene& scene, const std::vector<AosGateway>& kept, const AosGateway& e) {
  const AosOptions& o = scene.options();
  const double nominal = o.robot_width;
  auto leads_from = [&](const Vec2& from) {
    const double wall = scene.FirstWall(from, e.psi_v);
    for (const AosGateway& c : kept)
      if (c.psi_v.dot(e.psi_v) >= scene.cos_similar())
        if (auto t = RaySegmentHit(from, e.psi_v, {c.p1, c.FarEnd(nominal)}); t && *t > o.corner_tolerance && *t < wall) return true;
    return false;
  };
  if (leads_from(e.Centre(nominal))) return true;
  if (!e.has_p2) return false;
  return leads_from(0.75 * e.p1 + 0.25 * e.p2) || leads_from(0.25 * e.p1 + 0.75 * e.p2);
}

}  // namespace

void AddFieldInterval(const AosScene& scene, const Vec2& a, const Vec2& b, bool wall, std::vector<FieldInterval>& out) {
  const double R = scene.options().field_radius;
  const Vec2& r = scene.robot();
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  if (dd <= 0) return;
  if (DistanceToSegment(r, {a, b}) < scene.options().epsilon) return;  // the robot stands on it
  // |a + s d - r|^2 = R^2
  const Vec2 f = a - r;
  const double B = f.dot(d), C = f.squaredNorm() - R * R;
  const double disc = B * B - dd * C;
  if (disc <= 0) return;
  const double sq = std::sqrt(disc);
  const double s0 = std::max(0.0, (-B - sq) / dd), s1 = std::min(1.0, (-B + sq) / dd);
  if (s1 <= s0) return;
  Vec2 q0 = a + s0 * d, q1 = a + s1 * d;
  bool c0 = s0 > 0.0, c1 = s1 < 1.0;
  if (Cross(q0 - r, q1 - r) < 0) {
    std::swap(q0, q1);
    std::swap(c0, c1);
  }
  double start = std::atan2(q0.y() - r.y(), q0.x() - r.x());
  if (start < 0) start += kTwoPi;
  double width = std::atan2(Cross(q0 - r, q1 - r), (q0 - r).dot(q1 - r));
  if (width < 0) width = 0;
  out.push_back({start, width, q0, q1, c0, c1, d / std::sqrt(dd), a, b, wall});
}

std::vector<UnexplainedArc> UnexplainedArcs(const AosScene& scene, std::vector<FieldInterval>& intervals) {
  std::vector<UnexplainedArc> arcs;
  if (intervals.empty()) return arcs;
  std::sort(intervals.begin(), intervals.end(), [](const FieldInterval& x, const FieldInterval& y) { return x.start < y.start; });
  // Merge on the circle: sweep from the first start, twice round for the wrap.
  struct Merged {
    double start, end;
    int first, last;  // intervals giving the start and the end
  };
  std::vector<Merged> merged;
  merged.reserve(intervals.size());
  for (int i = 0; i < static_cast<int>(intervals.size()); ++i) {
    const FieldInterval& iv = intervals[i];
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
    merged.erase(merged.begin());
  }
  if (merged.size() == 1 && merged[0].end - merged[0].start >= kTwoPi - 1e-12) return arcs;  // all explained
  const AosOptions& o = scene.options();
  for (std::size_t k = 0; k < merged.size(); ++k) {
    const Merged& m = merged[k];
    const Merged& next = merged[(k + 1) % merged.size()];
    double gap_start = m.end, gap_end = next.start;
    while (gap_end <= gap_start) gap_end += kTwoPi;
    if (gap_end - gap_start < o.min_exit_arc) continue;  // a sliver, not a passage
    if (o.exit_scan_step > 0 && !HoldsSample(scene, gap_start, gap_end)) continue;
    arcs.push_back({gap_start, gap_end, m.last, next.first});
  }
  return arcs;
}

std::vector<AosGateway> ExitingGateways(const AosScene& scene, const std::vector<AosGateway>& kept) {
  const AosOptions& o = scene.options();
  std::vector<FieldInterval> intervals;
  intervals.reserve(scene.segments().size() + kept.size());
  for (const AosSegment& s : scene.segments()) AddFieldInterval(scene, s.a, s.b, true, intervals);
  for (const AosGateway& c : kept) AddFieldInterval(scene, c.p1, c.FarEnd(o.max_gateway_length), false, intervals);
  std::vector<AosGateway> exiting;
  for (const UnexplainedArc& arc : UnexplainedArcs(scene, intervals))
    if (auto e = ArcExit(scene, kept, intervals[arc.cw], intervals[arc.ccw])) exiting.push_back(*e);
  // The field's circle cuts elements, so one way can leave more than one
  // unexplained arc: beside a kept gateway that crosses the circle, or on
  // both sides of an end wall's chord. An exiting gateway that leads to a
  // kept gateway, or is the same gap (step 5) as a kept one or an earlier
  // exiting one, is that way found again.
  std::size_t out = 0;
  for (std::size_t i = 0; i < exiting.size(); ++i) {
    bool dup = LeadsToKeptGateway(scene, kept, exiting[i]);
    for (const AosGateway& c : kept) dup = dup || SameGap(scene, exiting[i], c);
    for (std::size_t j = 0; j < out && !dup; ++j) dup = SameGap(scene, exiting[i], exiting[j]);
    if (!dup) exiting[out++] = exiting[i];
  }
  exiting.resize(out);
  // Like the anchored ones (step 6), an exiting gateway the robot sees only
  // across another exiting one lies beyond it: that way again, farther on.
  std::vector<char> beyond(exiting.size(), 0);
  for (std::size_t i = 0; i < exiting.size(); ++i)
    beyond[i] = !RobotSees(scene, exiting, exiting[i].Centre(o.robot_width), &exiting[i]);
  CompactGateways(exiting, beyond);
  return exiting;
}

}  // namespace hallway

