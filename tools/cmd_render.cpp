// `hallway render WORLD.json --pose X,Y,THETA --backend embree|osmesa --out DIR`:
// one view of a world (rgb.png, depth.png, depth.tiff, labels.png,
// depth_vis.png, labels_vis.png, camera.json), or with --route a whole
// sequence directory (sim/sequence_writer.h).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "engine/core/error.h"
#include "renderer/renderer.h"
#include "sim/route.h"
#include "sim/sequence_writer.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/render_figures.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace hallway::tools {
namespace {

// "82deg" for the default camera's 82 degrees.
std::string Degrees(double radians) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6gdeg", radians * 180.0 / 3.14159265358979323846);
  return b;
}

// The flags' defaults are those of the structs they fill.
struct RenderArgs {
  std::string world_file;
  std::string pose;
  std::string route;
  std::string backend = ToString(SequenceRequest{}.backend);
  std::string out;
  int width = PinholeIntrinsics::Default().width;
  int height = PinholeIntrinsics::Default().height;
  std::string hfov = Degrees(2.0 * std::atan(0.5 * PinholeIntrinsics::Default().width / PinholeIntrinsics::Default().fx));
  CameraMount mount;             // --mount-height (and --tilt, parsed from text)
  std::string tilt = Degrees(CameraMount{}.tilt);
  RenderOptions render;          // --threads, --supersampling
  bool force = false;
  TrajectoryOptions trajectory;  // --fps, --speed, --turn-radius, --margin, --max-frames
};

double ParseAngle(const std::string& text, const std::string& flag) {
  const auto v = ParseNumbers(text, flag);
  if (v.size() != 1) ThrowInputError(flag, "expected one angle (radians, or degrees with a deg suffix), got " + Quoted(text) + "");
  return v[0];
}

int Run(const RenderArgs& a) {
  const auto backend = BackendFromString(a.backend);
  if (!backend) ThrowInputError("--backend", "must be embree or osmesa (got " + Quoted(a.backend) + ")");
  if (a.pose.empty() == a.route.empty()) ThrowInputError("--pose/--route", "give exactly one of --pose X,Y,THETA and --route auto|ID,ID,...");
  const double hfov = ParseAngle(a.hfov, "--hfov");
  if (!(hfov > 0.0 && hfov < 3.1)) ThrowInputError("--hfov", "must be in (0, 3.1) radians (about 178 degrees)");
  if (a.width <= 0 || a.height <= 0) ThrowInputError("--width/--height", "image size must be positive");
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(a.width, a.height, hfov);
  std::string why;
  if (!K.IsValid(&why)) ThrowInputError("--width/--height/--hfov", why);
  CameraMount mount = a.mount;
  mount.tilt = ParseAngle(a.tilt, "--tilt");
  if (!mount.IsValid(&why)) ThrowInputError("--mount-height/--tilt", why);
  const RenderOptions options = a.render;
  if (!options.IsValid(&why)) ThrowInputError("--threads/--supersampling", why);

  if (!a.trajectory.IsValid(&why)) ThrowInputError("--fps/--speed/--turn-radius/--margin/--max-frames", why);
  const WorldSpec spec = ReadWorldSpecFile(a.world_file);
  const World world = GenerateWorld(spec);
  if (!a.route.empty()) {
    RouteFromText(a.route, world.spec.graph, spec.seed, "--route");  // a bad route is named by its flag
    SequenceRequest request;
    request.route = a.route;
    request.seed = spec.seed;
    request.backend = *backend;
    request.render = options;
    request.trajectory = a.trajectory;
    request.rig.intrinsics = K;
    request.rig.mount = mount;
    request.replace = a.force;
    const SequenceSummary summary = WriteSequence(world, request, a.out);
    std::printf("%s\n", summary.OneLine().c_str());
    return kExitOk;
  }
  const Pose2 pose = ParsePose(a.pose, "--pose");
  const Isometry3 T_world_camera = CameraPoseOnRobot(pose, mount);
  auto renderer = MakeRenderer(*backend, world, options);
  const RenderedImage image = renderer->Render(K, T_world_camera);
  WriteRenderedView(a.out, image, K, mount, T_world_camera);
  std::printf("rendered %d x %d with %s at (%g, %g, %g) into %s\n", K.width, K.height, ToString(*backend), pose.x, pose.y, pose.theta,
              a.out.c_str());
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a view of a world (rgb, depth, labels, camera.json), or a sequence with --route");
  cmd->add_option("world", a->world_file, "World spec (hallway.world/1 JSON, e.g. from `hallway gen`)")->required();
  cmd->add_option("--pose", a->pose, "Robot pose X,Y,THETA (metres, radians; or 90deg)");
  cmd->add_option("--route", a->route, "Write a sequence along this route instead: auto or junction ids ID,ID,...");
  cmd->add_option("--backend", a->backend, "embree (ray casting, the reference) or osmesa (rasterization)")->capture_default_str();
  cmd->add_option("--out", a->out, "Output directory (created)")->required();
  cmd->add_flag("--force", a->force, "With --route: replace the sequence already in --out (a folder holding anything else is refused)");
  cmd->add_option("--width", a->width, "Image width in pixels")->capture_default_str();
  cmd->add_option("--height", a->height, "Image height in pixels")->capture_default_str();
  cmd->add_option("--hfov", a->hfov, "Horizontal field of view (radians, or with a deg suffix)")->capture_default_str();
  cmd->add_option("--mount-height", a->mount.height, "Camera height above the ground (metres)")->capture_default_str();
  cmd->add_option("--tilt", a->tilt, "Camera tilt, positive pitches down (radians, or with a deg suffix)")->capture_default_str();
  cmd->add_option("--threads", a->render.threads, "Render threads (0: all hardware threads)")->capture_default_str();
  cmd->add_option("--supersampling", a->render.supersampling, "rgb samples per pixel side (1: none; depth and labels never)")->capture_default_str();
  TrajectoryOptions& t = a->trajectory;
  cmd->add_option("--fps", t.fps, "With --route: frames per second")->capture_default_str();
  cmd->add_option("--speed", t.speed, "With --route: cruise speed on straight runs (m/s)")->capture_default_str();
  cmd->add_option("--turn-radius", t.turn_radius, "With --route: arc radius through turns (m; smaller where the corridor needs it)")->capture_default_str();
  cmd->add_option("--margin", t.margin, "With --route: distance every pose keeps from the walls (m)")->capture_default_str();
  cmd->add_option("--max-frames", t.max_frames, "With --route: at most this many frames (0: the whole route)")->capture_default_str();
  cmd->callback([a] { RunCommand("render", [a] { return Run(*a); }); });
}

}  // namespace hallway::tools
