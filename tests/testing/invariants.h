#pragma once
// The invariants of the models, as plain functions that return what is
// violated (no GoogleTest): the tests report them through GoogleTest
// (tests/testing/aos_checks.h, model_checks.h) and `hallway sweep` records
// them as the verdicts of its truth checks. One definition of each rule.

#include <string>
#include <vector>

#include "engine/aos/extract_aos.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway::testing {

// One broken invariant: `rule` a short stable name (e.g. "found-twice",
// "psm-invalid"), the key failures are counted by; `detail` the message for
// people, naming the element and its numbers.
struct Violation {
  std::string rule;
  std::string detail;
};

// ValidatePsm's verdict as a violation of rule "psm-invalid" (none when valid).
std::vector<Violation> PsmViolations(const Psm& psm);

// Every invariant of a star extracted from `psm` at `robot`; the rules are
// listed at ExpectAosInvariants (tests/testing/aos_checks.h). Empty when all hold.
std::vector<Violation> AosInvariantViolations(const Psm& psm, const Pose2& robot, const Aos& aos, const AosOptions& options = {});

// True when the segment p-q crosses a wall segment of `psm` properly
// (touching at a corner, within the AOS corner tolerance 1e-4 m, is not crossing).
bool CrossesAWall(const Psm& psm, const Vec2& p, const Vec2& q);

// The point that stands for a gateway seen from r: its centre, or for an
// undetermined gateway the point 0.3 m from p1 along it on the side that the
// sight line from r reaches without crossing a wall of `knowledge`.
Vec2 GatewayPoint(const Psm& knowledge, const Vec2& r, const Gateway& g);

// True when two gateways that point the same way lead into ways that an
// observed wall separates: the line joining the points 1 m beyond each
// (GatewayPoint + 1 m along psi) crosses a wall of `knowledge`. Two
// openings side by side, not one way found twice (two beginnings on either
// side of a thin block, the block's walls cut by the edge of what is seen).
bool WaysSeparatedByAWall(const Psm& knowledge, const Vec2& r, const Gateway& a, const Gateway& b);

}  // namespace hallway::testing
