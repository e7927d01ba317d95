#include "engine/hypotheses/hypothesis_filter.h"

#include <gtest/gtest.h>

#include "engine/hypotheses/boundary_test_scenes.h"

#include <algorithm>

namespace hallway {
namespace {

using testing_scenes::Candidate;

// The filter's verdict on the cluster at y after `frames` frames that see
// the given boundaries from the origin, with no tracks (so every weighed
// cluster's evidence is its prior alone).
ClusterVerdict VerdictOn(double y, const std::vector<BoundaryCandidate>& seen, int frames) {
  BoundaryMap map;
  HypothesisFilter filter;
  for (int i = 0; i < frames; ++i) {
    FrameBoundaries f;
    f.candidates = seen;
    const auto merges = map.Add(i, f);
    filter.Step(map, merges, PinholeIntrinsics{}, TrackPairs{}, f.camera);
  }
  const auto verdicts = filter.Explain();
  for (const ClusterVerdict& v : verdicts)
    if (std::abs(map.Find(v.id)->offset - y) < 0.05 || std::abs(map.Find(v.id)->offset + y) < 0.05) return v;
  ADD_FAILURE() << "no cluster at y = " << y;
  return {};
}

TEST(EngineHypothesisFilter, ALineSeenOnlyThroughAnotherWallIsNoWall) {
  // A wall 1 m ahead, and a line 3 m ahead that every sighting saw through
  // it: the texture of that wall below the horizon, back-projected beyond it.
  const ClusterVerdict behind = VerdictOn(3.0, {Candidate(1.0, -3, 3), Candidate(3.0, -1, 1)}, 8);
  EXPECT_TRUE(behind.eligible);
  EXPECT_TRUE(behind.hidden);
  EXPECT_FALSE(behind.picked);
  const ClusterVerdict front = VerdictOn(1.0, {Candidate(1.0, -3, 3), Candidate(3.0, -1, 1)}, 8);
  EXPECT_TRUE(front.picked) << "the wall in front is one";
  EXPECT_FALSE(front.hidden);
}

TEST(EngineHypothesisFilter, ALineSeenPastTheEndOfANearerWallStaysAWall) {
  // The nearer wall covers only x in [2, 3]: the rays to the far line pass it.
  const ClusterVerdict far = VerdictOn(3.0, {Candidate(1.0, 2, 3), Candidate(3.0, -1, 1)}, 8);
  EXPECT_FALSE(far.hidden);
  EXPECT_TRUE(far.picked);
}

}  // namespace
}  // namespace hallway
