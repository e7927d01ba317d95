// `hallway gen`: a world from a layout kind and a seed (from the default or
// the rare sampling ranges), or from a spec file.
// Writes DIR/world.json (the full spec; generating from it again gives
// identical files), DIR/psm.json (the complete-knowledge truth) and
// DIR/world.<format> (the mesh with its materials), then prints a summary.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "engine/core/error.h"
#include "engine/model/model_json.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "worlds/assimp_io.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace hallway::tools {
namespace {

struct GenArgs {
  std::string layout;
  std::string seed;  // parsed strictly by ParseSeed (CLI11 wraps -1 to 2^64 - 1)
  bool seed_given = false;
  std::string spec_file;
  std::string out;
  std::string format = "glb";
  std::string ranges = "default";  // default | rare (worlds/layout_ranges.h)
};


int RunGen(const GenArgs& args) {
  const bool from_layout = !args.layout.empty();
  const bool from_spec = !args.spec_file.empty();
  if (from_layout == from_spec) ThrowInputError("gen", "give either --layout with --seed, or --spec FILE");
  if (from_layout && !args.seed_given) ThrowInputError("--seed", "required with --layout");
  if (from_layout) {
    bool known = false;
    for (std::string_view k : kLayoutKinds) known = known || k == args.layout;
    if (!known) ThrowInputError("--layout", "must be one of corridor, L, T, plus, Y, deadend, network (got " + Quoted(args.layout) + ")");
  }
  if (args.out.empty()) ThrowInputError("--out", "required (the output directory)");
  if (from_spec && args.seed_given) ThrowInputError("--seed", "cannot be combined with --spec (the spec holds its seed)");
  if (args.ranges != "default" && args.ranges != "rare") ThrowInputError("--ranges", "must be default or rare (got " + Quoted(args.ranges) + ")");
  if (from_spec && args.ranges != "default") ThrowInputError("--ranges", "cannot be combined with --spec (the spec holds every parameter)");
  const SampleRanges& ranges = args.ranges == "rare" ? kRareRanges : kDefaultRanges;
  const auto format = MeshFormatFromString(args.format);
  if (!format) ThrowInputError("--format", "must be one of glb, obj, ply (got " + Quoted(args.format) + ")");
  const WorldSpec spec = from_spec ? ReadWorldSpecFile(args.spec_file) : SampleSpec(args.layout, ParseSeed(args.seed, "--seed"), ranges);
  const World world = GenerateWorld(spec);
  const std::filesystem::path out = args.out;
  CreateDirectories(out);
  WriteJsonFile(out / "world.json", ToJson(world.spec));
  WritePsmFile(out / "psm.json", world.truth);
  ExportWorldMesh(world, out / (std::string("world.") + FileExtension(*format)), *format);
  std::printf("%s\n", SummaryLine(world).c_str());
  return kExitOk;
}

}  // namespace

void AddGenCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("gen", "Generate a world: DIR/world.json (spec), DIR/psm.json (truth), DIR/world.glb (mesh)");
  auto args = std::make_shared<GenArgs>();
  cmd->add_option("--layout", args->layout, "Layout kind to sample: corridor, L, T, plus, Y, deadend, network");
  cmd->add_option_function<std::string>(
      "--seed", [args](const std::string& s) { args->seed = s, args->seed_given = true; },
      "Seed of the sampled layout (with --layout)");
  cmd->add_option("--spec", args->spec_file, "A hallway.world/1 spec file to generate from (instead of --layout/--seed)");
  cmd->add_option("--out", args->out, "Output directory (created if missing); required");
  cmd->add_option("--format", args->format, "Mesh format: glb (default), obj or ply");
  cmd->add_option("--ranges", args->ranges,
                  "Sampling ranges with --layout: default, or rare (acute forks, exact right angles, widths 0.9-5 m, jogs; docs/worlds.md)");
  cmd->callback([args] { RunCommand("gen", [args] { return RunGen(*args); }); });
}

}  // namespace hallway::tools
