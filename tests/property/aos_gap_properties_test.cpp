// Properties of the star against the knowledge it is extracted from (issue
// 11), over sampled worlds of every kind from the default ranges and from the
// rare ones (kRareRanges: acute forks down to the smallest accepted branch
// angle, exact right angles at any rotation, widths 0.9 - 5 m, stubs of a
// metre, jogs, two L turns joined by a short connector), at every node and at
// random free poses under complete knowledge, and at every frame of sampled
// sequences (knowledge accumulated by sim's TruthTracker, nothing rendered):
// navigable gateways lie in free space the knowledge allows, and one gap
// gives one opportunity (tests/property/aos_gap_checks.h).
//
// The default run is small; the sweep is sized by the environment:
//   HALLWAY_SWEEP_WORLDS=10000 HALLWAY_SWEEP_SEQUENCES=100
//     build/tests/hallway_property_tests --gtest_filter='AosGapSweep.*'
// (one command line).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "engine/aos/extract_aos.h"
#include "engine/core/error.h"
#include "engine/model/model_json.h"
#include "sim/frame_truth.h"
#include "sim/route.h"
#include "sim/sequence_writer.h"
#include "sim/trajectory.h"
#include "tests/property/aos_expected.h"
#include "tests/property/aos_gap_checks.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace hallway {
namespace {

using aos_testing::CheckGaps;
using aos_testing::GapViolations;
constexpr double kPi = std::numbers::pi;

double Uniform(std::uint64_t& state, double lo, double hi) {
  // splitmix64: a fixed, portable stream for the stress layouts.
  state += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return lo + (hi - lo) * static_cast<double>(z >> 11) / 9007199254740992.0;
}

GraphNode Node(int id, NodeKind kind, const Vec2& p) { return {id, kind, p}; }

// A junction at the origin with arms at the given headings (radians), each
// `length` long with its own width, rotated and moved by T.
WorldSpec Star(const std::string& layout, NodeKind kind, const std::vector<double>& headings, const std::vector<double>& widths,
               double length, const Rigid2& T) {
  WorldSpec spec;
  spec.layout = layout;
  spec.ceiling_height = 2.5;
  spec.graph.nodes.push_back(Node(0, kind, T * Vec2(0, 0)));
  for (std::size_t k = 0; k < headings.size(); ++k) {
    spec.graph.nodes.push_back(Node(static_cast<int>(k + 1), NodeKind::kDeadEnd, T * Vec2(length * UnitVector(headings[k]))));
    spec.graph.edges.push_back({0, static_cast<int>(k + 1), widths[k]});
  }
  return spec;
}

struct SweepResult {
  GapViolations v;
  long worlds = 0, refused = 0, stars = 0, sequences = 0, frames = 0;
};

void CheckWorldStars(const World& world, std::uint64_t seed, SweepResult& out) {
  const AosOptions o;
  std::vector<Pose2> poses;
  for (const GraphNode& n : world.spec.graph.nodes) poses.push_back({n.p.x(), n.p.y(), 0.3});
  // Random free poses inside the bounding box of the nodes.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const GraphNode& n : world.spec.graph.nodes)
    x0 = std::min(x0, n.p.x()), x1 = std::max(x1, n.p.x()), y0 = std::min(y0, n.p.y()), y1 = std::max(y1, n.p.y());
  std::uint64_t s = seed * 31 + 5;
  for (int k = 0, tries = 0; k < 6 && tries < 200; ++tries) {
    const Vec2 p(Uniform(s, x0 - 3, x1 + 3), Uniform(s, y0 - 3, y1 + 3));
    if (!world.free_space.Contains(p) || world.free_space.DistanceToBoundary(p) < 0.1) continue;
    poses.push_back({p.x(), p.y(), Uniform(s, -kPi, kPi)});
    ++k;
  }
  for (const Pose2& at : poses) {
    const GapViolations v = CheckGaps(world.truth, at, ExtractAos(world.truth, at, o));
    if (v.Properties() > 0 && out.v.first.empty())
      out.v.first = v.first + "\n  at " + std::to_string(at.x) + "," + std::to_string(at.y) + " in\n" + DumpJson(ToJson(world.spec));
    if (v.same_direction > 0 && std::getenv("HALLWAY_SWEEP_SHOW_SAME"))
      std::printf("same direction: %s\n  at %.6f,%.6f in %s\n", v.first_same.c_str(), at.x, at.y, DumpJson(ToJson(world.spec)).c_str());
    if (v.same_direction > 0 && out.v.first_same.empty())
      out.v.first_same = v.first_same + "\n  at " + std::to_string(at.x) + "," + std::to_string(at.y) + " in " + DumpJson(ToJson(world.spec));
    out.v.Add(v);
    ++out.stars;
  }
}

void CheckSequence(const World& world, std::uint64_t seed, int max_frames, SweepResult& out) {
  SequenceRequest request = ShortSequenceRequest();
  request.trajectory.max_frames = max_frames;
  const Route route = RouteFromText("auto", world.spec.graph, seed, "route");
  const Trajectory traj = PlanTrajectory(world.spec.graph, route, request.trajectory);
  TruthTracker tracker(world.truth, request.rig.intrinsics, request.truth);
  for (int i = 0; i < static_cast<int>(traj.frames().size()); ++i) {
    const Pose2& pose = traj.frames()[static_cast<std::size_t>(i)].pose;
    const FrameTruth truth = tracker.Step(i, pose, request.rig.CameraPose(pose));
    const GapViolations v = CheckGaps(truth.psm, pose, truth.aos);
    if (v.Properties() > 0 && out.v.first.empty())
      out.v.first = v.first + "\n  frame " + std::to_string(i) + " of the sequence (route auto, seed " + std::to_string(seed) + ") of\n" +
                    DumpJson(ToJson(world.spec));
    if (v.same_direction > 0 && std::getenv("HALLWAY_SWEEP_SHOW_SAME"))
      std::printf("same direction: %s\n  frame %d (route auto, seed %llu) at %.6f,%.6f,%.6f of %s\n  knowledge psm.json:\n%s\n", v.first_same.c_str(), i,
                  static_cast<unsigned long long>(seed), pose.x, pose.y, pose.theta, DumpJson(ToJson(world.spec)).c_str(),
                  DumpJson(ToJson(truth.psm)).c_str());
    if (v.same_direction > 0 && out.v.first_same.empty())
      out.v.first_same = v.first_same + "\n  frame " + std::to_string(i) + " (route auto, seed " + std::to_string(seed) + ") of " +
                         DumpJson(ToJson(world.spec));
    out.v.Add(v);
    ++out.frames;
  }
  ++out.sequences;
}

std::optional<World> Generate(const WorldSpec& spec) {
  try {
    return GenerateLayout(spec);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

long EnvCount(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v ? std::atol(v) : fallback;
}

// One sweep: n_worlds worlds (every kind, drawn from the default and the rare
// ranges of worlds/layout_ranges.h alternately) and n_sequences sequences
// over the same families.
SweepResult Sweep(long n_worlds, long n_sequences, int max_frames) {
  SweepResult r;
  const std::vector<std::string_view> kinds(std::begin(kLayoutKinds), std::end(kLayoutKinds));
  for (long i = 0; i < n_worlds; ++i) {
    const std::uint64_t seed = static_cast<std::uint64_t>(i / 2);
    const WorldSpec spec = SampleSpec(kinds[static_cast<std::size_t>(seed % kinds.size())], seed, i % 2 == 0 ? kDefaultRanges : kRareRanges);
    const auto world = Generate(spec);
    if (!world) {
      ++r.refused;
      continue;
    }
    ++r.worlds;
    CheckWorldStars(*world, seed, r);
  }
  for (long i = 0; i < n_sequences; ++i) {
    const std::uint64_t seed = static_cast<std::uint64_t>(i / 2);
    const WorldSpec spec = SampleSpec(kinds[static_cast<std::size_t>(seed % kinds.size())], seed, i % 2 == 0 ? kDefaultRanges : kRareRanges);
    const auto world = Generate(spec);
    if (!world) continue;
    CheckSequence(*world, seed, max_frames, r);
  }
  return r;
}

TEST(AosGapSweep, NavigableGatewaysInFreeSpaceAndOneGapOneOpportunity) {
  const long n_worlds = EnvCount("HALLWAY_SWEEP_WORLDS", 300), n_sequences = EnvCount("HALLWAY_SWEEP_SEQUENCES", 2);
  const int max_frames = static_cast<int>(EnvCount("HALLWAY_SWEEP_FRAMES", 120));
  const auto t0 = std::chrono::steady_clock::now();
  const SweepResult r = Sweep(n_worlds, n_sequences, max_frames);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("aos gap sweep: %ld worlds (%ld refused draws), %ld stars, %ld sequences, %ld frames in %.1f s\n"
              "  wall crossings %ld, not reached through free space %ld, duplicates %ld, same direction on different paths (not side by side) %ld\n",
              r.worlds, r.refused, r.stars, r.sequences, r.frames, s, r.v.wall_crossings, r.v.unreached, r.v.duplicates,
              r.v.same_direction);
  if (std::getenv("HALLWAY_SWEEP_SHOW_SAME")) std::printf("first same-direction pair: %s\n", r.v.first_same.c_str());
  EXPECT_EQ(r.v.wall_crossings, 0) << r.v.first;
  EXPECT_EQ(r.v.unreached, 0) << r.v.first;
  EXPECT_EQ(r.v.duplicates, 0) << r.v.first;
  EXPECT_EQ(r.v.same_direction, 0) << r.v.first_same;
}

// The complete-knowledge star at the centre of a Y has its signature at every
// pair of branch angles the worlds accept (30 - 165 deg), where the expected
// star is unambiguous: three observed, never a missing branch.
RC_GTEST_PROP(AosGapProperty, YSignatureAtEveryAcceptedBranchAngle, ()) {
  // Gaps in tenths of a degree, all three in [30, 165].
  const int d0 = *rc::gen::inRange(300, 1651);
  const int d1 = *rc::gen::inRange(std::max(300, 1950 - d0), std::min(1650, 3300 - d0) + 1);
  const double g0 = d0 * kPi / 1800, g1 = d1 * kPi / 1800;
  const double w = *rc::gen::inRange(90, 190) * 0.01;
  // Off the +-pi seam, where the expected star orders an arm at -pi first
  // and the extraction (psi in (-pi, pi]) last.
  const Rigid2 T{0, 0, *rc::gen::inRange(-1800, 1800) * kPi / 1800 + 0.0123};
  // The junction must fit in the field with the expected star's 0.3 m
  // margin: the corner of a gap g lies h / sin(g / 2) from the node. Beyond,
  // the mouths of two acute arms are rightly one exiting arc.
  const AosOptions field;
  for (double g : {g0, g1, 2 * kPi - g0 - g1}) RC_PRE(0.5 * w / std::sin(g / 2) <= field.field_radius - 0.3);
  const WorldSpec spec = Star("Y", NodeKind::kY, {0, g0, g0 + g1}, {w, w, w}, 12, T);
  RC_LOG() << DumpJson(ToJson(spec));
  const World world = GenerateLayout(spec);
  const AosOptions o;
  const auto expected = aos_testing::ExpectedJunctionStar(spec.graph, 0, o);
  RC_CLASSIFY(!expected, "ambiguous");
  const Aos aos = ExtractAos(world.truth, {spec.graph.nodes[0].p.x(), spec.graph.nodes[0].p.y(), 0}, o);
  int observed = 0;
  for (const Opportunity& op : aos.opportunities) observed += op.type == OpportunityType::kObserved;
  if (expected) {
    const std::string why = aos_testing::CompareStar(aos, *expected);
    if (!why.empty()) RC_FAIL(why + "\n" + aos_testing::Signature(aos));
    RC_ASSERT(observed == 3);
  }
}

}  // namespace
}  // namespace hallway
