#pragma once
// Reusable invariant checkers for unit, property and end-to-end tests.
// Each reports through GoogleTest (non-fatal) and returns whether it held,
// so RapidCheck properties can RC_ASSERT on the result.

#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway::testing {

// ValidatePsm holds, and every wall's segments have free space on their right.
bool ExpectValidPsm(const Psm& psm);

// Two models are the same up to `tolerance` metres / radians: same wall ids,
// lines, segments and endpoint types.
bool ExpectPsmNear(const Psm& actual, const Psm& expected, double tolerance = 1e-9);

}  // namespace hallway::testing
