// Uses the installed hallway::engine: a corridor's Psm, checked and turned
// into its AOS. Exit 0 when the star has the corridor's two opportunities.
#include <cstdio>

#include "engine/aos/extract_aos.h"
#include "engine/model/psm.h"

int main() {
  using namespace hallway;
  // A straight corridor along x, 2 m wide, 20 m long: free space is on the
  // right of each segment (first -> second).
  Psm psm;
  psm.walls.push_back(MakeWall(1, {WallSegment{{Vec2(-10, 1), EndpointType::kOccluding}, {Vec2(10, 1), EndpointType::kOccluding}}}));
  psm.walls.push_back(MakeWall(2, {WallSegment{{Vec2(10, -1), EndpointType::kOccluding}, {Vec2(-10, -1), EndpointType::kOccluding}}}));
  if (const auto why = ValidatePsm(psm)) {
    std::fprintf(stderr, "consumer: invalid psm: %s\n", why->c_str());
    return 1;
  }
  const Aos aos = ExtractAos(psm, Pose2{0, 0, 0});
  std::printf("consumer: %zu opportunities\n", aos.opportunities.size());
  return aos.opportunities.size() == 2 ? 0 : 1;
}
