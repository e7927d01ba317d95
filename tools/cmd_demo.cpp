// `hallway demo`: the main job of the README on the embedded default worlds.
// For each default world: generate it (layout, truth, mesh, materials), write
// world.json, psm.json and world.glb, and print a summary line; then render a
// sequence of it (route auto, `--width` pixels wide, 82 degrees: 482 x 200
// by default, half the seed's 965 x 400) with its per-frame truth, print a
// line for it; then run the engine on the sequence (images and poses only),
// score it against the truth and print the score line, and at the end the
// score of all the runs together; then the report page of the runs
// (tools/viz/report.h) into OUT/report/index.html, and where it is.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/model/model_json.h"
#include "sim/sequence_writer.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/run/engine_run.h"
#include "tools/viz/report.h"
#include "worlds/assimp_io.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace hallway::tools {
namespace {

struct DemoArgs {
  std::string out = "out/demo";
  bool no_sequences = false;
  bool no_engine = false;
  bool no_report = false;
  int gallery = 6;
  int max_frames = 300;
  int width = 482;
};


int RunDemo(const DemoArgs& args) {
  const std::filesystem::path out = args.out;
  CreateDirectories(out);
  const std::vector<WorldSpec> specs = DefaultWorldSpecs();
  std::printf("hallway demo: %zu default worlds -> %s\n", specs.size(), out.string().c_str());
  std::vector<EvalSummary> scores;
  std::vector<viz::ReportInput> runs;
  for (const WorldSpec& spec : specs) {
    const auto t0 = std::chrono::steady_clock::now();
    const World world = GenerateWorld(spec);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::string name = spec.layout + "-" + std::to_string(spec.seed);
    const std::filesystem::path dir = out / name;
    CreateDirectories(dir);
    WriteJsonFile(dir / "world.json", ToJson(spec));
    WritePsmFile(dir / "psm.json", world.truth);
    ExportWorldMesh(world, dir / "world.glb", MeshFormat::kGlb);
    std::printf("world    %-12s %s triangles=%zu (%.1f ms)\n", name.c_str(), SummaryLine(world).c_str(), world.mesh.triangles.size(), ms);
    if (!args.no_sequences) {
      SequenceRequest request = ShortSequenceRequest();
      request.replace = true;  // the demo owns out/<world>/sequence and writes it again each run
      request.rig.intrinsics = PinholeIntrinsics::FromHorizontalFov(args.width, static_cast<int>(std::lround(args.width * 400.0 / 965.0)),
                                                                   82.0 * 3.14159265358979323846 / 180.0);
      std::printf("sequence %-12s %s\n", name.c_str(), WriteShortSequence(world, dir / "sequence", args.max_frames, request).c_str());
      std::fflush(stdout);
      if (!args.no_engine) {
        RunRequest run;
        run.progress = false;
        const RunSummary r = RunEngine(dir / "sequence", dir / "run", run);
        std::printf("engine   %-12s %s\n", name.c_str(), r.OneLine().c_str());
        scores.push_back(EvaluateRun(dir / "sequence", dir / "run"));
        std::printf("score    %-12s %s\n", name.c_str(), scores.back().OneLine().c_str());
        runs.push_back({viz::ReportInputKind::kEval, dir / "run", name});
      }
    }
    std::fflush(stdout);
  }
  if (!scores.empty()) std::printf("score    %-12s %s\n", "all", Pool(scores).OneLine().c_str());
  if (!runs.empty() && !args.no_report) {
    viz::ReportOptions options;
    options.gallery = args.gallery;
    options.title = "hallway demo: the engine on the default worlds";
    const viz::ReportResult r = viz::WriteReport(runs, out / "report", options);
    std::printf("report   %s (%d runs, %d frames, the %d worst frames as rows of three; open it in a browser)\n", r.page.string().c_str(), r.runs,
                r.frames, r.gallery);
  }
  return kExitOk;
}

}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "The main job: generate every embedded default world, render a sequence of each, print summaries");
  cmd->add_option("--out", args->out, "Output directory")->capture_default_str();
  cmd->add_flag("--no-sequences", args->no_sequences, "Only generate the worlds");
  cmd->add_flag("--no-engine", args->no_engine, "Do not run the engine on the sequences");
  cmd->add_flag("--no-report", args->no_report, "Do not write the report page (OUT/report/index.html)");
  cmd->add_option("--gallery", args->gallery, "Worst frames in the report's gallery")->check(CLI::Range(0, 100))->capture_default_str();
  cmd->add_option("--width", args->width, "Image width of the sequences (height at the seed's 965:400)")->check(CLI::Range(64, 4096))->capture_default_str();
  cmd->add_option("--max-frames", args->max_frames, "Frames per sequence at most")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->callback([args] { RunCommand("demo", [&] { return RunDemo(*args); }); });
}

}  // namespace hallway::tools
