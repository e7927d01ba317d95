#pragma once
// Steps 8 and 9 of the star (seed 3.2, docs/aos.md): which opportunities
// lie on one path, the unnavigable opportunity opposite every lone one, and
// the star's counter-clockwise order.

#include <vector>

#include "engine/aos/aos_gateway.h"
#include "engine/aos/aos_scene.h"

namespace hallway {

// Eq. 6: sim(g_i, g_j) = -cos(psi_i - psi_j) max(0, l_ij / l_i), with l_ij
// the signed distance from g_i's line back (along -psi_i) to g_j's centre
// and l_i the extent, along psi_i, of the box of all gateways behind g_i's
// line (taken in psi_i's frame, so a rotation of the map changes nothing).
// The candidates of i are the j with sim >= path_similarity_threshold.
struct PathCandidates {
  std::vector<int> count;  // candidates of each gateway
  std::vector<int> only;   // the last candidate found (the only one when count is 1)
};
PathCandidates FindPathCandidates(const AosScene& scene, const std::vector<AosGateway>& gateways);

// The seed's unambiguous match: i and j share a path only when each is the
// other's only candidate; every other gateway is alone on its path. Sets
// every gateway's path (0, 1, ... in order of first match) and returns the
// number of paths.
int MatchPaths(const PathCandidates& candidates, std::vector<AosGateway>& gateways);

// The unnavigable opposite of a lone gateway: psi + pi, on the lone
// gateway's path, p2 undetermined; its gateway a marker point, where the
// line from the lone gateway's centre along -psi meets the first wall
// within 2 field_radius + max_gateway_length, or that far along the line
// when no wall is met (the obstacle is beyond what the field can say). The
// marker depends on the lone gateway alone, never on where the robot stands
// in its region (docs/aos.md, step 8). Scoring compares type, psi and
// pairing, not the marker.
AosGateway UnnavigableOpposite(const AosScene& scene, const AosGateway& lone);

// Appends the unnavigable opposite of every gateway alone on its path.
void AddUnnavigableOpposites(const AosScene& scene, int paths, std::vector<AosGateway>& gateways);

// Step 9: the star, counter-clockwise by psi in (-pi, pi]; a run of
// opportunities each within kAosTieAngle of the previous one is a tie,
// ordered by type (then by psi); paths renumbered by first appearance, the
// first of each path "+".
Aos OrderedStar(const std::vector<AosGateway>& gateways);

}  // namespace hallway
