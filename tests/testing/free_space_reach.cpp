#include "tests/testing/free_space_reach.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/geometry/line2.h"
#include "tests/testing/invariants.h"

namespace hallway::testing {
namespace {

constexpr double kTol = 1e-4;

struct End {
  Vec2 e, n;  // along its segment away from the corner; the free normal
};

struct Corner {
  Vec2 p;
  std::vector<End> ends;
};

// The free sector of corner c that unit direction d leaves into: the index of
// the wall end that bounds it clockwise, or -1 when d is not free (behind
// the walls, or along one of them).
int FreeSector(const Corner& c, const Vec2& d) {
  if (c.ends.size() == 1) {
    const End& w = c.ends[0];
    if (w.e.dot(d) > 1 - 1e-12) return -1;
    return d.dot(w.n) >= -1e-9 ? 0 : -1;
  }
  int best = -1;
  double best_delta = 10;
  for (std::size_t k = 0; k < c.ends.size(); ++k) {
    const End& w = c.ends[k];
    double delta = std::atan2(w.e.x() * d.y() - w.e.y() * d.x(), w.e.dot(d));
    if (std::abs(delta) < 1e-12) return -1;
    if (delta < 0) delta += 2 * std::numbers::pi;
    if (delta < best_delta) best_delta = delta, best = static_cast<int>(k);
  }
  const End& w = c.ends[static_cast<std::size_t>(best)];
  return w.e.x() * w.n.y() - w.e.y() * w.n.x() > 0 ? best : -1;
}

bool Clear(const Psm& psm, const Vec2& a, const Vec2& b) { return !CrossesAWall(psm, a, b); }

}  // namespace

bool ReachedThroughFreeSpace(const Psm& psm, const Vec2& r, const Vec2& q, double radius) {
  if (Clear(psm, r, q)) return true;
  std::vector<Corner> corners;
  for (const Wall& w : psm.walls)
    for (const WallSegment& s : w.segments) {
      if (!(s.length() > 0)) continue;
      const Vec2 u = s.direction(), n = s.free_normal();
      for (int k = 0; k < 2; ++k) {
        const Vec2 p = k == 0 ? s.first.p : s.second.p;
        if ((p - r).norm() > radius) continue;
        Corner* c = nullptr;
        for (Corner& x : corners)
          if ((x.p - p).norm() < kTol) c = &x;
        if (!c) c = &corners.emplace_back(Corner{p, {}});
        c->ends.push_back({k == 0 ? u : Vec2(-u), n});
      }
    }
  struct State {
    int corner, sector;
  };
  std::vector<State> reached;
  auto reach = [&](int k, const Vec2& from) {
    const Vec2 d = from - corners[k].p;
    if (d.norm() < kTol) return;
    const int s = FreeSector(corners[k], d.normalized());
    if (s < 0) return;
    for (const State& x : reached)
      if (x.corner == k && x.sector == s) return;
    reached.push_back({k, s});
  };
  for (int k = 0; k < static_cast<int>(corners.size()); ++k)
    if (Clear(psm, r, corners[k].p)) reach(k, r);
  for (std::size_t next = 0; next < reached.size(); ++next) {
    const State from = reached[next];
    const Corner& c = corners[from.corner];
    auto leaves = [&](const Vec2& to) {
      const Vec2 d = to - c.p;
      return d.norm() >= kTol && FreeSector(c, d.normalized()) == from.sector && Clear(psm, c.p, to);
    };
    if (leaves(q)) return true;
    for (int k = 0; k < static_cast<int>(corners.size()); ++k)
      if (k != from.corner && leaves(corners[k].p)) reach(k, c.p);
  }
  return false;
}

}  // namespace hallway::testing
