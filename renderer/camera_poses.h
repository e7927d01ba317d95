#pragma once
// Camera poses spread over a world, for benchmarks and tests of the
// renderers (`hallway bench render` times the backends on them).

#include <cstdint>
#include <vector>

#include "engine/geometry/camera.h"
#include "worlds/world.h"

namespace hallway {

// `n` camera poses spread over a world's corridors: a random edge of the
// layout graph, a random point along it, a lateral offset within the
// corridor, any heading, mount height in [0.5, 1.8] m, tilt within 0.3 rad;
// poses closer than 0.15 m to a wall are redrawn. A pure function of
// (world, n, seed); fewer than n when the world leaves no room.
std::vector<Isometry3> SampleCameraPoses(const World& world, int n, std::uint64_t seed);

}  // namespace hallway
