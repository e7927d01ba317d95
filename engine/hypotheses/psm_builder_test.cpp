#include "engine/hypotheses/psm_builder.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace hallway {
namespace {

// One frame seeing the boundary y = 1 from x = 0 to x = x_end (free space,
// the camera, below it) from `camera`; when `end_seen`, the evidence ends
// inside the image at the foot of a vertical edge.
FrameBoundaries Sighting(double x_end, Vec2 camera, bool end_seen) {
  BoundaryCandidate c;
  c.map = {{0, 1}, {x_end, 1}};
  c.range = 1.0;
  c.metres_per_pixel = 0.01;
  c.image = {{100, 150}, {400, 150}};
  c.end_inside[1] = end_seen;
  FrameBoundaries f;
  f.camera = camera;
  f.candidates = {c};
  if (end_seen) f.verticals.push_back({{{400, 60}, {400, 150}}, false, {}});
  return f;
}

// The x of the wall's far end after the frames' evidence.
double FarEnd(const std::vector<FrameBoundaries>& frames) {
  BoundaryMap map;
  for (std::size_t i = 0; i < frames.size(); ++i) map.Add(static_cast<int>(i), frames[i]);
  EXPECT_EQ(map.clusters().size(), 1u);
  const Psm psm = BuildPsm(map, {map.clusters().front().id});
  EXPECT_EQ(psm.walls.size(), 1u);
  if (psm.walls.empty() || psm.walls.front().segments.size() != 1) return -1.0;
  const WallSegment& s = psm.walls.front().segments.front();
  return std::max(s.first.p.x(), s.second.p.x());
}

TEST(EnginePsmBuilder, AWallEndsWhereItsVerticalEdgeWasSeenFromSeveralBearings) {
  // The union of the evidence reaches 3 m (one far, imprecise sighting);
  // three cameras saw the evidence end at 2.6 m under a vertical edge.
  const double x = FarEnd({Sighting(3.0, {0, 0}, false), Sighting(2.6, {0, 0}, true), Sighting(2.6, {1.5, -1}, true), Sighting(2.6, {2.5, -0.5}, true)});
  EXPECT_NEAR(x, 2.6, 0.02);
}

TEST(EnginePsmBuilder, SightingsFromOneBearingOrDisagreeingLeaveTheEndWhereTheEvidenceEnds) {
  // From one place the end of an occluded line and a wall's end look alike.
  EXPECT_NEAR(FarEnd({Sighting(3.0, {0, 0}, false), Sighting(2.6, {0, 0}, true), Sighting(2.6, {0, 0}, true), Sighting(2.6, {0, 0}, true)}),
              3.0, 0.02);
  // Where a nearer wall hides the line, the end moves with the camera.
  EXPECT_NEAR(FarEnd({Sighting(3.0, {0, 0}, false), Sighting(2.3, {0, 0}, true), Sighting(2.6, {1.5, -1}, true), Sighting(2.85, {2.5, -0.5}, true)}),
              3.0, 0.02);
}

}  // namespace
}  // namespace hallway
