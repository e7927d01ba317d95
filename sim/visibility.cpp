#include "sim/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "engine/geometry/vision_cone.h"

namespace hallway {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// What the ray of one column sees.
struct RayState {
  int item = -1;  // first truth segment hit, or -1
  bool observed = false;
  double t = kInf;  // distance to the hit on the map
  double s = 0.0;   // hit position along the item from its first endpoint
  int key() const { return observed ? item : -1; }
};

class ColumnCaster {
 public:
  ColumnCaster(const TruthSegments& truth, const PinholeIntrinsics& K, const Isometry3& T_world_camera, const VisibilityOptions& o)
      : truth_(truth), K_(K), T_world_camera_(T_world_camera), T_camera_world_(T_world_camera.inverse()), o_(o) {
    const Vec3 c = T_world_camera.translation();
    c_ = {c.x(), c.y()};
  }

  RayState Cast(double u) const {
    const Vec2 dir = ColumnDirection(K_, T_world_camera_, u);
    RayState r;
    const std::optional<MapRayHit> hit = truth_.caster().Cast(c_, dir, /*min_t=*/1e-9);
    if (!hit) return r;
    r.t = hit->t;
    r.item = truth_.ItemIndex(hit->wall, hit->segment);
    const auto& it = truth_.items[static_cast<std::size_t>(r.item)];
    const Vec2 p = c_ + r.t * dir;
    r.s = std::clamp((p - it.seg.a).dot(it.seg.b - it.seg.a) / it.length, 0.0, it.length);
    r.observed = r.t <= o_.max_range && GroundInImage(p);
    return r;
  }

  // Bisects [lo, hi] (key(lo) == key, key(hi) != key) down to the transition.
  void Bisect(double* lo, double* hi, RayState* s_lo, RayState* s_hi, int key, bool key_on_lo) const {
    for (int k = 0; k < o_.bisection_steps; ++k) {
      const double mid = 0.5 * (*lo + *hi);
      const RayState m = Cast(mid);
      if ((m.key() == key) == key_on_lo) {
        *lo = mid;
        *s_lo = m;
      } else {
        *hi = mid;
        *s_hi = m;
      }
    }
  }

 private:
  bool GroundInImage(const Vec2& p) const {
    const std::optional<Vec2> uv = K_.Project(T_camera_world_ * Vec3(p.x(), p.y(), 0.0));
    return uv && uv->y() >= 0.0 && uv->y() <= K_.height;
  }

  const TruthSegments& truth_;
  const PinholeIntrinsics& K_;
  const Isometry3& T_world_camera_;
  Isometry3 T_camera_world_;
  const VisibilityOptions& o_;
  Vec2 c_;
};

bool Behind(const RayState& beyond, const RayState& end) { return beyond.item < 0 || beyond.t > end.t + 1e-3; }

}  // namespace

bool VisibilityOptions::IsValid(std::string* why) const {
  if (!(std::isfinite(max_range) && max_range > 0)) {
    if (why) *why = "max_range must be finite and > 0";
    return false;
  }
  if (bisection_steps < 0 || bisection_steps > 60) {
    if (why) *why = "bisection_steps must be in [0, 60]";
    return false;
  }
  return true;
}

TruthSegments::TruthSegments(const Psm& truth, double corner_tolerance) : psm_(truth), caster_(psm_) {
  if (const std::optional<std::string> why = ValidatePsm(psm_)) ThrowInputError("truth psm", *why);
  for (std::size_t w = 0; w < psm_.walls.size(); ++w) {
    wall_first_item_.push_back(static_cast<int>(items.size()));
    for (std::size_t j = 0; j < psm_.walls[w].segments.size(); ++j) {
      const WallSegment& s = psm_.walls[w].segments[j];
      Item it;
      it.wall = w;
      it.segment = j;
      it.seg = s.segment();
      it.length = s.length();
      it.type[0] = s.first.type;
      it.type[1] = s.second.type;
      items.push_back(it);
    }
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    for (int e = 0; e < 2; ++e) {
      const Vec2 p = e == 0 ? items[i].seg.a : items[i].seg.b;
      for (std::size_t k = 0; k < items.size() && items[i].partner[e] < 0; ++k) {
        if (k == i) continue;
        for (int f = 0; f < 2; ++f) {
          const Vec2 q = f == 0 ? items[k].seg.a : items[k].seg.b;
          if ((p - q).norm() <= corner_tolerance) {
            items[i].partner[e] = static_cast<int>(k);
            items[i].partner_end[e] = f;
            break;
          }
        }
      }
    }
  }
}

std::vector<ObservedPiece> ObserveFrame(const TruthSegments& truth, const PinholeIntrinsics& K, const Isometry3& T_world_camera,
                                        const VisibilityOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("visibility options", why);
  if (!K.IsValid(&why)) ThrowInputError("camera intrinsics", why);
  const ColumnCaster caster(truth, K, T_world_camera, options);
  const int n = K.width + 1;
  std::vector<RayState> rays(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) rays[static_cast<std::size_t>(i)] = caster.Cast(i);

  std::vector<ObservedPiece> pieces;
  int i = 0;
  while (i < n) {
    const RayState& first = rays[static_cast<std::size_t>(i)];
    const int key = first.key();
    int j = i;
    while (j + 1 < n && rays[static_cast<std::size_t>(j + 1)].key() == key) ++j;
    if (key >= 0) {
      // Refine the run's start (between i-1 and i) and end (between j and j+1).
      RayState start = first, end = rays[static_cast<std::size_t>(j)];
      bool behind_start = false, behind_end = false;
      if (i > 0) {
        double lo = i - 1, hi = i;
        RayState s_lo = rays[static_cast<std::size_t>(i - 1)], s_hi = start;
        caster.Bisect(&lo, &hi, &s_lo, &s_hi, key, /*key_on_lo=*/false);
        start = s_hi;
        behind_start = Behind(s_lo, start);
      }
      if (j + 1 < n) {
        double lo = j, hi = j + 1;
        RayState s_lo = end, s_hi = rays[static_cast<std::size_t>(j + 1)];
        caster.Bisect(&lo, &hi, &s_lo, &s_hi, key, /*key_on_lo=*/true);
        end = s_lo;
        behind_end = Behind(s_hi, end);
      }
      ObservedPiece piece;
      piece.item = key;
      if (start.s <= end.s) {
        piece.s0 = start.s;
        piece.s1 = end.s;
        piece.behind[0] = behind_start;
        piece.behind[1] = behind_end;
      } else {
        piece.s0 = end.s;
        piece.s1 = start.s;
        piece.behind[0] = behind_end;
        piece.behind[1] = behind_start;
      }
      if (piece.s1 > piece.s0) pieces.push_back(piece);
    }
    i = j + 1;
  }
  return pieces;
}

}  // namespace hallway
