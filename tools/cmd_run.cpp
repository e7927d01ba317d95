// `hallway run SEQ --out RUN`: the engine over a sequence (ours, or a folder
// of images + pose.txt in the seed dataset's style): RUN/NNNNNN.json per
// frame (hallway.estimate/1) and RUN/summary.json, progress on stderr.
#include <cstdio>
#include <memory>
#include <string>

#include "engine/core/json_reader.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/run/engine_run.h"

namespace hallway::tools {
namespace {

struct RunArgs {
  std::string sequence;
  std::string out;
  std::string camera;
  int max_frames = 0;
  int threads = 0;
  std::string detector;
  std::string options;
  bool quiet = false;
};

int Run(const RunArgs& a) {
  RunRequest request;
  request.max_frames = a.max_frames;
  request.progress = !a.quiet;
  request.threads = a.threads;
  if (!a.camera.empty()) request.camera = a.camera;
  if (!a.options.empty()) {
    const Json doc = ReadJsonFile(a.options);
    request.engine = WithFileContext(a.options, [&] { return EngineOptionsFromJson(JsonReader(doc, "")); });
  }
  if (a.detector == "lsd")
    request.engine.lines.detector = LineDetector::kLsd;
  else if (a.detector == "fld")
    request.engine.lines.detector = LineDetector::kFld;
  else if (!a.detector.empty())
    ThrowInputError("--lines", "must be lsd or fld (got \"" + a.detector + "\")");
  const RunSummary s = RunEngine(a.sequence, a.out, request);
  std::printf("run %s -> %s: %s\n", a.sequence.c_str(), a.out.c_str(), s.OneLine().c_str());
  return kExitOk;
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run the engine (PSM + AOS from images and poses) over a sequence");
  cmd->add_option("sequence", args->sequence, "Sequence folder (hallway format, or images + pose.txt)")->required();
  cmd->add_option("--out", args->out, "Run folder to write (NNNNNN.json, summary.json)")->required();
  cmd->add_option("--camera", args->camera, "camera.json to use instead of the sequence's (dataset folders)");
  cmd->add_option("--max-frames", args->max_frames, "Frames to run at most (0: all)")->check(CLI::Range(0, 100000000));
  cmd->add_option("--lines", args->detector, "Line detector: lsd or fld (default: the options')");
  cmd->add_option("--options", args->options, "Engine options JSON (any subset of a run's summary.json \"options\")");
  cmd->add_option("--threads", args->threads, "OpenCV threads (0: its default; the output is the same for any count)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->callback([args] { RunCommand("run", [&] { return Run(*args); }); });
}

}  // namespace hallway::tools
