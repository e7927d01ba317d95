#include "engine/hypotheses/boundary_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace hallway {
namespace {

// A candidate from map point a to b (free space on its right), seen whole.
BoundaryCandidate Candidate(Vec2 a, Vec2 b) {
  BoundaryCandidate c;
  c.map = {a, b};
  c.range = 1.0;
  c.metres_per_pixel = 0.01;
  return c;
}

FrameBoundaries Frame(std::vector<BoundaryCandidate> candidates) {
  FrameBoundaries f;
  f.candidates = std::move(candidates);
  return f;
}

TEST(EngineBoundaryMap, PiecesOfOneLineSeenInTwoFramesAreOneCluster) {
  BoundaryMap map;
  map.Add(0, Frame({Candidate({0, 1}, {2, 1})}));
  const auto merges = map.Add(1, Frame({Candidate({1.5, 1.01}, {4, 1.01})}));
  EXPECT_TRUE(merges.empty()) << "the second piece joins the cluster directly";
  ASSERT_EQ(map.clusters().size(), 1u);
  const LineCluster& c = map.clusters().front();
  EXPECT_EQ(c.frames, 2);
  ASSERT_EQ(c.support.size(), 1u);
  EXPECT_NEAR(c.support.front().length(), 4.0, 0.02);
  EXPECT_NEAR(c.Distance({0, 0}), 1.0, 0.02) << "free space (the camera's side) is on the positive side";
}

// A cluster counts the candidates it took whose two sides looked alike in
// the image, and those seen as a band's top, beside all it took.
TEST(EngineBoundaryMap, AClusterCountsItsSightingsWithBothSidesAlikeAndAsABandsTop) {
  BoundaryMap map;
  BoundaryCandidate alike = Candidate({0, 1}, {2, 1});
  alike.sides_alike = true;
  BoundaryCandidate top = Candidate({0, 1}, {2, 1});
  top.band_top = true;
  map.Add(0, Frame({alike}));
  map.Add(1, Frame({alike}));
  map.Add(2, Frame({Candidate({0, 1}, {2, 1})}));
  map.Add(3, Frame({top}));
  ASSERT_EQ(map.clusters().size(), 1u);
  EXPECT_EQ(map.clusters().front().observations, 4);
  EXPECT_EQ(map.clusters().front().alike_observations, 2);
  EXPECT_EQ(map.clusters().front().band_top_observations, 1);
}

TEST(EngineBoundaryMap, ALinesEndErrorShrinksWithItsDepthErrorAndItsSightings) {
  // 2 m seen at 1 cm a pixel row weighs 2 / 0.01^2: the fit's offset error
  // is 1 / sqrt(20000), doubled at the ends.
  BoundaryMap map;
  map.Add(0, Frame({Candidate({0, 1}, {2, 1})}));
  const double one = map.clusters().front().EndSigma();
  EXPECT_NEAR(one, 2.0 / std::sqrt(20000.0), 1e-9);
  for (int i = 1; i < 4; ++i) map.Add(i, Frame({Candidate({0, 1}, {2, 1})}));
  EXPECT_NEAR(map.clusters().front().EndSigma(), one / 2, 1e-9) << "four sightings halve it";
  BoundaryCandidate far = Candidate({0, 5}, {2, 5});
  far.metres_per_pixel = 0.1;
  BoundaryMap far_map;
  far_map.Add(0, Frame({far}));
  EXPECT_NEAR(far_map.clusters().front().EndSigma(), 10 * one, 1e-9) << "rows ten times as deep";
  EXPECT_TRUE(std::isinf(LineCluster{}.EndSigma())) << "no evidence, no line";
}

TEST(EngineBoundaryMap, AParallelLineBehindAndTheOppositeSideAreClustersOfTheirOwn) {
  BoundaryMap map;
  map.Add(0, Frame({Candidate({0, 1}, {2, 1}), Candidate({0, 1.3}, {2, 1.3}), Candidate({2, 1.1}, {0, 1.1})}));
  EXPECT_EQ(map.clusters().size(), 3u) << "0.3 m behind, and free space on the other side, are other lines";
}

// Free normals at angles just either side of +-pi are 0.02 rad apart: the
// association must see them as neighbours, not as 2 pi apart.
TEST(EngineBoundaryMap, DirectionsEitherSideOfPiAssociate) {
  BoundaryMap map;
  map.Add(0, Frame({Candidate({1.0, 2}, {1.02, 0})}));  // free normal angle -pi + 0.01
  const auto merges = map.Add(1, Frame({Candidate({1.02, 2}, {1.0, 0})}));  // +pi - 0.01
  EXPECT_TRUE(merges.empty()) << "joined at once, not made a cluster and merged after";
  EXPECT_EQ(map.clusters().size(), 1u);
}

TEST(EngineBoundaryMap, ClustersAreFoundById) {
  BoundaryMap map;
  map.Add(0, Frame({Candidate({0, 1}, {2, 1}), Candidate({0, 3}, {2, 3}), Candidate({0, 5}, {2, 5})}));
  ASSERT_EQ(map.clusters().size(), 3u);
  for (std::size_t i = 1; i < map.clusters().size(); ++i) EXPECT_LT(map.clusters()[i - 1].id, map.clusters()[i].id);
  for (const LineCluster& c : map.clusters()) EXPECT_EQ(map.Find(c.id), &c);
  EXPECT_EQ(map.Find(99), nullptr);
  EXPECT_EQ(map.Find(-1), nullptr);
}

// Every end seen inside the image is kept (the boundary was seen up to
// there); only one at the foot of a vertical image edge can be a wall's own
// end. An end cut by the image border is not kept.
TEST(EngineBoundaryMap, EndsSeenInsideTheImageAreKeptAndMarkedWhereAVerticalEdgeRises) {
  BoundaryCandidate c = Candidate({0, 1}, {2, 1});
  c.end_inside[0] = c.end_inside[1] = true;
  c.image = {{100, 300}, {400, 320}};
  BoundaryCandidate cut = Candidate({0, 1.5}, {2, 1.5});  // another line, its ends at the border
  VerticalEdge v;
  v.image = {{401, 150}, {402, 321}};  // its lower end at the candidate's end b
  FrameBoundaries f = Frame({c, cut});
  f.verticals.push_back(v);
  BoundaryMap map;
  map.Add(0, f);
  ASSERT_EQ(map.clusters().size(), 2u);
  const LineCluster& cluster = map.clusters().front();
  ASSERT_EQ(cluster.ends.size(), 2u);
  EXPECT_FALSE(cluster.ends.front().is_second);
  EXPECT_FALSE(cluster.ends.front().at_vertical) << "end a has no vertical edge";
  EXPECT_NEAR(cluster.ends.front().s, cluster.Coordinate({0, 1}), 1e-9);
  EXPECT_TRUE(cluster.ends.back().is_second);
  EXPECT_TRUE(cluster.ends.back().at_vertical);
  EXPECT_NEAR(cluster.ends.back().s, cluster.Coordinate({2, 1}), 1e-9);
  EXPECT_TRUE(map.clusters().back().ends.empty());
}

// Where a corner's two faces look alike LSD finds no vertical edge at a
// nearer wall's end, but the floor line of the wall beyond comes out from
// behind it, higher in the same image column: that end is a wall's end too.
// A baseboard's top edge, just above the foot and a little behind it on the
// map, and a boundary below the end (nearer) are not.
TEST(EngineBoundaryMap, AnEndWithAFartherBoundaryComingOutAboveItIsAtAVerticalEdge) {
  BoundaryCandidate near = Candidate({0, 1}, {2, 1});  // camera at the origin: its end b 2.24 m away
  near.end_inside[1] = true;
  near.image = {{100, 300}, {400, 320}};
  auto ends_at_vertical = [&](const BoundaryCandidate& other, const BoundaryMapOptions& options = {}) {
    BoundaryMap map(options);
    map.Add(0, Frame({near, other}));
    const LineCluster* c = map.Find(0);
    return c && c->ends.size() == 1 && c->ends.front().at_vertical;
  };
  BoundaryCandidate beyond = Candidate({2, 4}, {5, 4});  // 4.5 m away where it comes out
  beyond.image = {{410, 250}, {700, 250}};
  EXPECT_TRUE(ends_at_vertical(beyond));
  BoundaryCandidate elsewhere = beyond;
  elsewhere.image = {{450, 250}, {700, 250}};  // 50 pixels to the side: no edge of the near wall
  EXPECT_FALSE(ends_at_vertical(elsewhere));
  BoundaryCandidate below = beyond;
  below.image = {{410, 350}, {700, 350}};  // lower in the image than the end
  EXPECT_FALSE(ends_at_vertical(below));
  BoundaryCandidate baseboard_top = Candidate({0, 1.2}, {2.05, 1.2});  // 2.37 m away: less than 0.3 of the range behind
  baseboard_top.image = {{100, 292}, {401, 312}};
  EXPECT_FALSE(ends_at_vertical(baseboard_top));
  BoundaryMapOptions off;
  off.jump_join_px = 0;
  EXPECT_FALSE(ends_at_vertical(beyond, off)) << "the cue turned off";
}

TEST(EngineBoundaryMap, EndSightingsStaySortedAlongTheLineAndAreFoundByPlace) {
  // The evidence of one line ends under a vertical edge at x = 3, 1 and 2,
  // in that order of frames.
  BoundaryMap map;
  int frame = 0;
  for (double x : {3.0, 1.0, 2.0}) {
    BoundaryCandidate c = Candidate({x - 1.0, 1}, {x, 1});
    c.end_inside[1] = true;
    c.image = {{100, 300}, {400, 320}};
    FrameBoundaries f = Frame({c});
    f.verticals.push_back({{{400, 150}, {400, 320}}, false, {}});
    map.Add(frame++, f);
  }
  ASSERT_EQ(map.clusters().size(), 1u);
  const LineCluster& cluster = map.clusters().front();
  ASSERT_EQ(cluster.ends.size(), 3u);
  EXPECT_TRUE(std::is_sorted(cluster.ends.begin(), cluster.ends.end(), [](const EndSighting& a, const EndSighting& b) { return a.s < b.s; }));
  const auto near = cluster.EndsNear(cluster.Coordinate({2, 1}), 0.5);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near.front().frame, 2);
  EXPECT_EQ(cluster.EndsNear(cluster.Coordinate({2, 1}), 1.01).size(), 3u);
}

TEST(EngineBoundaryMap, IntervalsJoinAcrossSmallGaps) {
  std::vector<Interval> v;
  AddInterval(&v, {0, 1}, 0.3);
  AddInterval(&v, {2, 3}, 0.3);
  ASSERT_EQ(v.size(), 2u);
  AddInterval(&v, {1.2, 1.8}, 0.3);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_DOUBLE_EQ(v.front().lo, 0);
  EXPECT_DOUBLE_EQ(v.front().hi, 3);
}

TEST(EngineBoundaryMap, SubtractingIntervalsSplitsTrimsAndDropsWhatTheyCover) {
  const std::vector<Interval> from{{0, 4}, {5, 6}, {7, 8}};
  const std::vector<Interval> left = Subtract(from, {{1, 2}, {3.5, 5.5}, {7, 8}});
  ASSERT_EQ(left.size(), 3u);
  EXPECT_EQ(left[0].lo, 0.0);
  EXPECT_EQ(left[0].hi, 1.0);
  EXPECT_EQ(left[1].lo, 2.0);
  EXPECT_EQ(left[1].hi, 3.5);
  EXPECT_EQ(left[2].lo, 5.5);
  EXPECT_EQ(left[2].hi, 6.0);
  EXPECT_EQ(Subtract(from, {}).size(), 3u);
}

}  // namespace
}  // namespace hallway
