// `hallway bench aos`: the median time of one ExtractAos call on one thread
// at the centre of a plus junction and at the junctions of a generated
// network of about 20 walls (the target: under 20 microseconds), and
// the worlds per second of the property tests' loop (generate a world's
// layout and truth, extract the star at every node, check its order and
// paths).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/aos/extract_aos.h"
#include "engine/core/error.h"
#include "engine/core/json_reader.h"
#include "tools/benches.h"
#include "worlds/generate.h"

namespace hallway::tools {
namespace {

using Clock = std::chrono::steady_clock;

// Median and minimum of `batches` batches of `per_batch` calls, in microseconds per call.
template <typename F>
std::pair<double, double> MicrosPerCall(int batches, int per_batch, F&& f) {
  std::vector<double> us;
  us.reserve(batches);
  for (int b = 0; b < batches; ++b) {
    const auto t0 = Clock::now();
    for (int i = 0; i < per_batch; ++i) f(i);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / per_batch);
  }
  std::sort(us.begin(), us.end());
  return {us[us.size() / 2], us.front()};
}

// The light check of the loop: CCW order and one or two per path.
bool Plausible(const Aos& aos) {
  std::vector<int> members(aos.paths, 0);
  for (std::size_t i = 0; i < aos.opportunities.size(); ++i) {
    const Opportunity& o = aos.opportunities[i];
    if (i > 0 && !InStarOrder(aos.opportunities[i - 1], o)) return false;
    if (o.path < 0 || o.path >= aos.paths) return false;
    ++members[o.path];
  }
  for (int m : members)
    if (m < 1 || m > 2) return false;
  return true;
}

std::vector<Pose2> JunctionPoses(const World& w) {
  std::vector<Pose2> poses;
  for (const GraphNode& n : w.spec.graph.nodes)
    if (n.kind != NodeKind::kDeadEnd) poses.push_back({n.p.x(), n.p.y(), 0.0});
  return poses;
}

}  // namespace

int BenchAos(const BenchArgs& args) {
  const int batches = args.repetitions > 0 ? args.repetitions : 200;
  const int per_batch = 100;
  const AosOptions options;
  volatile std::size_t sink = 0;

  const World plus = GenerateLayout(SampleSpec("plus", 1));
  const std::vector<Pose2> plus_at = JunctionPoses(plus);
  const auto plus_us = MicrosPerCall(batches, per_batch, [&](int) { sink = sink + ExtractAos(plus.truth, plus_at[0], options).opportunities.size(); });

  // The network seed whose truth has the wall count nearest 20.
  std::uint64_t best_seed = 1;
  std::size_t best_walls = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const std::size_t walls = GenerateLayout(SampleSpec("network", seed)).truth.walls.size();
    if (best_walls == 0 || std::abs(static_cast<long>(walls) - 20) < std::abs(static_cast<long>(best_walls) - 20)) {
      best_walls = walls;
      best_seed = seed;
    }
  }
  const World net = GenerateLayout(SampleSpec("network", best_seed));
  const std::vector<Pose2> net_at = JunctionPoses(net);
  const auto net_us = MicrosPerCall(batches, per_batch, [&](int i) {
    sink = sink + ExtractAos(net.truth, net_at[static_cast<std::size_t>(i) % net_at.size()], options).opportunities.size();
  });

  // The property loop: every kind, consecutive seeds, for about 2 seconds.
  const char* kinds[] = {"corridor", "L", "T", "plus", "Y", "deadend", "network"};
  std::size_t worlds = 0, stars = 0, implausible = 0;
  const auto t0 = Clock::now();
  double seconds = 0;
  for (std::uint64_t seed = 1; seconds < 2.0; ++seed) {
    for (const char* kind : kinds) {
      const World w = GenerateLayout(SampleSpec(kind, seed));
      for (const GraphNode& n : w.spec.graph.nodes) {
        const Aos aos = ExtractAos(w.truth, {n.p.x(), n.p.y(), 0.0}, options);
        implausible += Plausible(aos) ? 0 : 1;
        ++stars;
      }
      ++worlds;
    }
    seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const double worlds_per_s = worlds / seconds;

  std::printf("bench aos: one thread, %d batches of %d calls; microseconds per ExtractAos call (median / min)\n", batches, per_batch);
  std::printf("  plus junction (%zu walls, %zu segments), at its centre:            %7.2f / %7.2f us\n", plus.truth.walls.size(),
              plus.truth.SegmentCount(), plus_us.first, plus_us.second);
  std::printf("  network seed %llu (%zu walls, %zu segments), at its %zu junctions: %7.2f / %7.2f us\n",
              static_cast<unsigned long long>(best_seed), net.truth.walls.size(), net.truth.SegmentCount(), net_at.size(), net_us.first,
              net_us.second);
  std::printf("  property loop (generate layout + truth, star at every node, check): %.0f worlds/s (%zu worlds, %zu stars, %zu implausible)\n",
              worlds_per_s, worlds, stars, implausible);
  if (!args.json_out.empty())
    WriteJsonFile(args.json_out, {{"benchmark", "aos"},
                                  {"plus_us_median", plus_us.first},
                                  {"plus_us_min", plus_us.second},
                                  {"network_seed", best_seed},
                                  {"network_walls", net.truth.walls.size()},
                                  {"network_us_median", net_us.first},
                                  {"network_us_min", net_us.second},
                                  {"worlds_per_second", worlds_per_s},
                                  {"implausible_stars", implausible}});
  return implausible == 0 ? 0 : 1;
}

}  // namespace hallway::tools
