#include "tests/engine/rendered_frames.h"

#include <cmath>

#include "engine/core/error.h"
#include "sim/rig.h"
#include "sim/route.h"
#include "sim/trajectory.h"
#include "worlds/generate.h"

namespace hallway::testing {

RenderedRun RenderDefaultWorld(const std::string& layout, int first, int count, int step, int width) {
  WorldSpec spec;
  bool found = false;
  for (const WorldSpec& s : DefaultWorldSpecs())
    if (s.layout == layout) spec = s, found = true;
  HALLWAY_CHECK(found) << "no default world " << layout;
  const World world = GenerateWorld(spec);
  const Trajectory trajectory = PlanTrajectory(world.spec.graph, AutoRoute(world.spec.graph, spec.seed), TrajectoryOptions{});
  RenderedRun run;
  run.truth = world.truth;
  const int height = static_cast<int>(std::lround(width * 400.0 / 965.0));
  run.K = PinholeIntrinsics::FromHorizontalFov(width, height, 82.0 * 3.14159265358979323846 / 180.0);
  RenderOptions ro;
  ro.threads = 1;
  auto renderer = MakeRenderer(Backend::kEmbree, world, ro);
  const CameraRig rig;
  for (int k = 0; k < count; ++k) {
    const int i = first + k * step;
    HALLWAY_CHECK(i < static_cast<int>(trajectory.frames().size())) << "frame " << i << " beyond the route";
    RenderedFrame f;
    f.frame.index = i;
    f.frame.t = trajectory.frames()[static_cast<std::size_t>(i)].t;
    f.frame.K = run.K;
    f.frame.T_world_robot = trajectory.frames()[static_cast<std::size_t>(i)].pose;
    f.frame.T_world_camera = rig.CameraPose(f.frame.T_world_robot);
    f.images = renderer->Render(run.K, f.frame.T_world_camera);
    f.frame.image = f.images.rgb;
    run.frames.push_back(std::move(f));
  }
  return run;
}

}  // namespace hallway::testing
