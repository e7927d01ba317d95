#include "engine/vision/boundary_evidence.h"

#include <cmath>
#include <optional>

#include "engine/geometry/back_projection.h"
#include "engine/vision/side_contrast.h"

namespace hallway {

bool BoundaryOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(vertical_tolerance > 0 && vertical_tolerance < 1.0)) return fail("boundary.vertical_tolerance must be in (0, 1) rad");
  if (!(horizon_margin_px >= 0 && std::isfinite(horizon_margin_px))) return fail("boundary.horizon_margin_px must be >= 0");
  if (!(max_range > 0 && std::isfinite(max_range))) return fail("boundary.max_range must be > 0");
  if (!(min_map_length > 0 && std::isfinite(min_map_length))) return fail("boundary.min_map_length must be > 0");
  if (!(border_margin_px >= 0 && std::isfinite(border_margin_px))) return fail("boundary.border_margin_px must be >= 0");
  if (!(side_near_px >= 0 && side_far_px >= side_near_px && std::isfinite(side_far_px)))
    return fail("boundary.side_near_px and side_far_px must satisfy 0 <= side_near_px <= side_far_px");
  if (!(alike_contrast >= 0 && std::isfinite(alike_contrast))) return fail("boundary.alike_contrast must be >= 0");
  if (!(band_height >= 0 && std::isfinite(band_height))) return fail("boundary.band_height must be >= 0");
  if (!(band_turn >= 0 && band_turn < 1.0)) return fail("boundary.band_turn must be in [0, 1) rad");
  return true;
}

namespace {

bool NearBorder(const Vec2& uv, const PinholeIntrinsics& K, double margin) {
  return uv.x() < margin || uv.y() < margin || uv.x() > K.width - margin || uv.y() > K.height - margin;
}

// Where the ray from `from` along the unit `dir` leaves the image through its
// lower edge, when that is at most `reach` pixels away.
std::optional<Vec2> LowerEdgeAlong(const Vec2& from, const Vec2& dir, const PinholeIntrinsics& K, double reach) {
  if (dir.y() <= 1e-9) return std::nullopt;
  const double t = (K.height - from.y()) / dir.y();
  if (!(t >= 0 && t <= reach)) return std::nullopt;
  const Vec2 edge = from + t * dir;
  if (edge.x() < 0 || edge.x() > K.width) return std::nullopt;  // it leaves through a side first
  return edge;
}

}  // namespace

FrameBoundaries ExtractBoundaries(const std::vector<ImageSegment>& segments, const PinholeIntrinsics& K, const Isometry3& T_world_camera,
                                  const BoundaryOptions& o) {
  FrameBoundaries out;
  const Vec3 c3 = T_world_camera.translation();
  out.camera = {c3.x(), c3.y()};
  const double scale = K.width / 965.0;
  const double border = o.border_margin_px * scale;
  const double cos_vertical = std::cos(o.vertical_tolerance);
  // Rows `margin` pixels below the horizon descend by about margin / fy.
  const double min_slope = o.horizon_margin_px * scale / K.fy;
  for (const ImageSegment& s : segments) {
    const Vec2 dir = (s.b - s.a) / s.length();
    const Vec2 vertical = ImageVerticalAt(K, T_world_camera, 0.5 * (s.a + s.b));
    if (std::abs(dir.dot(vertical)) >= cos_vertical) {
      VerticalEdge e;
      // The lower end is the one farther along the image vertical (down).
      e.image = (s.b - s.a).dot(vertical) > 0 ? ImageSegment{s.a, s.b} : ImageSegment{s.b, s.a};
      if (auto foot = BackProjectToGround(K, T_world_camera, e.image.b, min_slope)) {
        e.has_foot = true;
        e.foot = *foot;
      }
      out.verticals.push_back(e);
      continue;
    }
    const auto ga = BackProjectToGround(K, T_world_camera, s.a, min_slope);
    const auto gb = BackProjectToGround(K, T_world_camera, s.b, min_slope);
    if (!ga || !gb) continue;
    BoundaryCandidate cand;
    cand.map = {*ga, *gb};
    cand.image = s;
    cand.end_inside[0] = !NearBorder(s.a, K, border);
    cand.end_inside[1] = !NearBorder(s.b, K, border);
    if (o.extend_to_lower_edge) {
      // Carry an end cut by the lower edge on to it (the image segment keeps what LSD saw).
      const Vec2* ends[2] = {&s.a, &s.b};
      Vec2* map_ends[2] = {&cand.map.a, &cand.map.b};
      for (int k = 0; k < 2; ++k) {
        if (cand.end_inside[k]) continue;
        const Vec2 out_dir = k == 0 ? -dir : dir;
        if (auto edge = LowerEdgeAlong(*ends[k], out_dir, K, border))
          if (auto g = BackProjectToGround(K, T_world_camera, *edge, min_slope)) *map_ends[k] = *g;
      }
    }
    // Cut at max_range (a point beyond it is not evidence; the cut end was not seen ending).
    const Vec2 e = cand.map.b - cand.map.a;
    const double ra = (cand.map.a - out.camera).norm(), rb = (cand.map.b - out.camera).norm();
    if (ra > o.max_range || rb > o.max_range) {
      // Solve |a + t e - c| = max_range for the part inside the range disk.
      const Vec2 w = cand.map.a - out.camera;
      const double A = e.squaredNorm(), B = 2 * w.dot(e), C = w.squaredNorm() - o.max_range * o.max_range;
      const double disc = B * B - 4 * A * C;
      if (disc <= 0 || A <= 0) continue;
      const double t0 = std::max(0.0, (-B - std::sqrt(disc)) / (2 * A)), t1 = std::min(1.0, (-B + std::sqrt(disc)) / (2 * A));
      if (t1 <= t0) continue;
      const Segment2 cut{cand.map.a + t0 * e, cand.map.a + t1 * e};
      if (t0 > 0) cand.end_inside[0] = false;
      if (t1 < 1) cand.end_inside[1] = false;
      cand.map = cut;
    }
    if (cand.map.length() < o.min_map_length) continue;
    // Free space (the camera) on the right of a -> b.
    if (Cross(cand.map.b - cand.map.a, out.camera - cand.map.a) > 0) {
      std::swap(cand.map.a, cand.map.b);
      std::swap(cand.image.a, cand.image.b);
      std::swap(cand.end_inside[0], cand.end_inside[1]);
    }
    cand.range = DistanceToSegment(out.camera, cand.map);
    const double far = std::max((cand.map.a - out.camera).norm(), (cand.map.b - out.camera).norm());
    cand.metres_per_pixel = far * far / (K.fy * std::max(c3.z(), 1e-3));
    out.candidates.push_back(cand);
  }
  return out;
}

namespace {

// Where `d` lies below `c` in the image along the stretch where they
// overlap (projected on c's direction): the rows between them at that
// stretch's middle, or nothing when they overlap by less than half the
// shorter or turn by more than max_turn (rad).
std::optional<double> RowsBelow(const ImageSegment& c, const ImageSegment& d, double max_turn) {
  const double lc = c.length(), ld = d.length();
  if (!(lc > 0 && ld > 0)) return std::nullopt;
  const Vec2 dir = (c.b - c.a) / lc, dir_d = (d.b - d.a) / ld;
  if (std::abs(Cross(dir, dir_d)) > std::sin(max_turn)) return std::nullopt;
  const double t0 = dir.dot(d.a - c.a), t1 = dir.dot(d.b - c.a);
  const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(lc, std::max(t0, t1));
  if (hi - lo < 0.5 * std::min(lc, ld)) return std::nullopt;
  const Vec2 m = c.a + 0.5 * (lo + hi) * dir;
  if (std::abs(dir_d.x()) < 1e-9) return std::nullopt;
  const double y_d = d.a.y() + (m.x() - d.a.x()) * dir_d.y() / dir_d.x();
  return y_d - m.y();
}

}  // namespace

void MarkSurfaces(const cv::Mat& gray, const PinholeIntrinsics& K, const BoundaryOptions& o, FrameBoundaries& boundaries) {
  if (o.alike_contrast <= 0) return;
  const double scale = K.width / 965.0;
  const SideStrips strips{o.side_near_px * scale, o.side_far_px * scale};
  std::vector<std::optional<SegmentSides>> sides;
  for (BoundaryCandidate& c : boundaries.candidates) {
    sides.push_back(MeasureSides(gray, c.image, strips));
    c.sides_alike = sides.back() && Contrast(sides.back()->upper, sides.back()->lower) < o.alike_contrast;
  }
  if (o.band_height <= 0) return;
  // The top of a band: another candidate d lies just below c (by no more
  // than a band_height tall band at c's range, and more than the strips
  // reach), what lies between them looks the same from both, and what lies
  // below d looks different from it.
  for (std::size_t i = 0; i < boundaries.candidates.size(); ++i) {
    BoundaryCandidate& c = boundaries.candidates[i];
    if (!sides[i] || c.sides_alike) continue;
    const double band_px = K.fy * o.band_height / std::max(c.range, 0.1);
    for (std::size_t j = 0; j < boundaries.candidates.size() && !c.band_top; ++j) {
      if (j == i || !sides[j]) continue;
      const std::optional<double> below = RowsBelow(c.image, boundaries.candidates[j].image, o.band_turn);
      if (!below || *below < strips.near_px || *below > band_px) continue;
      c.band_top = Contrast(sides[i]->lower, sides[j]->upper) < o.alike_contrast && Contrast(sides[i]->lower, sides[j]->lower) >= o.alike_contrast;
    }
  }
}

}  // namespace hallway
