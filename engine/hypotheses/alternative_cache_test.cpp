#include "engine/hypotheses/alternative_cache.h"

#include <gtest/gtest.h>

#include "engine/hypotheses/boundary_test_scenes.h"

#include <numbers>

namespace hallway {
namespace {

using testing_scenes::Candidate;

// A map of two walls ahead of a camera facing +y (the far one wider), and
// the tracks of points on both walls and the ground over a 0.2 m step.
struct Scene {
  BoundaryMap map;
  TrackPairs pairs;
  Scene() {
    FrameBoundaries f;
    f.candidates = {Candidate(2.0, -1.5, 1.5), Candidate(3.0, -3.0, 3.0)};
    for (int i = 0; i < 4; ++i) map.Add(i, f);
    const CameraMount mount;
    pairs.frame_before = 0;
    pairs.T_world_before = CameraPoseOnRobot({0, 0, std::numbers::pi / 2}, mount);
    pairs.T_world_now = CameraPoseOnRobot({0, 0.2, std::numbers::pi / 2}, mount);
    const PinholeIntrinsics K;
    int id = 0;
    auto track = [&](const Vec3& p) {
      const auto before = K.Project(pairs.T_world_before.inverse() * p), now = K.Project(pairs.T_world_now.inverse() * p);
      if (before && now) pairs.pairs.push_back({*before, *now, id++});
    };
    for (double z = 0.2; z < 1.9; z += 0.4)
      for (double x = -1.2; x <= 1.2; x += 0.6) track({x, 2.0, z});  // the near wall
    for (double z = 0.2; z < 1.9; z += 0.4)
      for (double x : {-2.8, -2.6, 2.6, 2.8}) track({x, 3.0, z});  // the far wall, past the near one's ends
    for (double y = 0.8; y < 1.9; y += 0.3)
      for (double x = -0.6; x <= 0.6; x += 0.3) track({x, y, 0.0});  // the ground
  }
  std::vector<int> Ids() const {
    std::vector<int> ids;
    for (const LineCluster& c : map.clusters()) ids.push_back(c.id);
    return ids;
  }
};

TEST(EngineAlternativeCache, BuildsEachWallSetOnceAndScoresAsAFreshScoreWould) {
  const Scene scene;
  const std::vector<int> ids = scene.Ids();
  ASSERT_EQ(ids.size(), 2u);
  const PinholeIntrinsics K;
  const LikelihoodOptions likelihood;
  const Refutations none;
  AlternativeCache cache(scene.map, {}, K, scene.pairs, likelihood, none);
  // Every other pair, then all of them, under the near wall alone and both.
  std::vector<std::size_t> odd, all;
  TrackPairs odd_pairs = scene.pairs;
  odd_pairs.pairs.clear();
  for (std::size_t i = 0; i < scene.pairs.pairs.size(); ++i) {
    all.push_back(i);
    if (i % 2) odd.push_back(i), odd_pairs.pairs.push_back(scene.pairs.pairs[i]);
  }
  for (const std::vector<int>& walls : {std::vector<int>{ids[0]}, ids}) {
    const Psm fresh = BuildPsm(scene.map, walls, {});
    EXPECT_EQ(cache.LogLikelihood(walls, odd), TrackLogLikelihood(fresh, K, odd_pairs, likelihood));
    EXPECT_EQ(cache.LogLikelihood(walls, all), TrackLogLikelihood(fresh, K, scene.pairs, likelihood));
    EXPECT_EQ(cache.PsmOf(walls).walls.size(), fresh.walls.size());
  }
  EXPECT_EQ(cache.size(), 2u) << "each wall set is built once";
  // The far wall explains the tracks seen past the near one's ends.
  EXPECT_GT(cache.LogLikelihood(ids, all), cache.LogLikelihood({ids[0]}, all) + 10.0);
}

}  // namespace
}  // namespace hallway
