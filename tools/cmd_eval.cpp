// `hallway eval SEQ RUN`: scores a run against the sequence's truth
// (sim/score.h), writes RUN/score.json and prints one line: PSM-correct %,
// AOS-correct %, AOS-correct % among wrong-PSM frames beside the seed's
// figures, and the median wall angle, offset and endpoint errors.
#include <cstdio>
#include <memory>
#include <string>

#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/run/engine_run.h"

namespace hallway::tools {
namespace {

struct EvalArgs {
  std::string sequence;
  std::string run;
  std::string out;
};

int Eval(const EvalArgs& a) {
  std::optional<std::filesystem::path> out;
  if (!a.out.empty()) out = a.out;
  const EvalSummary s = EvaluateRun(a.sequence, a.run, out);
  std::printf("eval %s: %s\n", a.sequence.c_str(), s.OneLine().c_str());
  return kExitOk;
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "Score an engine run against the sequence's per-frame truth");
  cmd->add_option("sequence", args->sequence, "Sequence folder (hallway format, with truth/)")->required();
  cmd->add_option("run", args->run, "Run folder written by `hallway run`")->required();
  cmd->add_option("--out", args->out, "score.json to write (default RUN/score.json)");
  cmd->callback([args] { RunCommand("eval", [&] { return Eval(*args); }); });
}

}  // namespace hallway::tools
