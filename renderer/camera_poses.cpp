#include "renderer/camera_poses.h"

#include <algorithm>

#include "engine/core/random.h"

namespace hallway {

std::vector<Isometry3> SampleCameraPoses(const World& world, int n, std::uint64_t seed) {
  std::vector<Isometry3> out;
  Rng rng(seed, Stream::kTest);
  const auto& g = world.spec.graph;
  for (int tries = 0; static_cast<int>(out.size()) < n && tries < 1000 * n; ++tries) {
    const GraphEdge& e = g.edges[static_cast<std::size_t>(rng.UniformInt(0, static_cast<std::int64_t>(g.edges.size()) - 1))];
    const Vec2 a = g.FindNode(e.a)->p, b = g.FindNode(e.b)->p;
    const Vec2 along = (b - a).normalized();
    const Vec2 p = a + rng.Uniform(0.0, 1.0) * (b - a) + Perp(along) * rng.Uniform(-0.4, 0.4) * e.width;
    if (!world.free_space.Contains(p) || world.free_space.DistanceToBoundary(p) < 0.15) continue;
    const CameraMount mount{.height = rng.Uniform(0.5, std::min(1.8, world.spec.ceiling_height - 0.2)), .tilt = rng.Uniform(-0.3, 0.3)};
    out.push_back(CameraPoseOnRobot({p.x(), p.y(), rng.Uniform(-3.14159, 3.14159)}, mount));
  }
  return out;
}

}  // namespace hallway
