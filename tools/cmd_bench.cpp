#include <functional>
#include <map>

#include "engine/core/error.h"
#include "tools/benches.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace hallway::tools {

void AddBenchCommand(CLI::App& app) {
  static const std::map<std::string, std::function<int(const BenchArgs&)>> kBenches = {
      {"worlds", BenchWorlds}, {"aos", BenchAos}, {"render", BenchRender}, {"sequence", BenchSequence}, {"engine", BenchEngine}};
  CLI::App* cmd = app.add_subcommand("bench", "Run a whole-pipeline benchmark: worlds | aos | render | sequence | engine");
  auto name = std::make_shared<std::string>();
  auto args = std::make_shared<BenchArgs>();
  cmd->add_option("name", *name, "Benchmark to run: worlds, aos, render, sequence, engine")->required();
  cmd->add_option("--repetitions", args->repetitions, "Repetitions (0: the benchmark's default)")->check(NonNegative());
  cmd->add_option("--threads", args->threads, "Threads (0: all hardware threads)")->check(NonNegative());
  cmd->add_option("--json", args->json_out, "Also write the figures as JSON to this file");
  cmd->callback([name, args] {
    RunCommand("bench", [&]() -> int {
      auto it = kBenches.find(*name);
      if (it == kBenches.end()) ThrowInputError("bench", "unknown benchmark " + Quoted(*name) + " (known: worlds, aos, render, sequence, engine)");
      return it->second(*args);
    });
  });
}

}  // namespace hallway::tools
