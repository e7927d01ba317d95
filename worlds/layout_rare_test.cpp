// The rare ranges of the sampler (worlds/layout_ranges.h, kRareRanges): every
// draw generates, the draws reach what the default ranges never make (acute
// forks, near-straight bends, exact right angles, widths 0.9 - 5 m, jogs,
// connected turns, short dead ends), and the default ranges are untouched.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/model/model_json.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace hallway {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// The angles (degrees, CCW gaps) between the edges at node 0.
std::vector<double> GapsAtNode0(const WorldSpec& spec) {
  const GraphNode& c = spec.graph.nodes[0];
  std::vector<double> a;
  for (int id : spec.graph.Neighbours(c.id)) {
    const Vec2 d = spec.graph.FindNode(id)->p - c.p;
    a.push_back(std::atan2(d.y(), d.x()));
  }
  std::sort(a.begin(), a.end());
  std::vector<double> gaps;
  for (std::size_t i = 0; i < a.size(); ++i)
    gaps.push_back((i + 1 < a.size() ? a[i + 1] - a[i] : a[0] + 2 * std::numbers::pi - a[i]) * kDeg);
  return gaps;
}

TEST(WorldsRareRanges, EveryDrawGeneratesAndReachesTheRareCases) {
  double min_y_gap = 360, max_l_angle = 0, min_width = 10, max_width = 0, min_dead_end = 100;
  int right_angles = 0, jogs = 0, turns = 0, lattices = 0;
  for (std::string_view kind : kLayoutKinds) {
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      const WorldSpec spec = SampleSpec(kind, seed, kRareRanges);
      EXPECT_NO_THROW((void)GenerateLayout(spec)) << kind << " " << seed;
      for (const GraphEdge& e : spec.graph.edges) min_width = std::min(min_width, e.width), max_width = std::max(max_width, e.width);
      const std::vector<double> gaps = GapsAtNode0(spec);
      if (kind == "Y") min_y_gap = std::min(min_y_gap, *std::min_element(gaps.begin(), gaps.end()));
      if (kind == "L") max_l_angle = std::max(max_l_angle, std::min(gaps[0], gaps[1]));
      if (kind == "L" || kind == "T" || kind == "plus")
        for (double g : gaps) right_angles += std::abs(g - 90) < 1e-9;
      if (kind == "deadend") min_dead_end = std::min(min_dead_end, (spec.graph.nodes[1].p - spec.graph.nodes[0].p).norm());
      if (kind == "network") {
        const std::size_t n = spec.graph.edges.size();
        jogs += n == 5, turns += n == 3, lattices += n >= 7;
      }
    }
  }
  EXPECT_LT(min_y_gap, 40);
  EXPECT_GT(max_l_angle, 160);  // a bend of under 20 degrees
  EXPECT_LT(min_width, 1.2);
  EXPECT_GT(max_width, 4.5);
  EXPECT_LT(min_dead_end, 3);
  EXPECT_GT(right_angles, 20);
  EXPECT_GT(jogs, 5);
  EXPECT_GT(turns, 5);
  EXPECT_GT(lattices, 5);
}

TEST(WorldsRareRanges, DefaultRangesDrawAsBefore) {
  for (std::string_view kind : kLayoutKinds)
    for (std::uint64_t seed : {0u, 1u, 29u, 59060u}) {
      EXPECT_EQ(DumpJson(ToJson(SampleSpec(kind, seed))), DumpJson(ToJson(SampleSpec(kind, seed, kDefaultRanges))));
      EXPECT_NE(DumpJson(ToJson(SampleSpec(kind, seed))), DumpJson(ToJson(SampleSpec(kind, seed, kRareRanges))));
    }
}

}  // namespace
}  // namespace hallway
