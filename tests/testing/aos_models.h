#pragma once
// Hand-built complete-knowledge models whose stars are known exactly, for
// the unit tests of ExtractAos and of each of its steps (engine/aos/): a
// plus, T, L, straight corridor and junctions of corridors at any angles,
// every corridor 2 kHalfWidth wide and arms kArmLength long, centred on the
// origin; and the edits that turn them into partial knowledge.

#include <vector>

#include "engine/aos/aos_gateway.h"
#include "engine/model/psm.h"

namespace hallway::testing::aos_models {

inline constexpr double kHalfWidth = 1.0;   // half width of every corridor
inline constexpr double kArmLength = 20.0;  // centre -> end wall

Psm Plus();
Psm Tee();  // through corridor along x, stem towards -y
Psm Ell();  // arms towards +y and -x
Psm Corridor(double x0 = -kArmLength, double x1 = kArmLength);
// A junction of straight corridors leaving the origin at the given angles
// (CCW order, every gap below 180 degrees).
Psm Junction(const std::vector<double>& angles);
// The same with a half width per arm (a skew plus of unequal widths: two
// corridors crossing, {0, a, pi, pi + a} with widths {W, w, W, w}).
Psm Junction(const std::vector<double>& angles, const std::vector<double>& half_widths);

// Gives every endpoint at p (within 1e-9 m) the type t.
void SetTypeAt(Psm& psm, const Vec2& p, EndpointType t);

// The model with every segment that `cut` selects removed, and every
// endpoint at an end of a removed segment made indefinite (what a robot that
// has not seen those walls knows).
template <typename Cut>
Psm CutAway(const Psm& psm, Cut cut) {
  std::vector<Vec2> exposed;
  for (const Wall& w : psm.walls)
    for (const WallSegment& s : w.segments)
      if (cut(s)) exposed.insert(exposed.end(), {s.first.p, s.second.p});
  Psm out;
  for (const Wall& w : psm.walls) {
    std::vector<WallSegment> keep;
    for (const WallSegment& s : w.segments)
      if (!cut(s)) keep.push_back(s);
    if (!keep.empty()) out.walls.push_back(MakeWall(w.id, keep));
  }
  for (const Vec2& q : exposed) SetTypeAt(out, q, EndpointType::kIndefinite);
  return out;
}

// A determined gateway p1 -> p2 of full knowledge across its wall, typed
// observed, its travel direction pointing away from `robot`.
AosGateway MakeGateway(const Vec2& p1, const Vec2& p2, const Vec2& robot = Vec2::Zero());
// An undetermined one from p1 along the unit direction g.
AosGateway MakeRay(const Vec2& p1, const Vec2& g, const Vec2& robot = Vec2::Zero());

// The segments of Plus()'s east arm (its walls from the corners at x =
// kHalfWidth on, and its end wall).
bool InEastArm(const WallSegment& s);

}  // namespace hallway::testing::aos_models
