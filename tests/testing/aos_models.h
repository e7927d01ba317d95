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

// Of Junction(angles, half_widths): the corner between arm i and arm i + 1
// (arm i's left wall meets arm i + 1's right wall), the distance of arm i's
// mouth from the origin along it (its farther corner, docs/worlds.md), and a
// point well inside the junction (the area centroid of the polygon of the
// arms' mouth corners and the corners between them).
Vec2 JunctionCorner(const std::vector<double>& angles, const std::vector<double>& half_widths, int i);
double JunctionMouth(const std::vector<double>& angles, const std::vector<double>& half_widths, int i);
Vec2 JunctionCentre(const std::vector<double>& angles, const std::vector<double>& half_widths);

// The model with the walls of an arm beyond its mouth removed: every part of
// a segment in the half strip s >= s0, |v| <= h (s along the unit u from the
// origin, v across it, 1e-6 m of slack) goes, a leftover under a millimetre
// with it, and every endpoint the removal creates or exposes becomes
// indefinite (the property tests' CutArm, tests/property/aos_psm_edit.h).
Psm CutArmBeyond(const Psm& psm, const Vec2& u, double h, double s0);

// A T of a straight corridor along `through` (half width H) and a stem
// along `stem` (half width w, at any angle to it): the model, the stem's
// mouth distance from the origin (its farther corner) and a point inside
// the junction (the mean of the stem's corners and their feet on the far
// wall). Junction() cannot make it: its through arms are pi apart.
struct SkewTee {
  Psm psm;
  double mouth = 0;
  Vec2 centre = Vec2::Zero();
};
SkewTee MakeSkewTee(double through, double H, double stem, double w);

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
