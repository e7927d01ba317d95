#pragma once
// Reusable checks of an Action Opportunity Star against the model it was
// extracted from, for unit, property and end-to-end tests. Each reports
// through GoogleTest (non-fatal) and returns whether it held, so RapidCheck
// properties can RC_ASSERT on the result.

#include <vector>

#include "engine/aos/extract_aos.h"
#include "engine/model/aos.h"
#include "engine/model/psm.h"

namespace hallway::testing {

// The invariants every star holds for any valid Psm and pose:
//  - opportunities counter-clockwise by psi (ties allowed: an unnavigable
//    one may share psi with an unpaired one), psi in (-pi, pi];
//  - path ids 0 .. paths-1, each path one or two opportunities, two on one
//    path in opposite directions with travel directions more than 90 degrees
//    apart; an unnavigable one has a navigable partner exactly opposite
//    (so at most one unnavigable per path); no two opportunities of one
//    type on different paths with psi within 3 degrees and gateways closer
//    than options.robot_width (one way found twice; parallel gateways
//    farther apart can be distinct side branches);
//  - psi of a navigable one points away from the robot (an unnavigable
//    one's gateway only marks the obstacle); every gateway lies in free space (it
//    crosses no wall, and the robot reaches its centre through free space,
//    ReachedThroughFreeSpace: in sight or round wall corners, never behind
//    a wall);
//  - observed: p2 set, partially observed: p2 undetermined; determined
//    navigable gateways are at least options.robot_width wide;
//  - types agree with the anchor: observed / partially observed gateways
//    start at a dihedral or occluding endpoint within the field, potential /
//    beginning ones at an indefinite one, potential exactly when the robot
//    is on the right of p1 -> p2 (the observed side);
//  - exiting gateways start on a wall segment or another gateway and are
//    perpendicular to it.
bool ExpectAosInvariants(const Psm& psm, const Pose2& robot, const Aos& aos, const AosOptions& options = {});

// The area centroid of a simple polygon (either orientation); its first
// vertex when the area is (nearly) zero.
Vec2 PolygonCentroid(const std::vector<Vec2>& polygon);

// The opportunity whose travel direction is nearest psi (by angle), or
// none in an empty star; of a tie (within kAosTieAngle) the navigable one.
// At a plus of two corridors too acute for eq. 6 to pair them (rare plus
// seed 146464958653829846, 4 paths) each arm's observed opportunity has the
// unnavigable opposite of the facing arm's path pointing its way, a
// rounding (4e-16 rad) apart, and that unnavigable one is not the arm's.
const Opportunity* NearestByPsi(const Aos& aos, double psi);

// The complete-knowledge Psm of a simple polygon of free space given
// counter-clockwise: one wall per line (collinear edges with free space on
// the same side share it); convex corners dihedral, reflex ones occluding,
// as in generated truth. Wall ids from first_id.
Psm PsmFromPolygon(const std::vector<Vec2>& outer_ccw, int first_id = 0);

}  // namespace hallway::testing
