#pragma once
// Whether a point is reached from the robot through the free space a Psm
// allows (the checkers' side of step 6, docs/aos.md), written from the Psm
// alone, apart from the extractor: a trajectory is a polyline from the robot
// that properly crosses no wall segment and bends only at wall endpoints,
// going round each through free space (the way in and the way out leave
// the corner into one free sector between its walls; at the end of a single
// wall, both on its free side). So it never passes behind a wall at its
// end, and a point behind an observed wall is not reached even where that
// wall ends in unobserved space. Gateways are not obstacles here.

#include "engine/model/psm.h"

namespace hallway::testing {

// True when q is reached from r in the straight line or round the corners
// of walls within `radius` of r. Touching within 1e-4 m (the AOS corner
// tolerance) is not crossing.
bool ReachedThroughFreeSpace(const Psm& psm, const Vec2& r, const Vec2& q, double radius);

}  // namespace hallway::testing
