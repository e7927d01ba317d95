#pragma once
// Steps 8 and 9 of the star (seed 3.2, docs/aos.md): which opportunities
// lie on one path, the unnavigable opportunity opposite every lone one, and
// the star's counter-clockwise order.

#include <algorithm>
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

// Orders each run of `items` (sorted by psi) whose psi lie each within
// `tie_angle` of the previous one by type, keeping the order within a type.
// A run is defined by the gaps between neighbours, which a mirror or a
// rotation keeps, so both give the same run and the same order within it.
template <typename T, typename Psi, typename Type>
void OrderTiesByType(std::vector<T>& items, double tie_angle, Psi psi_of, Type type_of) {
  for (std::size_t begin = 0; begin < items.size();) {
    std::size_t end = begin + 1;
    while (end < items.size() && psi_of(items[end]) - psi_of(items[end - 1]) <= tie_angle) ++end;
    std::stable_sort(items.begin() + static_cast<std::ptrdiff_t>(begin), items.begin() + static_cast<std::ptrdiff_t>(end),
                     [&](const T& a, const T& b) { return static_cast<int>(type_of(a)) < static_cast<int>(type_of(b)); });
    begin = end;
  }
}

// Step 9: the star, counter-clockwise by psi in (-pi, pi]; a run of
// opportunities each within kAosTieAngle of the previous one is a tie,
// ordered by type (then by psi); paths renumbered by first appearance, the
// first of each path "+".
Aos OrderedStar(const std::vector<AosGateway>& gateways);

}  // namespace hallway
