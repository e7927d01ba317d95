#include "engine/aos/extract_aos.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/aos/anchored_gateways.h"
#include "engine/aos/aos_paths.h"
#include "engine/aos/aos_scene.h"
#include "engine/aos/exiting_gateways.h"
#include "engine/aos/robot_region.h"
#include "engine/aos/similar_gateways.h"
#include "engine/core/error.h"

namespace hallway {

bool AosOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  auto finite = [](double x) { return std::isfinite(x); };
  // Beyond 100 km (ten times the largest world) the gateway arithmetic overflows to NaN.
  if (!finite(field_radius) || field_radius <= 0 || field_radius > 1e5) return fail("field_radius: must be in (0, 100000] m");
  if (!finite(robot_width) || robot_width < 0) return fail("robot_width: must be >= 0");
  if (!finite(similar_gateway_angle) || similar_gateway_angle < 0 || similar_gateway_angle > std::numbers::pi)
    return fail("similar_gateway_angle: must be in [0, pi]");
  if (!finite(similar_gateway_offset) || similar_gateway_offset < 0) return fail("similar_gateway_offset: must be >= 0");
  if (!finite(exit_scan_step) || exit_scan_step < 0 || exit_scan_step > 0.5)
    return fail("exit_scan_step: must be in [0, 0.5] (0: exact)");
  if (!finite(min_exit_arc) || min_exit_arc < 0 || min_exit_arc >= std::numbers::pi) return fail("min_exit_arc: must be in [0, pi)");
  if (!finite(path_similarity_threshold) || path_similarity_threshold <= 0 || path_similarity_threshold > 1)
    return fail("path_similarity_threshold: must be in (0, 1]");
  if (!finite(perpendicular_tolerance) || perpendicular_tolerance < 0 || perpendicular_tolerance >= std::numbers::pi / 4)
    return fail("perpendicular_tolerance: must be in [0, pi/4)");
  if (!finite(max_gateway_length) || max_gateway_length <= 0) return fail("max_gateway_length: must be > 0");
  if (!finite(corner_tolerance) || corner_tolerance <= 0) return fail("corner_tolerance: must be > 0");
  if (!finite(epsilon) || epsilon <= 0 || epsilon > corner_tolerance) return fail("epsilon: must be in (0, corner_tolerance]");
  if (!finite(frontier_min_side) || frontier_min_side < 0 || frontier_min_side >= 1) return fail("frontier_min_side: must be in [0, 1)");
  if (!finite(edge_on_tolerance) || edge_on_tolerance < 0) return fail("edge_on_tolerance: must be >= 0");
  if (!finite(exit_min_tangent) || exit_min_tangent < 0 || exit_min_tangent >= 1) return fail("exit_min_tangent: must be in [0, 1)");
  if (!finite(pocket_inset) || pocket_inset < 0) return fail("pocket_inset: must be >= 0");
  if (!finite(reach_inset) || reach_inset < 0) return fail("reach_inset: must be >= 0");
  return true;
}

Aos ExtractAos(const Psm& psm, const Pose2& robot, const AosOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) ThrowInputError("aos options", why);
  const AosScene scene(psm, robot, options);                  // 1. the field and the walls
  std::vector<AosGateway> gateways = AnchoredGateways(scene);  // 2 - 4. anchored gateways, p2, types
  RemoveSimilarGateways(scene, gateways);                      // 5. one way found twice
  RemoveRaysIntoObservedMouths(scene, gateways);
  RemoveCrossingGateways(scene, gateways);                     // 6. the robot's region
  KeepRobotRegion(scene, gateways);
  RemoveWaysInSeries(scene, gateways);
  for (const AosGateway& e : ExitingGateways(scene, gateways)) gateways.push_back(e);  // 7. exiting
  const int paths = MatchPaths(FindPathCandidates(scene, gateways), gateways);        // 8. paths (eq. 6)
  AddUnnavigableOpposites(scene, paths, gateways);
  return OrderedStar(gateways);                                // 9. CCW order
}

}  // namespace hallway
