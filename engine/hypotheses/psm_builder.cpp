#include "engine/hypotheses/psm_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "engine/core/error.h"
#include "engine/geometry/psm_ray_caster.h"

namespace hallway {

bool PsmBuilderOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  for (double v : {opening_gap, min_segment, corner_snap, end_reach, end_agreement, end_grazing_reach, end_sighting_tolerance, behind_probe, behind_margin, occluder_reach,
                   behind_free, range})
    if (!(v >= 0 && std::isfinite(v))) return fail("psm_builder: lengths must be finite and >= 0");
  if (!(min_segment > 0)) return fail("psm_builder.min_segment must be > 0");
  if (!(end_parallax >= 0 && end_parallax <= std::numbers::pi)) return fail("psm_builder.end_parallax must be in [0, pi] rad");
  if (!(end_grazing_floor > 0 && end_grazing_floor <= 1)) return fail("psm_builder.end_grazing_floor must be in (0, 1]");
  if (!(min_corner_angle > 0 && min_corner_angle < 1.5)) return fail("psm_builder.min_corner_angle must be in (0, 1.5) rad");
  return true;
}

namespace {

struct PieceEnd {
  double s = 0.0;
  EndpointType type = EndpointType::kIndefinite;
  bool corner = false;  // where two walls meet (typed by SnapCorners)
};

struct Piece {
  PieceEnd lo, hi;
};

struct WallDraft {
  const LineCluster* cluster = nullptr;
  std::vector<Piece> pieces;
};

// Where the end sightings of one side (second: the evidence ended going
// along the direction) within reach of s agree on a wall's vertical end:
// their median, when at least two sightings, and at least half, lie within
// agreement of it, seen from bearings that differ by end_parallax. A
// wall's end stays put as the camera moves; where a nearer wall hides the
// line, the sightings move with the camera and disagree, and the end stays
// where the evidence ended (s).
double SightedEnd(const LineCluster& c, double s, bool second, const PsmBuilderOptions& o) {
  std::vector<const EndSighting*> near;
  for (const EndSighting& e : c.EndsNear(s, o.end_reach))
    if (e.is_second == second && e.at_vertical) near.push_back(&e);
  if (near.size() < 2) return s;
  const auto mid = near.begin() + static_cast<std::ptrdiff_t>(near.size() / 2);
  std::nth_element(near.begin(), mid, near.end(), [](const EndSighting* a, const EndSighting* b) { return a->s < b->s; });
  const double median = (*mid)->s;
  // The bearings from the end to the cameras that agree on it, relative
  // to the first (within a half turn: all lie on the line's free side).
  const Vec2 x = c.PointAt(median);
  std::size_t agree = 0;
  double lo = 0.0, hi = 0.0;
  Vec2 first = Vec2::Zero();
  for (const EndSighting* e : near) {
    if (std::abs(e->s - median) > o.end_agreement) continue;
    const Vec2 to = e->camera - x;
    if (to.norm() < 1e-6) continue;
    if (agree++ == 0) first = to;
    const double a = std::atan2(Cross(first, to), first.dot(to));
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  // Seen at a grazing angle, a nearer wall's edge moves the end it hides
  // farther along the line for the same change of bearing, so less parallax
  // tells a wall's end from an occlusion: the parallax needed scales with
  // the sine of the angle between the line and the sight line (at least
  // end_grazing_floor of it), for an end moved at most end_grazing_reach.
  const double sine = agree > 0 ? std::abs(Cross(c.direction(), first.normalized())) : 1.0;
  const double need = std::abs(median - s) <= o.end_grazing_reach ? o.end_parallax * std::clamp(sine, o.end_grazing_floor, 1.0) : o.end_parallax;
  return agree >= 2 && 2 * agree >= near.size() && hi - lo >= need ? median : s;
}

std::vector<Piece> Pieces(const LineCluster& c, const PsmBuilderOptions& o, const Refutations& refuted, const BorrowedEvidence& borrowed) {
  std::vector<Interval> joined;
  for (const Interval& in : c.support) AddInterval(&joined, in, o.opening_gap);
  if (const auto it = borrowed.find(c.id); it != borrowed.end())
    for (const Interval& in : it->second) AddInterval(&joined, in, o.opening_gap);
  if (const auto it = refuted.find(c.id); it != refuted.end()) joined = Subtract(joined, it->second);
  std::vector<Piece> out;
  for (Interval in : joined) {
    in = {SightedEnd(c, in.lo, false, o), SightedEnd(c, in.hi, true, o)};
    if (in.length() >= o.min_segment) out.push_back({{in.lo, EndpointType::kIndefinite}, {in.hi, EndpointType::kIndefinite}});
  }
  return out;
}

// Whether the evidence of c was seen to end inside the image (its `second`
// end, or its first) within reach of s: the boundary was seen up to there,
// not cut by the image border.
bool SeenEndingNear(const LineCluster& c, double s, bool second, double reach) {
  for (const EndSighting& e : c.EndsNear(s, reach))
    if (e.is_second == second) return true;
  return false;
}

// Snaps chain-ordered ends near two walls' intersection to it, when both
// walls were seen ending there inside the image: a corner, dihedral or
// reflex, is known once both walls have been seen up to it. A wall whose evidence
// near the corner was always cut by the image border (the far side of an
// opening passed by, its corner beside the camera) leaves the corner to the
// other wall's end, occluding or indefinite.
void SnapCorners(std::vector<WallDraft>* drafts, const PsmBuilderOptions& o) {
  const double cos_min = std::cos(o.min_corner_angle);
  for (WallDraft& a : *drafts) {
    for (Piece& pa : a.pieces) {
      // a's second end meets b's first end.
      double best = o.corner_snap;
      WallDraft* best_wall = nullptr;
      Piece* best_b = nullptr;
      Vec2 best_x;
      for (WallDraft& b : *drafts) {
        if (&a == &b) continue;
        const Vec2 da = a.cluster->direction(), db = b.cluster->direction();
        if (std::abs(da.dot(db)) > cos_min) continue;
        const auto x = Intersect(a.cluster->line(), b.cluster->line());
        if (!x) continue;
        const Vec2 ea = a.cluster->PointAt(pa.hi.s);
        if ((ea - *x).norm() > best) continue;
        for (Piece& pb : b.pieces) {
          const Vec2 eb = b.cluster->PointAt(pb.lo.s);
          const double dist = std::max((ea - *x).norm(), (eb - *x).norm());
          if (dist <= best) {
            best = dist;
            best_wall = &b;
            best_b = &pb;
            best_x = *x;
          }
        }
      }
      if (!best_b) continue;
      const double sa = a.cluster->Coordinate(best_x), sb = best_wall->cluster->Coordinate(best_x);
      if (o.corner_needs_seen_ends &&
          !(SeenEndingNear(*a.cluster, sa, true, o.corner_snap) && SeenEndingNear(*best_wall->cluster, sb, false, o.corner_snap)))
        continue;
      if (sa > pa.lo.s + o.min_segment && sb < best_b->hi.s - o.min_segment) {
        // Free space on the right of both: a right turn from a to b is a
        // corner of the free space (a room's, the end of a corridor), where
        // the walls face each other; a left turn is a reflex corner (the
        // edge of an opening, the inside of an L, a fork's tip), where each
        // wall ends seen against the space beyond it (docs/worlds.md).
        const EndpointType type =
            Cross(a.cluster->direction(), best_wall->cluster->direction()) < 0 ? EndpointType::kDihedral : EndpointType::kOccluding;
        pa.hi = {sa, type, true};
        best_b->lo = {sb, type, true};
      }
    }
  }
}

// Keeps pieces sorted and disjoint after snapping (a snapped end may overrun a neighbour).
void Tidy(WallDraft* d, const PsmBuilderOptions& o) {
  std::sort(d->pieces.begin(), d->pieces.end(), [](const Piece& x, const Piece& y) { return x.lo.s < y.lo.s; });
  std::vector<Piece> out;
  for (const Piece& p : d->pieces) {
    if (p.hi.s - p.lo.s < o.min_segment) continue;
    if (!out.empty() && p.lo.s <= out.back().hi.s + 1e-3) {
      if (p.hi.s > out.back().hi.s) out.back().hi = p.hi;
      continue;
    }
    out.push_back(p);
  }
  d->pieces = std::move(out);
}

// Walls do not pass through each other. Where two pieces cross (each
// beyond the other's line by more than kCrossing), the one whose part on the
// other's back side is shorter pokes through (an overshoot of its evidence,
// or a floor line running on under a wall): that part is cut off at the
// crossing, where seeing it stopped (indefinite). Two walls' parts on each
// other's back sides cannot both have been seen from free space, unless
// they are the two faces of an outside corner: there each wall's body lies
// on the other's back side, and the parts in front of the other are the
// overshoots. So when both parts in front are shorter than both parts
// behind, and the walls are more than kOutsideCornerMinAngle apart (closer,
// two crossing walls are more likely two estimates of one wall), the parts
// in front are cut instead: the walls meet in a reflex corner, each end
// occluding, as SnapCorners would have made it (each wall was seen up to
// the corner and past it).
void CutCrossings(std::vector<WallDraft>* drafts) {
  constexpr double kCrossing = 0.01;
  constexpr double kOutsideCornerMinAngle = 0.25;
  for (std::size_t i = 0; i < drafts->size(); ++i) {
    for (std::size_t j = i + 1; j < drafts->size(); ++j) {
      WallDraft& a = (*drafts)[i];
      WallDraft& b = (*drafts)[j];
      const auto x = Intersect(a.cluster->line(), b.cluster->line());
      if (!x) continue;
      const double sa = a.cluster->Coordinate(*x), sb = b.cluster->Coordinate(*x);
      const bool outside_corner_angle = std::abs(Cross(a.cluster->direction(), b.cluster->direction())) > std::sin(kOutsideCornerMinAngle);
      for (Piece& pa : a.pieces) {
        for (Piece& pb : b.pieces) {
          if (!(sa > pa.lo.s + kCrossing && sa < pa.hi.s - kCrossing && sb > pb.lo.s + kCrossing && sb < pb.hi.s - kCrossing)) continue;
          // Which end of each lies on the other's back side, and how far past the crossing.
          const bool a_lo_behind = b.cluster->Distance(a.cluster->PointAt(pa.lo.s)) < 0;
          const bool b_lo_behind = a.cluster->Distance(b.cluster->PointAt(pb.lo.s)) < 0;
          const double over_a = a_lo_behind ? sa - pa.lo.s : pa.hi.s - sa;
          const double over_b = b_lo_behind ? sb - pb.lo.s : pb.hi.s - sb;
          const double front_a = pa.hi.s - pa.lo.s - over_a, front_b = pb.hi.s - pb.lo.s - over_b;
          if (outside_corner_angle && std::max(front_a, front_b) < std::min(over_a, over_b)) {
            (a_lo_behind ? pa.hi : pa.lo) = {sa, EndpointType::kOccluding, true};
            (b_lo_behind ? pb.hi : pb.lo) = {sb, EndpointType::kOccluding, true};
          } else if (over_a <= over_b)
            (a_lo_behind ? pa.lo : pa.hi) = {sa, EndpointType::kIndefinite, false};
          else
            (b_lo_behind ? pb.lo : pb.hi) = {sb, EndpointType::kIndefinite, false};
        }
      }
    }
  }
}

Psm ToPsm(const std::vector<WallDraft>& drafts) {
  Psm psm;
  for (const WallDraft& d : drafts) {
    if (d.pieces.empty()) continue;
    Wall w;
    w.id = d.cluster->id;
    w.line = d.cluster->line();
    for (const Piece& p : d.pieces)
      w.segments.push_back({{d.cluster->PointAt(p.lo.s), p.lo.type}, {d.cluster->PointAt(p.hi.s), p.hi.type}});
    psm.walls.push_back(std::move(w));
  }
  return psm;
}

// Types the ends that are not corners: occluding where seen ending with
// something behind, else indefinite.
void TypeFreeEnds(std::vector<WallDraft>* drafts, const PsmBuilderOptions& o) {
  const PsmRayCaster caster(ToPsm(*drafts));
  for (WallDraft& d : *drafts) {
    const LineCluster& c = *d.cluster;
    for (std::size_t i = 0; i < d.pieces.size(); ++i) {
      Piece& p = d.pieces[i];
      for (int end = 0; end < 2; ++end) {
        PieceEnd& e = end == 0 ? p.lo : p.hi;
        if (e.corner) continue;
        const bool second = end == 1;
        const Vec2 outward = second ? c.direction() : Vec2(-c.direction());
        const Vec2 x = c.PointAt(e.s);
        // From `camera`, the ray to the point `along` m past the end: what
        // it meets first, and how far that point is (0: no ray).
        struct Past {
          std::optional<MapRayHit> hit;
          double dist = 0.0;
        };
        auto cast_past = [&](const Vec2& camera, double along) {
          const Vec2 ray = x + along * outward - camera;
          const double dist = ray.norm();
          if (dist < 1e-6) return Past{};
          return Past{caster.Cast(camera, ray / dist, 1e-6), dist};
        };
        // Whether that ray meets a wall nearer than the line.
        auto hidden_at = [&](const Vec2& camera, double along) {
          const Past past = cast_past(camera, along);
          return past.hit && past.hit->t < past.dist - o.behind_margin;
        };
        // The farthest a nearer wall's edge hid the line from a camera that
        // saw it end, when it did so from every such camera: one that saw
        // the rays past the end go on behind it saw the wall end there.
        double carried = 0.0;
        if (o.occluder_reach > 0)
          for (const EndSighting& s : c.EndsNear(e.s, o.end_sighting_tolerance)) {
            if (s.is_second != second || !s.at_vertical || hidden_at(s.camera, o.behind_probe)) continue;
            constexpr int kSteps = 10;
            double lo = o.behind_probe, hi = -1;
            for (int k = 1; k <= kSteps && hi < 0; ++k)
              if (const double at = o.occluder_reach * k / kSteps; hidden_at(s.camera, at)) hi = at;
              else lo = at;
            if (hi < 0) {
              carried = 0.0;
              break;
            }
            for (int k = 0; k < 12; ++k) (hidden_at(s.camera, 0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
            carried = std::max(carried, lo);
          }
        // Never onto the wall's next piece (pieces are sorted and disjoint).
        if (second && i + 1 < d.pieces.size()) carried = std::min(carried, d.pieces[i + 1].lo.s - e.s - 1e-3);
        if (!second && i > 0) carried = std::min(carried, e.s - d.pieces[i - 1].hi.s - 1e-3);
        if (carried > 0) {
          e.s += second ? carried : -carried;
          e.type = EndpointType::kIndefinite;
          continue;
        }
        bool behind = false;
        for (const EndSighting& s : c.EndsNear(e.s, o.end_sighting_tolerance)) {
          if (s.is_second != second || !s.at_vertical) continue;
          const Past past = cast_past(s.camera, o.behind_probe);
          if (past.dist == 0.0) continue;
          const double to_end = (x - s.camera).norm();
          if (past.hit ? past.hit->t > to_end + o.behind_margin : to_end + o.behind_free <= o.range) {
            behind = true;
            break;
          }
        }
        e.type = behind ? EndpointType::kOccluding : EndpointType::kIndefinite;
      }
    }
  }
}

}  // namespace

Psm BuildPsm(const BoundaryMap& map, const std::vector<int>& wall_clusters, const PsmBuilderOptions& o, const Refutations& refuted,
             const BorrowedEvidence& borrowed) {
  std::vector<WallDraft> drafts;
  for (int id : wall_clusters) {
    const LineCluster* c = map.Find(id);
    if (!c) continue;
    WallDraft d{c, Pieces(*c, o, refuted, borrowed)};
    if (!d.pieces.empty()) drafts.push_back(std::move(d));
  }
  auto shape = [&o](std::vector<WallDraft> d) {
    SnapCorners(&d, o);
    for (WallDraft& w : d) Tidy(&w, o);
    CutCrossings(&d);
    for (WallDraft& w : d) Tidy(&w, o);
    return d;
  };
  // A wall the shaping leaves without a piece (cut where it crossed
  // another, then too short) takes no part in it: a corner with it would
  // leave its neighbour's end at a corner with nothing. Each round drops
  // at least one, so this ends.
  std::vector<WallDraft> shaped = shape(drafts);
  for (;;) {
    std::vector<WallDraft> kept;
    for (std::size_t i = 0; i < drafts.size(); ++i)
      if (!shaped[i].pieces.empty()) kept.push_back(drafts[i]);
    if (kept.size() == drafts.size()) break;
    drafts = std::move(kept);
    shaped = shape(drafts);
  }
  drafts = std::move(shaped);
  TypeFreeEnds(&drafts, o);
  Psm psm = ToPsm(drafts);
  const auto why = ValidatePsm(psm, {1e-6, 1e-6});
  HALLWAY_CHECK(!why) << "BuildPsm made an invalid Psm: " << *why;
  return psm;
}

}  // namespace hallway
