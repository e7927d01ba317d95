#include "engine/hypotheses/wall_refiner.h"

#include <cmath>

#include "engine/core/error.h"

namespace hallway {

bool RefinerOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  for (double v : {max_shift, max_turn})
    if (!(v >= 0 && std::isfinite(v))) return fail("refiner: max_shift and max_turn must be finite and >= 0");
  for (double v : {shift_step, turn_step, min_shift_step})
    if (!(v > 0 && std::isfinite(v))) return fail("refiner: steps must be finite and > 0");
  if (min_shift_step > shift_step) return fail("refiner.min_shift_step must be at most shift_step");
  return true;
}

Psm MoveWall(const Psm& psm, std::size_t wall, double shift, double turn) {
  HALLWAY_CHECK(wall < psm.walls.size()) << "MoveWall: no wall " << wall;
  Psm out = psm;
  Wall& w = out.walls[wall];
  HALLWAY_CHECK(!w.segments.empty()) << "MoveWall: wall " << w.id << " has no segments";
  Vec2 pivot = Vec2::Zero();
  for (const WallSegment& s : w.segments) pivot += s.first.p + s.second.p;
  pivot /= 2.0 * static_cast<double>(w.segments.size());
  const Vec2 n_free = w.segments.front().free_normal();
  const double angle = std::atan2(n_free.y(), n_free.x()) + turn;
  const Vec2 through = pivot + shift * n_free;
  w.line = Line2::FromNormal(angle, UnitVector(angle).dot(through));
  for (WallSegment& s : w.segments)
    for (Endpoint* e : {&s.first, &s.second}) e->p -= w.line.SignedDistance(e->p) * w.line.normal();
  return out;
}

RefinedWall RefineWall(const Psm& psm, std::size_t wall, const PinholeIntrinsics& K, const std::vector<TrackPairs>& pairs,
                       const LikelihoodOptions& likelihood, const RefinerOptions& o) {
  std::string why;
  HALLWAY_CHECK(o.IsValid(&why)) << why;
  auto score = [&](double shift, double turn) {
    const Psm moved = MoveWall(psm, wall, shift, turn);
    double sum = 0;
    for (const TrackPairs& p : pairs) sum += TrackLogLikelihood(moved, K, p, likelihood);
    return sum;
  };
  const double base = score(0, 0);
  double best = base, best_shift = 0, best_turn = 0;
  const int ns = static_cast<int>(std::floor(o.max_shift / o.shift_step)), nt = static_cast<int>(std::floor(o.max_turn / o.turn_step));
  for (int i = -ns; i <= ns; ++i)
    for (int j = -nt; j <= nt; ++j) {
      const double s = i * o.shift_step, t = j * o.turn_step;
      const double v = score(s, t);
      if (v > best) best = v, best_shift = s, best_turn = t;
    }
  // Pattern search around the best of the grid, halving the steps.
  for (double ds = o.shift_step / 2, dt = o.turn_step / 2; ds >= o.min_shift_step; ds /= 2, dt /= 2) {
    bool moved = true;
    while (moved) {
      moved = false;
      for (const auto& [a, b] : {std::pair{ds, 0.0}, {-ds, 0.0}, {0.0, dt}, {0.0, -dt}}) {
        const double s = best_shift + a, t = best_turn + b;
        if (std::abs(s) > o.max_shift || std::abs(t) > o.max_turn) continue;
        const double v = score(s, t);
        if (v > best) best = v, best_shift = s, best_turn = t, moved = true;
      }
    }
  }
  return {MoveWall(psm, wall, best_shift, best_turn), best_shift, best_turn, best - base};
}

}  // namespace hallway
