#include "engine/hypotheses/track_likelihood.h"

#include <gtest/gtest.h>

#include "engine/geometry/back_projection.h"

namespace hallway {
namespace {

// A camera 1 m up looking along +x, 4 frames of 0.1 m apart, and one point
// seen from both of its places (965 x 400, 82 degrees).
struct Motion {
  PinholeIntrinsics K = PinholeIntrinsics::Default();
  TrackPairs pairs;
  Motion() {
    pairs.frame_before = 0;
    pairs.T_world_before = CameraPoseOnRobot(Pose2{0.0, 0.0, 0.0}, CameraMount{});
    pairs.T_world_now = CameraPoseOnRobot(Pose2{0.4, 0.0, 0.0}, CameraMount{});
  }
  TrackPair Seen(const Vec3& p) const {
    return {*ProjectWorld(K, pairs.T_world_before.inverse(), p), *ProjectWorld(K, pairs.T_world_now.inverse(), p), 0};
  }
  double LogLikelihood(const Psm& psm, const TrackPair& pair, const LikelihoodOptions& o) const {
    return TrackScorer(K, pairs, o).LogLikelihood(PsmRayCaster(psm), pair);
  }
};

Psm With(std::vector<Wall> walls) {
  Psm psm;
  psm.walls = std::move(walls);
  return psm;
}

// Free space on the right of first -> second (engine/model/psm.h).
Wall Across(int id, double x) { return MakeWall(id, {{{{x, 2.0}, EndpointType::kOccluding}, {{x, -2.0}, EndpointType::kOccluding}}}); }
Wall LeftSide(int id, double y) { return MakeWall(id, {{{{-5.0, y}, EndpointType::kOccluding}, {{20.0, y}, EndpointType::kOccluding}}}); }

// A point on a corridor's end wall 14 m ahead, near the focus of expansion,
// moves 0.37 px less than a wall 7 m ahead would move it (sigma 1 px): with
// the outlier term alone for the empty model, the wall in front of it wins
// by 11 nats; with the empty model's ray marginalised beyond the range,
// the two explain it alike.
TEST(EngineTrackLikelihood, AWallInFrontOfWhatLiesBeyondTheRangeGainsNothingNearTheFocusOfExpansion) {
  const Motion m;
  const TrackPair far = m.Seen({14.0, 0.3, 1.3});
  LikelihoodOptions outlier_only;
  outlier_only.unmodeled_min_range = 0.0;
  const LikelihoodOptions beyond;  // the default: beyond 10 m
  ASSERT_GT(beyond.unmodeled_min_range, 0.0);
  EXPECT_GT(m.LogLikelihood(With({Across(0, 7.0)}), far, outlier_only) - m.LogLikelihood(With({}), far, outlier_only), 10.0);
  EXPECT_LT(std::abs(m.LogLikelihood(With({Across(0, 7.0)}), far, beyond) - m.LogLikelihood(With({}), far, beyond)), 0.5);
  // The wall where the point really is explains it best of all.
  EXPECT_GT(m.LogLikelihood(With({Across(0, 14.0)}), far, beyond), m.LogLikelihood(With({Across(0, 7.0)}), far, beyond));
}

// A point with parallax, on a side wall 5 m ahead above the horizon: "beyond
// 10 m" does not explain its motion, and the wall does, as before.
TEST(EngineTrackLikelihood, AWallThatTheMotionPlacesStillBeatsWhatLiesBeyondTheRange) {
  const Motion m;
  const TrackPair near = m.Seen({5.0, 1.5, 1.6});
  const LikelihoodOptions beyond;
  EXPECT_GT(m.LogLikelihood(With({LeftSide(0, 1.5)}), near, beyond) - m.LogLikelihood(With({}), near, beyond), 5.0);
}

}  // namespace
}  // namespace hallway
