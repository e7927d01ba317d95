#pragma once
// Edits of a complete-knowledge Psm that model incomplete knowledge, for the
// AOS property tests: parts of walls are removed, and every endpoint the
// removal creates or exposes becomes indefinite ("the furthest point seen").

#include "engine/model/psm.h"

namespace hallway::aos_testing {

// Removes the walls inside the half strip of an arm: points p with
// s0 <= (p - node) . u <= s1 and |(p - node) . Perp(u)| <= h (+ 1e-6).
Psm CutArm(const Psm& psm, const Vec2& node, const Vec2& u, double h, double s0, double s1);

// Keeps only what lies ahead of the line through p with normal u
// ((q - p) . u >= 0).
Psm KeepAhead(const Psm& psm, const Vec2& p, const Vec2& u);

}  // namespace hallway::aos_testing
