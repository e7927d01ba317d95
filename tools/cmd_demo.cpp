// Placeholder until the worlds module lands (replaced, not extended).
#include "engine/core/error.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace hallway::tools {

void AddDemoCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("demo", "The main job on the embedded default worlds");
  cmd->callback([] { RunCommand("demo", []() -> int { ThrowInputError("", "not built yet"); }); });
}

}  // namespace hallway::tools
